// Session safety and the desktop citizen, on real windows under Xvfb: the autosave writes a recovery that
// reads back into the same mesh and solution; a new window offers it and restores it (the question box
// driven as a user would), Discard deletes it, Later keeps it, a live session's recovery is never
// offered, export and a clean end remove it; the window layout and the file dialogs' folders survive a
// restart through QSettings (in the test's own settings folder); recent files persist and open; the About
// dialog shows the version and the licences; the window has its icon.
#include <QAbstractButton>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QInputDialog>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QSysInfo>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QTimer>
#include <QtTest>
#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include "InteractiveSession.h"
#include "MainWindow.h"
#include "model/Autosave.h"
#include "model/EngineJob.h"
#include "model/Settings.h"
#include "panels/AboutDialog.h"
#include "panels/RecoveryPrompt.h"
#include "panels/SmoothingPanel.h"
#include "render/MeshView.h"
#include "render/VtkRenderWidget.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

using Corner = std::pair<double, double>;
using Cell = std::array<Corner, 3>;

// The mesh as a user sees it, independent of numbering: its cells as sets of corner coordinates, the
// vertices of those cells, and the solution at each of them.
struct MeshPicture {
  std::set<Cell> cells;
  std::set<Corner> vertices;
  std::map<Corner, Conserved> values;
};

MeshPicture picture(const DocumentView& snapshot) {
  MeshPicture p;
  const Mesh& mesh = *snapshot.mesh;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    Cell cell;
    for (int i = 0; i < 3; ++i) {
      const VertexId v = mesh.triangle(t).v[i];
      cell[i] = {mesh.point(v).x, mesh.point(v).y};
      p.vertices.insert(cell[i]);
      if (snapshot.solution) p.values[cell[i]] = snapshot.solution->values[v];
    }
    std::sort(cell.begin(), cell.end());
    p.cells.insert(cell);
  }
  return p;
}

// Calls `act` on the next modal widget of type T once it is up.
template <class T>
void onNextModal(std::function<void(T*)> act) {
  auto attempt = std::make_shared<std::function<void()>>();
  *attempt = [act, weak = std::weak_ptr<std::function<void()>>(attempt)] {
    if (auto* modal = qobject_cast<T*>(QApplication::activeModalWidget())) {
      act(modal);
      return;
    }
    if (auto again = weak.lock()) QTimer::singleShot(20, [again] { (*again)(); });
  };
  QTimer::singleShot(0, [attempt] { (*attempt)(); });
}

// Clicks the button named `buttonName` of the next question box, once it is up.
void clickInNextModal(const QString& buttonName) {
  onNextModal<QMessageBox>([buttonName](QMessageBox* box) {
    auto* button = box->findChild<QAbstractButton*>(buttonName);
    QVERIFY2(button, qPrintable(buttonName));
    QTest::mouseClick(button, Qt::LeftButton);
  });
}

QAction* findAction(QWidget* window, const QString& name) {
  for (QAction* a : window->findChildren<QAction*>())
    if (a->objectName() == name) return a;
  return nullptr;
}

}  // namespace

class SessionTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<QTemporaryDir> root_;  ///< the recovery root of each test
  QString recoveryRoot() const { return root_->path(); }

  std::unique_ptr<MainWindow> newWindow() {
    auto window = std::make_unique<MainWindow>();
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
    return window;
  }

  // The Case 4 channel grid and its solution, smoothed: a changed document with a solution.
  void openChangedChannel(MainWindow& window) {
    QCOMPARE(window.openFile(QString::fromStdString(test::sourcePath("examples/case4/channel.grid"))),
             QString());
    QCOMPARE(window.openSolution(QString::fromStdString(test::sourcePath("examples/case4/channel.soln"))),
             QString());
    window.smoothingPanel()->setValues(0.5, 3);
    QVERIFY(window.startSmoothing());
    window.job()->waitForOutcome();
    QVERIFY(window.document()->isModified());
    QVERIFY(window.document()->state().solution);
  }

  // Writes the window's document into a recovery and waits for it.
  void autosaveNow(Autosave& autosave) {
    QSignalSpy written(&autosave, &Autosave::written);
    QVERIFY(autosave.saveNow());
    autosave.waitForWrite();
    QCOMPARE(written.count(), 1);
    QVERIFY(QFileInfo::exists(autosave.manifestPath()));
  }

 private slots:
  void initTestCase() {
    // Settings and standard paths of the test's own folder (test::IsolatedSettings), never the user's.
    const QString own = qEnvironmentVariable("XDG_CONFIG_HOME");
    QVERIFY(own.contains("harley-test-settings-"));
    QVERIFY(QSettings().fileName().startsWith(own + "/"));
  }
  void init() {
    root_ = std::make_unique<QTemporaryDir>();
    QVERIFY(root_->isValid());
    QSettings().clear();
  }
  void cleanup() { root_.reset(); }

  void autosaveReadsBackIntoTheSameMesh() {
    auto window = newWindow();
    QVERIFY(window);
    openChangedChannel(*window);
    Autosave autosave(window->document(), recoveryRoot());
    autosaveNow(autosave);

    // A live session's recovery is not another session's to restore.
    QVERIFY(Autosave::findRecoveries(recoveryRoot()).empty());

    // Read back through the engine's readers: the same cells, vertices and solution values, exactly.
    RecoveryInfo info;
    info.folder = autosave.folder();
    info.manifest = autosave.manifestPath();
    const RecoveryRead read = Autosave::readRecovery(info);
    QVERIFY2(read.snapshot, qPrintable(read.error));
    const MeshPicture before = picture(window->document()->view());
    const MeshPicture after = picture(read.snapshot->view());
    QVERIFY(!before.cells.empty());
    QCOMPARE(after.cells.size(), before.cells.size());
    QVERIFY(after.cells == before.cells);
    QVERIFY(after.vertices == before.vertices);
    QVERIFY(after.values == before.values);
    // Each cell starts at the corner it did (a refinement's Steiner points depend on it).
    const auto cellsAsStarted = [](const Mesh& mesh) {
      std::set<Cell> cells;
      for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
        if (!mesh.isCell(t)) continue;
        Cell cell;
        for (int i = 0; i < 3; ++i)
          cell[i] = {mesh.point(mesh.triangle(t).v[i]).x, mesh.point(mesh.triangle(t).v[i]).y};
        cells.insert(cell);
      }
      return cells;
    };
    QVERIFY(cellsAsStarted(read.snapshot->domain.mesh) == cellsAsStarted(window->document()->domain().mesh));
    QCOMPARE(read.documentPath, window->document()->inputPath());
    std::string why;
    QVERIFY2(read.snapshot->domain.mesh.isValid(&why), why.c_str());
    // The solution keeps the encoding it was read in (for its export), not the recovery's.
    QVERIFY(read.snapshot->state.solution->header.encoding ==
            window->document()->state().solution->header.encoding);
  }

  void aNewWindowOffersTheRecoveryAndRestoresIt() {
    MeshPicture before;
    QString documentPath;
    {
      auto crashed = newWindow();
      QVERIFY(crashed);
      openChangedChannel(*crashed);
      Autosave autosave(crashed->document(), recoveryRoot());
      autosaveNow(autosave);
      before = picture(crashed->document()->view());
      documentPath = crashed->document()->inputPath();
      // The session goes without endSession (as a crash or a kill would): its recovery stays.
    }
    const std::vector<RecoveryInfo> found = Autosave::findRecoveries(recoveryRoot());
    QCOMPARE(found.size(), std::size_t(1));
    QCOMPARE(found.front().cells, before.cells.size());
    QVERIFY(found.front().hasSolution);

    auto window = newWindow();
    QVERIFY(window);
    clickInNextModal("restoreButton");
    QCOMPARE(offerRecovery(*window, recoveryRoot()), RecoveryChoice::Restored);
    Document* document = window->document();
    QVERIFY(document->hasMesh());
    const MeshPicture restored = picture(document->view());
    QVERIFY(restored.cells == before.cells);
    QVERIFY(restored.values == before.values);
    QCOMPARE(document->inputPath(), documentPath);
    // Restored as a change that is not exported: the quit prompt would ask.
    QVERIFY(document->isModified());
    QVERIFY(window->windowTitle().startsWith("channel.grid"));
    // Offered once: the recovery is gone.
    QVERIFY(Autosave::findRecoveries(recoveryRoot()).empty());
    // Undo gives the empty document back, redo the restored mesh.
    document->undoStack()->undo();
    QVERIFY(!document->hasMesh());
    document->undoStack()->redo();
    QVERIFY(picture(document->view()).cells == before.cells);
  }

  void aCrashedSessionsLockIsTakenOver() {
    auto window = newWindow();
    QVERIFY(window);
    openChangedChannel(*window);
    Autosave autosave(window->document(), recoveryRoot());
    autosaveNow(autosave);
    // A session killed while it held its lock: its files, and a lock file naming a process that is gone.
    QProcess gone;
    gone.start("sleep", {"0"});
    QVERIFY(gone.waitForStarted());
    const qint64 deadPid = gone.processId();
    QVERIFY(gone.waitForFinished());
    const QString crashed = root_->filePath("session-crashed");
    QVERIFY(QDir().mkpath(crashed));
    for (const QString& name : QDir(autosave.folder()).entryList({"manifest.json", "mesh-*"}, QDir::Files))
      QVERIFY(QFile::copy(QDir(autosave.folder()).filePath(name), QDir(crashed).filePath(name)));
    QFile lock(QDir(crashed).filePath("session.lock"));
    QVERIFY(lock.open(QIODevice::WriteOnly));
    lock.write(
        QStringLiteral("%1\nharley-studio\n%2\n").arg(deadPid).arg(QSysInfo::machineHostName()).toUtf8());
    lock.close();
    // Only the crashed one is offered; the live session's own (same files) is not.
    const std::vector<RecoveryInfo> found = Autosave::findRecoveries(recoveryRoot());
    QCOMPARE(found.size(), std::size_t(1));
    QCOMPARE(found.front().folder, crashed);
    QCOMPARE(found.front().documentPath, QFileInfo(window->document()->inputPath()).absoluteFilePath());
    // The lock was taken over and released again: the folder is free for the prompt to restore.
    QVERIFY(!QFileInfo::exists(QDir(crashed).filePath("session.lock")));
    QVERIFY(Autosave::readRecovery(found.front()).snapshot);
  }

  void discardDeletesTheRecoveryAndLaterKeepsIt() {
    {
      auto crashed = newWindow();
      QVERIFY(crashed);
      openChangedChannel(*crashed);
      Autosave autosave(crashed->document(), recoveryRoot());
      autosaveNow(autosave);
    }
    auto window = newWindow();
    QVERIFY(window);
    clickInNextModal("laterButton");
    QCOMPARE(offerRecovery(*window, recoveryRoot()), RecoveryChoice::Kept);
    QVERIFY(!window->document()->hasMesh());
    QCOMPARE(Autosave::findRecoveries(recoveryRoot()).size(), std::size_t(1));

    clickInNextModal("discardButton");
    QCOMPARE(offerRecovery(*window, recoveryRoot()), RecoveryChoice::Discarded);
    QVERIFY(!window->document()->hasMesh());
    QVERIFY(Autosave::findRecoveries(recoveryRoot()).empty());
    QVERIFY(QDir(recoveryRoot()).entryList(QDir::Dirs | QDir::NoDotAndDotDot).isEmpty());
    // Nothing to offer: no question at all.
    QCOMPARE(offerRecovery(*window, recoveryRoot()), RecoveryChoice::None);
  }

  void exportAndACleanEndRemoveTheRecovery() {
    auto window = newWindow();
    QVERIFY(window);
    openChangedChannel(*window);
    Autosave autosave(window->document(), recoveryRoot());
    autosaveNow(autosave);
    // Exported: the document is clean, so there is nothing to recover.
    const QString exported = root_->filePath("exported.grid");
    QCOMPARE(window->exportGrid(exported), QString());
    QVERIFY(!window->document()->isModified());
    QVERIFY(!QFileInfo::exists(autosave.manifestPath()));
    QVERIFY(!autosave.saveNow());  // a clean document is not written

    // Changed again and written; a clean end removes the session's folder.
    window->document()->undoStack()->undo();
    QVERIFY(window->document()->isModified());
    autosaveNow(autosave);
    autosave.endSession();
    QVERIFY(!QFileInfo::exists(autosave.folder()));
    QVERIFY(Autosave::findRecoveries(recoveryRoot()).empty());
  }

  void theTimerWritesAChangedDocument() {
    auto window = newWindow();
    QVERIFY(window);
    Autosave autosave(window->document(), recoveryRoot());
    autosave.setInterval(std::chrono::milliseconds(50));
    QCOMPARE(autosave.interval(), std::chrono::milliseconds(50));
    QSignalSpy written(&autosave, &Autosave::written);
    // Nothing changed: the timer writes nothing.
    QTest::qWait(200);
    QCOMPARE(written.count(), 0);
    openChangedChannel(*window);
    QVERIFY(written.wait(10000));
    QVERIFY(QFileInfo::exists(autosave.manifestPath()));
    autosave.setInterval(std::chrono::milliseconds(0));
    QCOMPARE(autosave.interval(), std::chrono::milliseconds(0));
    autosave.endSession();
  }

  void windowLayoutAndFoldersSurviveARestart() {
    QSize size;
    Qt::DockWidgetArea qualityArea = Qt::NoDockWidgetArea;
    {
      auto window = newWindow();
      QVERIFY(window);
      window->resize(930, 640);
      auto* quality = window->findChild<QDockWidget*>("qualityDock");
      auto* display = window->findChild<QDockWidget*>("displayDock");
      QVERIFY(quality && display);
      QCOMPARE(window->dockWidgetArea(quality), Qt::LeftDockWidgetArea);
      window->addDockWidget(Qt::RightDockWidgetArea, quality);
      display->hide();
      QTest::qWait(50);
      size = window->size();
      qualityArea = window->dockWidgetArea(quality);
      settings::saveWindow(*window);
    }
    QCOMPARE(qualityArea, Qt::RightDockWidgetArea);
    auto window = newWindow();
    QVERIFY(window);
    QVERIFY(window->size() != size);  // a new window starts at its own size...
    QVERIFY(settings::restoreWindow(*window));
    QTest::qWait(50);
    QCOMPARE(window->size(), size);  // ...and takes the stored one back
    QCOMPARE(window->dockWidgetArea(window->findChild<QDockWidget*>("qualityDock")), Qt::RightDockWidgetArea);
    QVERIFY(window->findChild<QDockWidget*>("displayDock")->isHidden());

    // The Open points dialog starts in the folder the last one was left in, and remembers the new one.
    const QString examples = QString::fromStdString(test::sourcePath("examples"));
    const QString case4 = examples + "/case4";
    settings::rememberFolder("points", case4 + "/channel.input");
    QCOMPARE(settings::lastFolder("points"), case4);
    QCOMPARE(settings::lastFolder("grid"), QDir::homePath());  // each dialog its own
    QString shownFolder;
    onNextModal<QFileDialog>([&shownFolder, examples](QFileDialog* dialog) {
      shownFolder = dialog->directory().absolutePath();
      dialog->selectFile(examples + "/case1.input");
      QMetaObject::invokeMethod(dialog, "accept");  // as the Open button does
    });
    QAction* openPoints = nullptr;
    for (QAction* a : window->menuBar()->actions().first()->menu()->actions())
      if (a->shortcut() == QKeySequence(QKeySequence::Open)) openPoints = a;
    QVERIFY(openPoints);
    openPoints->trigger();
    window->job()->waitForOutcome();  // the file is read off the GUI thread
    QCOMPARE(shownFolder, case4);
    QCOMPARE(window->document()->inputPath(), examples + "/case1.input");
    QCOMPARE(settings::lastFolder("points"), examples);

    // The settings are on disk, where the next process reads them.
    QSettings().sync();
    QSettings onDisk(QSettings().fileName(), QSettings::IniFormat);
    QCOMPARE(onDisk.value("folders/points").toString(), examples);
    QVERIFY(!onDisk.value("window/state").toByteArray().isEmpty());

    settings::setAutosaveMinutes(7);
    QCOMPARE(settings::autosaveMinutes(), 7);
    settings::setAutosaveMinutes(-3);
    QCOMPARE(settings::autosaveMinutes(), 0);
  }

  void anInteractiveSessionKeepsLayoutAndAsksForTheInterval() {
    settings::setAutosaveMinutes(4);
    QSize size;
    {
      auto window = newWindow();
      QVERIFY(window);
      window->resize(1010, 690);
      QTest::qWait(50);
      size = window->size();
      settings::saveWindow(*window);
    }
    auto window = std::make_unique<MainWindow>();
    InteractiveSession session(*window);  // restores the layout before the window is shown
    window->show();
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    QCOMPARE(window->size(), size);

    // File > Autosave interval…, just above Quit, asks for the minutes and keeps them.
    QAction* interval = findAction(window.get(), "autosaveIntervalAction");
    QVERIFY(interval);
    QMenu* file = window->menuBar()->actions().first()->menu();
    const QList<QAction*> items = file->actions();
    const qsizetype at = items.indexOf(interval);
    QVERIFY(at >= 0 && at + 1 < items.size());
    QCOMPARE(items[at + 1]->shortcut(), QKeySequence(QKeySequence::Quit));
    QVERIFY(!interval->toolTip().isEmpty());
    int shown = -1;
    onNextModal<QInputDialog>([&shown](QInputDialog* dialog) {
      shown = dialog->intValue();
      auto* spin = dialog->findChild<QSpinBox*>();
      QVERIFY(spin);
      spin->selectAll();
      QTest::keyClicks(spin, "9");
      QTest::keyClick(spin, Qt::Key_Return);
    });
    interval->trigger();
    QCOMPARE(shown, 4);
    QCOMPARE(settings::autosaveMinutes(), 9);
  }

  void recentFilesPersistAndOpen() {
    const QString case1 = QString::fromStdString(test::sourcePath("examples/case1.input"));
    const QString grid = QString::fromStdString(test::sourcePath("examples/case4/channel.grid"));
    {
      auto window = newWindow();
      QVERIFY(window);
      QCOMPARE(window->openFile(case1), QString());
      QCOMPARE(window->openFile(grid), QString());
    }
    QSettings().sync();
    QSettings onDisk(QSettings().fileName(), QSettings::IniFormat);
    QCOMPARE(onDisk.value("recentFiles").toStringList(), (QStringList{grid, case1}));

    auto window = newWindow();
    QVERIFY(window);
    auto* recent = window->findChild<QMenu*>("recentMenu");
    QVERIFY(recent);
    QVERIFY(recent->isEnabled());
    const QList<QAction*> entries = recent->actions();
    QCOMPARE(entries.size(), 2);
    // The name, then its folder; the whole path as the tooltip.
    QVERIFY2(entries[0]->text().startsWith(QString::fromUtf8("channel.grid \u2014 ")) &&
                 entries[0]->text().endsWith("/case4"),
             qPrintable(entries[0]->text()));
    QCOMPARE(entries[0]->toolTip(), grid);
    QCOMPARE(entries[1]->toolTip(), case1);
    entries[1]->trigger();
    window->job()->waitForOutcome();
    QCOMPARE(window->document()->inputPath(), case1);
    QVERIFY(window->document()->hasInput());
    // The file opened last comes first.
    QCOMPARE(QSettings().value("recentFiles").toStringList().first(), case1);
  }

  // Each file once in Open recent, however its path was written; two files of one name are told apart by
  // their folders.
  void recentFilesAreDistinctAndNamedByTheirFolders() {
    const std::string dir = test::scratchDirectory("recentFilesAreDistinct");
    std::filesystem::create_directories(dir + "/a");
    std::filesystem::create_directories(dir + "/b");
    const std::string points = test::readFile(test::sourcePath("examples/case1.input"));
    test::writeFile(dir + "/a/wing.input", points);
    test::writeFile(dir + "/b/wing.input", points);
    std::filesystem::create_directory_symlink(dir + "/a", dir + "/link");
    const QString a = QString::fromStdString(dir + "/a/wing.input");
    const QString b = QString::fromStdString(dir + "/b/wing.input");
    auto window = newWindow();
    QVERIFY(window);
    QCOMPARE(window->openFile(a), QString());
    QCOMPARE(window->openFile(QString::fromStdString(dir + "/b/../a/./wing.input")), QString());
    QCOMPARE(window->openFile(QString::fromStdString(dir + "/link/wing.input")), QString());
    QCOMPARE(window->openFile(b), QString());
    auto* recent = window->findChild<QMenu*>("recentMenu");
    QVERIFY(recent);
    QStringList tips, texts;
    for (QAction* e : recent->actions()) tips << e->toolTip(), texts << e->text();
    QCOMPARE(tips.size(), 2);
    QCOMPARE(tips, (QStringList{QFileInfo(b).canonicalFilePath(), QFileInfo(a).canonicalFilePath()}));
    QVERIFY2(texts[0] != texts[1] && texts[0].endsWith("/b") && texts[1].endsWith("/a"),
             qPrintable(texts.join(" | ")));
  }

  // The open dialogs start in the open file's folder; an export suggests a name no file has, never the
  // input's own.
  void dialogsStartAtTheOpenFileAndExportsSuggestANewName() {
    const std::string dir = test::scratchDirectory("dialogsStartAtTheOpenFile");
    test::writeFile(dir + "/channel.grid", test::readFile(test::sourcePath("examples/case4/channel.grid")));
    const QString grid = QString::fromStdString(dir + "/channel.grid");
    settings::rememberFolder("grid", QString::fromStdString(test::sourcePath("examples/case1.input")));
    auto window = newWindow();
    QVERIFY(window);
    QCOMPARE(window->openFile(grid), QString());
    QString shownFolder;
    onNextModal<QFileDialog>([&shownFolder](QFileDialog* dialog) {
      shownFolder = dialog->directory().absolutePath();
      dialog->reject();
    });
    QAction* openGrid = nullptr;
    for (QAction* a : window->menuBar()->actions().first()->menu()->actions())
      if (a->text() == QString::fromUtf8("Open &grid\u2026")) openGrid = a;
    QVERIFY(openGrid);
    openGrid->trigger();
    QCOMPARE(shownFolder, QFileInfo(grid).absolutePath());

    QString suggested;
    onNextModal<QFileDialog>([&suggested](QFileDialog* dialog) {
      suggested = dialog->selectedFiles().value(0);
      dialog->reject();
    });
    QAction* exportGrid = nullptr;
    for (QAction* a : window->menuBar()->actions().first()->menu()->actions())
      if (a->text() == QString::fromUtf8("Export HARLEY &grid\u2026")) exportGrid = a;
    QVERIFY(exportGrid);
    exportGrid->trigger();
    QCOMPARE(QFileInfo(suggested).fileName(), QString("channel-2.grid"));
    QCOMPARE(QFileInfo(suggested).absolutePath(), QFileInfo(grid).absolutePath());
    QCOMPARE(test::readFile(dir + "/channel.grid"),
             test::readFile(test::sourcePath("examples/case4/channel.grid")));
  }

  // A new window's view is at least half its width: the docks share the rest.
  void theDefaultWindowLeavesTheViewRoom() {
    auto window = newWindow();
    QVERIFY(window);
    QTest::qWait(50);
    QVERIFY2(window->view()->width() >= window->width() / 2,
             qPrintable(QString("view %1 px of %2").arg(window->view()->width()).arg(window->width())));
  }

  void aboutShowsTheVersionAndTheLicences() {
    auto window = newWindow();
    QVERIFY(window);
    QAction* about = findAction(window.get(), "aboutAction");
    QVERIFY(about);
    QString version, licences, title;
    onNextModal<AboutDialog>([&](AboutDialog* dialog) {
      title = dialog->windowTitle();
      version = dialog->versionLabel()->text();
      licences = dialog->licences()->toPlainText();
      dialog->reject();
    });
    about->trigger();  // the about command opens it without waiting (a command never waits for a person)
    QTRY_COMPARE(title, QString("About HARLEY Studio"));
    // The version CMake's project() gives, passed to this test on its own.
    QVERIFY2(version.contains("HARLEY Studio " HARLEY_PROJECT_VERSION), qPrintable(version));
    for (const char* licence : {"LGPL-3.0", "BSD-3-Clause", "MPL-2.0", "Apache-2.0", "MIT", "ISC"})
      QVERIFY2(licences.contains(licence), licence);
    for (const char* library : {"Qt 6", "VTK", "Eigen", "Spectra", "METIS", "NLR 7301"})
      QVERIFY2(licences.contains(library), library);
  }

  void theWindowHasItsIcon() {
    auto window = newWindow();
    QVERIFY(window);
    const QIcon icon = window->windowIcon();
    QVERIFY(!icon.isNull());
    const QList<QSize> sizes = icon.availableSizes();
    for (int s : {16, 32, 48, 256}) QVERIFY(sizes.contains(QSize(s, s)));
    // A real picture: opaque pixels of more than one colour.
    const QImage image = icon.pixmap(QSize(48, 48)).toImage();
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) colours.insert(image.pixel(x, y));
    QVERIFY(colours.size() > 10);
  }
};

int main(int argc, char** argv) {
  return test::runStudioTest<SessionTest>(argc, argv,
                                          [] { QApplication::setApplicationName("HARLEY Studio"); });
}

#include "SessionTest.moc"
