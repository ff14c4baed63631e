// The studio tests keep to settings of their own (tests/support/IsolatedSettings.h, which runStudioTest
// makes before the application): a recent file recorded by a window of the test, and one recorded by the
// harley-studio program the test starts, land in the settings files of a temporary folder, not under the
// user's ~/.config; the autosave's recovery folder is in that temporary folder too.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QtTest>

#include "MainWindow.h"
#include "model/Autosave.h"
#include "support/RunProgram.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

// The recent files a settings file on disk holds (none when there is no such file).
QStringList recentFilesIn(const QString& settingsFile) {
  if (!QFileInfo::exists(settingsFile)) return {};
  return QSettings(settingsFile, QSettings::IniFormat).value("recentFiles").toStringList();
}

bool under(const QString& path, const QString& folder) {
  return QDir::cleanPath(path).startsWith(QDir::cleanPath(folder) + "/");
}

// A point file of its own for each use, so that no earlier run can have recorded it anywhere.
QString squareFile(const std::string& dir, const std::string& name) {
  const std::string path = dir + "/" + name;
  test::writeFile(path, "1\n4\n0 0\n1 0\n1 1\n0 1\n");
  return QString::fromStdString(path);
}

}  // namespace

class SettingsIsolationTest : public QObject {
  Q_OBJECT

 private:
  const QString userConfig_ = QDir::homePath() + "/.config";
  std::string dir_;

 private slots:
  void init() { dir_ = test::scratchDirectory(QTest::currentTestFunction()); }

  void aWindowsRecentFileGoesToTheTestsSettings() {
    const QString file = QSettings().fileName();
    QVERIFY2(under(file, QDir::tempPath()) && file.contains("harley-test-settings-"), qPrintable(file));
    QVERIFY2(!under(file, userConfig_), qPrintable(file));

    const QString input = squareFile(dir_, "recorded-by-the-window.input");
    {
      MainWindow window;
      window.setBatchMode(true);
      QCOMPARE(window.openFile(input), QString());
    }
    QSettings().sync();
    QVERIFY(QFileInfo::exists(file));
    QVERIFY(recentFilesIn(file).contains(input));
    // Where the user's settings of this organisation and program would be: not there.
    const QString users = userConfig_ + "/" + QCoreApplication::organizationName() + "/" +
                          QCoreApplication::applicationName() + ".conf";
    QVERIFY(!recentFilesIn(users).contains(input));
  }

  void theStudioProgramTheTestStartsRecordsThereToo() {
    const QString input = squareFile(dir_, "recorded-by-the-program.input");
    const test::ProgramOutcome run =
        test::runProgram(dir_, HARLEY_STUDIO_EXE, "--open '" + input.toStdString() + "' --quit");
    QVERIFY2(run.exitCode == 0, run.out.c_str());
    // harley-studio's own organisation and name (app/harley-studio/main.cpp), in the test's folder.
    QDir config = QFileInfo(QSettings().fileName()).dir();  // the test's settings folder, checked above
    QVERIFY(config.cdUp());
    const QString mine = config.filePath("HARLEY Studio/HARLEY Studio.conf");
    QVERIFY2(recentFilesIn(mine).contains(input), qPrintable(mine));
    QVERIFY(!recentFilesIn(userConfig_ + "/HARLEY Studio/HARLEY Studio.conf").contains(input));
  }

  void theRecoveryFolderIsTheTestsToo() {
    const QString recovery = Autosave::recoveryRoot();
    QVERIFY2(under(recovery, QDir::tempPath()) && recovery.contains("harley-test-settings-"),
             qPrintable(recovery));
    QVERIFY2(!under(recovery, QDir::homePath() + "/.local"), qPrintable(recovery));
  }
};

int main(int argc, char** argv) { return test::runStudioTest<SettingsIsolationTest>(argc, argv); }

#include "SettingsIsolationTest.moc"
