// Help > User guide and Help > Command reference, and the console's Save history, on a real window under
// Xvfb (issue 17): the guide is the installed (here: the source tree's) user-guide.md with its Markdown
// rendered; the reference lists every registered command's syntax and help; the history saved from the
// console's button holds the typed lines and the menus' commands, and the real harley-studio runs it back
// to the same mesh.
#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QDockWidget>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QTextBlock>
#include <QTextBrowser>
#include <QtTest>

#include "MainWindow.h"
#include "commands/CommandRegistry.h"
#include "io/GridFile.h"
#include "panels/ConsolePanel.h"
#include "panels/DocumentWindow.h"
#include "support/FileDialogAnswer.h"
#include "support/RunProgram.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

QMenu* menuNamed(QMainWindow& window, const QString& title) {
  for (QAction* a : window.menuBar()->actions())
    if (a->menu() && a->text().remove('&') == title) return a->menu();
  return nullptr;
}

// Opens `menu` as the user does and clicks its item `text`.
bool clickMenuItem(QMenu* menu, const QString& text) {
  menu->popup(QPoint(100, 100));
  if (!QTest::qWaitForWindowExposed(menu)) return false;
  for (QAction* a : menu->actions())
    if (a->text().remove('&') == text) {
      QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(a).center());
      return true;
    }
  menu->close();
  return false;
}

void type(ConsolePanel* console, const QString& line) {
  console->input()->setFocus();
  QTest::keyClicks(console->input(), line);
  QTest::keyClick(console->input(), Qt::Key_Return);
}

}  // namespace

class HelpAndHistoryTest : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window_;
  std::string dir_;

  QTextBrowser* documentText(const char* window) {
    auto* d = window_->findChild<DocumentWindow*>(window);
    if (!d || !d->isVisible()) return nullptr;
    return d->browser();
  }

 private slots:
  void initTestCase() { dir_ = test::scratchDirectory("help-history"); }

  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->setBatchMode(true);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }

  void cleanup() { window_.reset(); }

  void userGuideRendersTheGuide() {
    QVERIFY(clickMenuItem(menuNamed(*window_, "Help"), "User guide"));
    QTextBrowser* text = documentText("userGuideWindow");
    QVERIFY(text);
    QVERIFY(text->isReadOnly());
    const QString plain = text->toPlainText();
    QVERIFY(plain.startsWith("HARLEY Studio user guide"));
    QVERIFY(!plain.contains("## "));  // rendered, not the source
    int headings = 0;
    for (QTextBlock b = text->document()->begin(); b.isValid(); b = b.next())
      if (b.blockFormat().headingLevel() > 0) ++headings;
    QVERIFY(headings > 5);
    // The guide's own list of the commands is there, the new ones included.
    QVERIFY(plain.contains("save-history FILE"));
  }

  // Every field and button of every panel says what it is for in a tooltip (issue 17: "tooltips on every
  // field"), the docks hidden by default included.
  void everyFieldOfEveryPanelHasATooltip() {
    QStringList missing;
    for (QDockWidget* dock : window_->findChildren<QDockWidget*>()) {
      const QList<QWidget*> fields = dock->widget()->findChildren<QWidget*>();
      for (QWidget* w : fields) {
        const bool field = qobject_cast<QAbstractButton*>(w) || qobject_cast<QLineEdit*>(w) ||
                           qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QComboBox*>(w);
        // A spin box's or a combo box's own line edit is the box's; a dock's title buttons and a table's
        // corner button are Qt's.
        if (!field || qobject_cast<QAbstractSpinBox*>(w->parentWidget()) ||
            qobject_cast<QComboBox*>(w->parentWidget()) || w->objectName().startsWith("qt_") ||
            qstrcmp(w->metaObject()->className(), "QTableCornerButton") == 0)
          continue;
        if (w->toolTip().isEmpty())
          missing << dock->objectName() + "/" + w->metaObject()->className() + "(" + w->objectName() + ")";
      }
    }
    QVERIFY2(missing.isEmpty(), qPrintable(missing.join(", ")));
  }

  void commandReferenceListsEveryCommand() {
    QVERIFY(clickMenuItem(menuNamed(*window_, "Help"), "Command reference"));
    QTextBrowser* text = documentText("commandReferenceWindow");
    QVERIFY(text);
    const QString plain = text->toPlainText();
    for (const QString& name : window_->commands()->names()) {
      const auto c = window_->commands()->find(name);
      QVERIFY2(plain.contains(c->syntax()), qPrintable(name));
      QVERIFY2(plain.contains(c->help.left(40)), qPrintable(name));
    }
  }

  void helpListsThePartitionFlagsAndTheNewCommands() {
    const test::ProgramOutcome run = test::runProgram(dir_, HARLEY_STUDIO_EXE, "--help");
    QCOMPARE(run.exitCode, 0);
    for (const char* word : {"--partition DIM", "--partition-type", "--refine-cut", "--export-part",
                             "--export-pvtu", "|part|fiedler|", "save-history FILE", "export-quality FILE",
                             "go-to-worst", "mark-worst", "user-guide", "command-reference"})
      QVERIFY2(run.out.find(word) != std::string::npos, word);
  }

  void savedHistoryRunsBack() {
    ConsolePanel* console = window_->consolePanel();
    const QString input = QString::fromStdString(test::sourcePath("examples/case2.input"));
    type(console, "open \"" + input + "\"");
    QTRY_VERIFY(window_->document()->hasInput() && !window_->job()->isRunning());
    QVERIFY(clickMenuItem(menuNamed(*window_, "Mesh"), "Triangulate MaxMin"));
    QTRY_VERIFY(window_->document()->hasMesh() && !window_->job()->isRunning());
    type(console, "smooth 0.5 2");
    QTRY_VERIFY(!window_->job()->isRunning());
    type(console, "help smooth");      // left out
    type(console, "refine nonsense");  // failed: left out
    const QString window = QString::fromStdString(dir_ + "/window.grid");
    QVERIFY(window_->runCommandToEnd("export-grid", {window}));

    const QString path = QString::fromStdString(dir_ + "/session.cmd");
    QFile::remove(path);
    test::answerNextFileDialog(path);
    QTest::mouseClick(console->findChild<QPushButton*>("saveHistory"), Qt::LeftButton);
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly | QIODevice::Text));
    QStringList lines = QString::fromUtf8(file.readAll()).split('\n', Qt::SkipEmptyParts);
    QVERIFY(lines.takeFirst().startsWith('#'));
    QCOMPARE(lines, QStringList({"open --discard " + input, "triangulate maxmin", "smooth 0.5 2",
                                 "export-grid " + window}));
    // Run back by the real program, to another grid: the same file.
    const std::string replayed = dir_ + "/replayed.grid";
    std::string script = test::readFile(path.toStdString());
    script.replace(script.find(window.toStdString()), std::size_t(window.size()), replayed);
    test::writeFile(dir_ + "/replay.cmd", script);
    const test::ProgramOutcome run = test::runProgram(dir_, HARLEY_STUDIO_EXE, "--commands replay.cmd");
    QVERIFY2(run.exitCode == 0, run.out.c_str());
    QCOMPARE(test::readFile(replayed), test::readFile(window.toStdString()));
  }
};

int main(int argc, char** argv) { return harley::test::runStudioTest<HelpAndHistoryTest>(argc, argv); }
#include "HelpAndHistoryTest.moc"
