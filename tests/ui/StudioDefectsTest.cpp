// Defects found by trying the studio as a new user would (issue 9), each on a real window under Xvfb: a
// job's result goes only to its own document and nothing opens or undoes while it runs; an unexported mesh
// is never lost without Export, Discard or Cancel; each panel owns its progress; the title's star follows
// the undo stack; status-bar messages are visible and kept in the log dock; every dock can be brought back
// from View > Panels; a curve domain's .vtu holds only the vertices of cells; export dialogs suggest a name
// and add the extension.
#include <vtkCell.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <QAction>
#include <QApplication>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDropEvent>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QUrl>
#include <QtTest>
#include <algorithm>
#include <deque>
#include <filesystem>
#include <functional>

#include "MainWindow.h"
#include "io/PointFile.h"
#include "model/EngineJob.h"
#include "panels/AdaptPanel.h"
#include "panels/ConsolePanel.h"
#include "panels/JobProgress.h"
#include "panels/LogPanel.h"
#include "panels/RefinementPanel.h"
#include "panels/SmoothingPanel.h"
#include "panels/TriangulatePanel.h"
#include "render/MeshView.h"
#include "render/VtkRenderWidget.h"
#include "support/SameMesh.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

QString examplePath(const char* name) { return QString::fromStdString(test::sourcePath(name)); }

// A top-level menu of the window by its title without the '&'.
QMenu* menuNamed(QMainWindow* window, const QString& title) {
  for (QAction* a : window->menuBar()->actions())
    if (a->menu() && a->text().remove('&') == title) return a->menu();
  return nullptr;
}

QAction* actionNamed(QMenu* menu, const QString& text) {
  for (QAction* a : menu->actions())
    if (a->text().remove('&') == text) return a;
  return nullptr;
}

// Opens `menu` as the user does and clicks its item `text`; false when there is no such item.
bool clickMenuItem(QMenu* menu, const QString& text) {
  menu->popup(QPoint(100, 100));
  if (!QTest::qWaitForWindowExposed(menu)) return false;
  QAction* action = actionNamed(menu, text);  // after aboutToShow filled the menu
  if (!action) {
    menu->close();
    return false;
  }
  QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(action).center());
  return true;
}

// Answers the modal dialogs that open next, in turn: each handler gets the dialog that is active and
// returns true when it answered it (false: not the dialog it expected yet, tried again on the next tick).
class DialogDriver : public QObject {
 public:
  using Handler = std::function<bool(QWidget*)>;
  explicit DialogDriver(std::deque<Handler> handlers) : handlers_(std::move(handlers)) {
    connect(&timer_, &QTimer::timeout, this, [this] {
      QWidget* modal = QApplication::activeModalWidget();
      if (!modal || modal == last_ || handlers_.empty()) return;
      if (handlers_.front()(modal)) {
        last_ = modal;
        handlers_.pop_front();
      }
    });
    timer_.start(30);
  }
  bool allAnswered() const { return handlers_.empty(); }

 private:
  QTimer timer_;
  std::deque<Handler> handlers_;
  QWidget* last_ = nullptr;
};

// Clicks `button` of the unsaved-mesh question.
DialogDriver::Handler answer(QMessageBox::StandardButton button) {
  return [button](QWidget* w) {
    auto* box = qobject_cast<QMessageBox*>(w);
    if (!box || !box->button(button)) return false;
    box->button(button)->click();
    return true;
  };
}

// Checks the file dialog's suggestion with `check`, then types `name` (or cancels when it is empty).
DialogDriver::Handler fileDialog(std::function<void(QFileDialog*)> check, QString name) {
  return [check, name](QWidget* w) {
    auto* dialog = qobject_cast<QFileDialog*>(w);
    if (!dialog) return false;
    if (check) check(dialog);
    if (name.isEmpty()) {
      dialog->reject();
      return true;
    }
    // The name in the file name box, then the dialog's Save button (typing would open the completer).
    auto* edit = dialog->findChild<QLineEdit*>("fileNameEdit");
    auto* buttons = dialog->findChild<QDialogButtonBox*>("buttonBox");
    if (!edit || !buttons || !buttons->button(QDialogButtonBox::Save)) return false;
    edit->setText(name);
    QTest::mouseClick(buttons->button(QDialogButtonBox::Save), Qt::LeftButton);
    return true;
  };
}

// The recent-file item of File > Open recent for `name` (the file's name), triggered as a click does.
bool openRecent(QMainWindow* window, const QString& name) {
  QMenu* file = menuNamed(window, "File");
  QAction* recent = file ? actionNamed(file, "Open recent") : nullptr;
  if (!recent || !recent->menu()) return false;
  QAction* item = actionNamed(recent->menu(), name);
  if (!item) return false;
  item->trigger();
  return true;
}

void dropFiles(QWidget* window, const QStringList& paths) {
  QMimeData mime;
  QList<QUrl> urls;
  for (const QString& p : paths) urls << QUrl::fromLocalFile(p);
  mime.setUrls(urls);
  const QPoint at = window->rect().center();
  QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, {});
  QApplication::sendEvent(window, &enter);
  QDropEvent drop(QPointF(at), Qt::CopyAction, &mime, Qt::LeftButton, {});
  QApplication::sendEvent(window, &drop);
}

}  // namespace

class StudioDefectsTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;

  void run(bool started) {
    QVERIFY(started);
    window_->job()->waitForOutcome();
    QVERIFY(!window_->job()->isRunning());
  }
  bool starred() const { return window_->windowTitle().endsWith(" *"); }

 private slots:
  void init() {
    QSettings().clear();  // no recent files or last export folder from an earlier test
    window_ = std::make_unique<MainWindow>();
    window_->setBatchMode(true);  // errors to stderr, no modal dialogs unless a test makes one
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QCOMPARE(window_->openFile(examplePath("examples/case1.input")), QString());
  }
  void cleanup() { window_.reset(); }

  // A long refinement of case 3 runs: opening case 1 by any way (the call, File > Open recent, drag and drop)
  // and undo or redo (their shortcuts) are refused with a message, and the document stays case 3's.
  // A document replaced behind the job's back does not receive its result.
  void aJobsResultGoesOnlyToItsOwnDocument() {
    const QString case3 = examplePath("examples/case3.input"), case1 = examplePath("examples/case1.input");
    QCOMPARE(window_->openFile(case3), QString());
    run(window_->startTriangulation(SwapCriterion::MaxMin));
    run(window_->startTriangulation(SwapCriterion::MinMax));
    QUndoStack* stack = window_->document()->undoStack();
    stack->undo();  // so that there is a step to redo as well
    QCOMPARE(stack->index(), 1);
    const Mesh mesh = window_->document()->domain().mesh;
    window_->refinementPanel()->setMeasure(ShapeMeasure::AspectRatio, 0.0);
    window_->refinementPanel()->setMaxCells(3'000'000);
    QVERIFY(window_->startRefinement());
    QVERIFY(window_->job()->isRunning());
    const int logged = window_->logPanel()->entryCount();

    QVERIFY(window_->openFile(case1).contains("wait for the running operation"));
    QVERIFY(openRecent(window_.get(), "case1.input"));
    dropFiles(window_.get(), {case1});
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QTest::keySequence(window_.get(), QKeySequence::Redo);
    QVERIFY(!window_->runCommandToEnd("undo"));
    QVERIFY(!window_->runCommandToEnd("redo"));
    QVERIFY(window_->job()->isRunning());  // the test must still be within the job
    QCOMPARE(window_->document()->inputPath(), case3);
    QVERIFY(test::sameMesh(window_->document()->domain().mesh, mesh));
    QCOMPARE(stack->index(), 1);
    QCOMPARE(stack->count(), 2);
    // Each refusal is said; undo and redo, by the shortcut or the command, in the one words of their check,
    // logged once each as the command that was refused.
    const QString log = window_->logPanel()->text();
    QVERIFY2(log.count("wait for the running operation") >= 6, qPrintable(log));
    for (const char* step : {"undo", "redo"})
      QVERIFY2(log.count(QString("error: %1: wait for the running operation to finish, or cancel it (cancel)")
                             .arg(step)) == 2,
               qPrintable(log));
    QVERIFY(window_->logPanel()->entryCount() >= logged + 6);

    // Replaced behind the job's back (as nothing in the window can now): the result is dropped.
    PointInput other = readPointFile(case1.toStdString());
    window_->document()->replaceInput(std::move(other), case1);
    window_->job()->cancel();  // a cancelled refinement keeps its mesh so far: a result to deliver
    window_->job()->waitForOutcome();
    QVERIFY(!window_->document()->hasMesh());
    QCOMPARE(window_->document()->inputPath(), case1);
    QCOMPARE(stack->count(), 0);
    QVERIFY(window_->statusBar()->currentMessage().contains("dropped"));
    // And the next job works on the new document.
    run(window_->startTriangulation(SwapCriterion::MaxMin));
    QCOMPARE(window_->document()->domain().mesh.vertexCount(), std::size_t(500));
  }

  // Open recent, drag and drop and quit ask before an unexported mesh is lost: Cancel keeps it, Export runs
  // the export dialog (cancelled there: as Cancel; written: the file opens), Discard opens; batch mode
  // never asks.
  void anUnexportedMeshIsNotLostWithoutAsking() {
    const QString case1 = examplePath("examples/case1.input");
    const std::string dir = test::scratchDirectory("defects_unsaved");
    QCOMPARE(window_->openFile(examplePath("examples/case3.input")), QString());
    QCOMPARE(window_->openFile(case1), QString());  // both in the recent files
    run(window_->startTriangulation(SwapCriterion::MaxMin));
    window_->setBatchMode(false);
    const Mesh mesh = window_->document()->domain().mesh;
    {
      DialogDriver driver({answer(QMessageBox::Cancel)});
      QVERIFY(openRecent(window_.get(), "case3.input"));
      QVERIFY(driver.allAnswered());
      QVERIFY(test::sameMesh(window_->document()->domain().mesh, mesh));
    }
    {
      DialogDriver driver({answer(QMessageBox::Save), fileDialog({}, QString())});
      dropFiles(window_.get(), {examplePath("examples/case3.input")});
      QVERIFY(driver.allAnswered());
      QVERIFY(test::sameMesh(window_->document()->domain().mesh, mesh));  // export cancelled: nothing opened
      QVERIFY(window_->document()->inputPath().endsWith("case1.input"));
    }
    {
      const QString target = QString::fromStdString(dir + "/kept.grid");
      DialogDriver driver({answer(QMessageBox::Save), fileDialog({}, target)});
      QVERIFY(openRecent(window_.get(), "case3.input"));
      QVERIFY(driver.allAnswered());
      QVERIFY(std::filesystem::exists(dir + "/kept.grid"));
      window_->job()->waitForOutcome();  // the file is read off the GUI thread
      QVERIFY(window_->document()->inputPath().endsWith("case3.input"));  // then it opened
      // The grid written is the mesh that was asked about.
      QCOMPARE(window_->openFile(target), QString());
      QCOMPARE(window_->document()->domain().mesh.cellCount(), mesh.cellCount());
    }
    QCOMPARE(window_->openFile(case1), QString());
    run(window_->startTriangulation(SwapCriterion::MaxMin));
    {
      DialogDriver driver({answer(QMessageBox::Discard)});
      QVERIFY(openRecent(window_.get(), "case3.input"));
      QVERIFY(driver.allAnswered());
      window_->job()->waitForOutcome();
      QVERIFY(window_->document()->inputPath().endsWith("case3.input"));
      QVERIFY(!window_->document()->hasMesh());
    }
    run(window_->startTriangulation(SwapCriterion::MaxMin));
    {
      // Quit: Export, then cancel the export dialog: the window stays.
      DialogDriver driver({answer(QMessageBox::Save), fileDialog({}, QString())});
      QVERIFY(!window_->close());
      QVERIFY(driver.allAnswered());
      QVERIFY(window_->isVisible());
    }
    // Batch mode never asks (a question would block here: the driver is not running).
    window_->setBatchMode(true);
    QCOMPARE(window_->openFile(case1), QString());
    run(window_->startTriangulation(SwapCriterion::MaxMin));
    QVERIFY(openRecent(window_.get(), "case3.input"));
    window_->job()->waitForOutcome();
    QVERIFY(window_->document()->inputPath().endsWith("case3.input"));
  }

  // Each panel shows the progress of its own jobs, finished when they end; opening a document clears all of
  // them with the pass tables and the pick label.
  void eachPanelOwnsItsProgress() {
    JobProgress* tri = window_->triangulatePanel()->progress();
    JobProgress* refine = window_->refinementPanel()->progress();
    JobProgress* smooth = window_->smoothingPanel()->progress();
    QCOMPARE(window_->openFile(examplePath("examples/case3.input")), QString());
    run(window_->startTriangulation(SwapCriterion::MaxMin));
    QCOMPARE(tri->value(), tri->maximum());
    QVERIFY2(tri->text().contains("done"), qPrintable(tri->text()));
    QVERIFY(refine->text().isEmpty() && smooth->text().isEmpty());
    const QString triangulated = tri->text();

    window_->refinementPanel()->setMaxCells(3001);
    run(window_->startRefinement());
    QCOMPARE(refine->value(), refine->maximum());
    QVERIFY2(refine->text().contains("done") && !refine->text().contains(" of "), qPrintable(refine->text()));
    QCOMPARE(tri->text(), triangulated);  // the refinement's stages never reached the Triangulate panel
    QVERIFY(window_->refinementPanel()->passCount() >= 2);

    run(window_->startSmoothing());
    QCOMPARE(smooth->value(), smooth->maximum());
    QVERIFY2(smooth->text().contains("done"), qPrintable(smooth->text()));
    QCOMPARE(tri->text(), triangulated);

    // A cancelled job says so and leaves no stage count behind.
    window_->refinementPanel()->setMaxCells(3'000'000);
    window_->refinementPanel()->setMeasure(ShapeMeasure::AspectRatio, 0.0);
    QVERIFY(window_->startRefinement());
    QTRY_VERIFY(refine->text().contains(" of "));  // live progress while it runs
    window_->job()->cancel();
    window_->job()->waitForOutcome();
    QVERIFY2(!refine->text().contains(" of "), qPrintable(refine->text()));
    QVERIFY(!refine->isRunning());

    QTest::mouseClick(window_->view(), Qt::LeftButton, {}, window_->view()->rect().center());
    auto* pick = window_->statusBar()->findChild<QLabel*>("pickLabel");
    QVERIFY(pick && !pick->text().isEmpty());
    QCOMPARE(window_->openFile(examplePath("examples/case1.input")), QString());
    for (JobProgress* p : {tri, refine, smooth, window_->adaptPanel()->progress()}) {
      QCOMPARE(p->value(), 0);
      QVERIFY(p->text().isEmpty());
    }
    QCOMPARE(window_->refinementPanel()->passCount(), 0);
    QCOMPARE(window_->adaptPanel()->passCount(), 0);
    QVERIFY(pick->text().isEmpty());
  }

  // The export dialog suggests the input's name with the export's extension, in the folder last exported to,
  // and adds the extension to a name typed without one.
  void exportDialogsSuggestANameAndAddTheExtension() {
    run(window_->startTriangulation(SwapCriterion::MaxMin));
    const std::string dir = test::scratchDirectory("defects_export_names");
    const QString folder = QString::fromStdString(dir);
    QMenu* file = menuNamed(window_.get(), "File");
    QVERIFY(file);
    const auto exportItem = [&](const QString& text) { return actionNamed(file, text); };
    QVERIFY(exportItem("Export HARLEY grid…"));
    QString suggested;
    const auto remember = [&](QFileDialog* d) { suggested = d->selectedFiles().value(0); };
    {
      // The first export: the input's folder and name.
      DialogDriver driver({fileDialog(remember, folder + "/typed")});
      exportItem("Export HARLEY grid…")->trigger();
      QVERIFY(driver.allAnswered());
      QCOMPARE(QFileInfo(suggested).fileName(), QString("case1.grid"));
      QCOMPARE(QFileInfo(suggested).absolutePath(),
               QFileInfo(examplePath("examples/case1.input")).absolutePath());
      QVERIFY(std::filesystem::exists(dir + "/typed.grid"));
      QVERIFY(!std::filesystem::exists(dir + "/typed"));
    }
    {
      // The next: the folder last exported to, the right extension for VTU.
      DialogDriver driver({fileDialog(remember, "second")});
      exportItem("Export VTU…")->trigger();
      QVERIFY(driver.allAnswered());
      QCOMPARE(suggested, QDir(folder).filePath("case1.vtu"));
      QVERIFY(std::filesystem::exists(dir + "/second.vtu"));
    }
    {
      DialogDriver driver({fileDialog(remember, "picture")});
      exportItem("Export picture (PNG)…")->trigger();
      QVERIFY(driver.allAnswered());
      QCOMPARE(suggested, QDir(folder).filePath("case1.png"));
      QVERIFY(!QImage(folder + "/picture.png").isNull());
    }
    {
      // A name with an extension of its own keeps it.
      DialogDriver driver({fileDialog(remember, "own.dat")});
      exportItem("Export HARLEY grid…")->trigger();
      QVERIFY(driver.allAnswered());
      QVERIFY(std::filesystem::exists(dir + "/own.dat"));
      QVERIFY(!std::filesystem::exists(dir + "/own.dat.grid"));
    }
  }

  // The star reads the stack after its index moved: undo back to the exported mesh clears it, redo past it
  // sets it, and so on through a sequence of operations, undos, redos and exports.
  void theTitlesStarFollowsTheUndoStack() {
    QUndoStack* stack = window_->document()->undoStack();
    QVERIFY(!starred());
    run(window_->startTriangulation(SwapCriterion::MaxMin));
    QVERIFY(starred());
    const std::string dir = test::scratchDirectory("defects_title");
    QCOMPARE(window_->exportGrid(QString::fromStdString(dir + "/a.grid")), QString());
    QVERIFY(!starred());
    run(window_->startTriangulation(SwapCriterion::MinMax));
    QVERIFY(starred());
    stack->undo();  // back to the exported mesh
    QVERIFY(!starred());
    stack->undo();  // before it
    QVERIFY(starred());
    stack->redo();
    QVERIFY(!starred());
    stack->redo();
    QVERIFY(starred());
    // Each change of the star agrees with the stack at that moment.
    for (int k = 0; k < 2; ++k) {
      stack->undo();
      QCOMPARE(starred(), !stack->isClean());
    }
    QCOMPARE(stack->index(), 0);
    stack->redo();
    QVERIFY(!starred());  // the exported mesh again
    stack->redo();
    QVERIFY(starred());
    QCOMPARE(window_->exportGrid(QString::fromStdString(dir + "/b.grid")), QString());
    QVERIFY(!starred());
    stack->undo();
    QCOMPARE(starred(), !stack->isClean());
    QVERIFY(starred());
  }

  // Issue 17: the console's `open` asks before an unexported mesh is lost, with the question File > Open
  // recent asks (the same buttons); Cancel keeps the edited mesh, its undo history and its star, and the
  // command fails saying why; Discard opens the file.
  void theConsolesOpenAsksAsTheMenusDo() {
    const QString grid = examplePath("examples/case4/channel.grid");
    const QString case1 = examplePath("examples/case1.input");
    QCOMPARE(window_->openFile(grid), QString());
    QCOMPARE(window_->openSolution(examplePath("examples/case4/channel.soln")), QString());
    window_->setBatchMode(false);
    ConsolePanel* console = window_->consolePanel();
    QLineEdit* input = console->input();
    const auto type = [input](const QString& line) {
      input->setFocus();
      QTest::keyClicks(input, line);
      QTest::keyClick(input, Qt::Key_Return);
    };
    type("insert-vertex 1.0 0.5");
    QVERIFY(starred());
    const std::size_t vertices = window_->document()->domain().mesh.vertexCount();
    const int steps = window_->document()->undoStack()->count();
    // Records the question's buttons, then clicks Cancel.
    const auto cancelNoting = [](QStringList& buttons) {
      return [&buttons](QWidget* w) {
        auto* box = qobject_cast<QMessageBox*>(w);
        if (!box || !box->button(QMessageBox::Cancel)) return false;
        for (QAbstractButton* b : box->buttons()) buttons << b->text();
        buttons.sort();
        box->button(QMessageBox::Cancel)->click();
        return true;
      };
    };
    QStringList fromConsole, fromMenu;
    {
      DialogDriver driver({cancelNoting(fromConsole)});
      type("open \"" + case1 + "\"");
      QVERIFY(driver.allAnswered());
    }
    window_->job()->waitForOutcome();
    QCOMPARE(window_->document()->inputPath(), grid);
    QCOMPARE(window_->document()->domain().mesh.vertexCount(), vertices);
    QCOMPARE(window_->document()->undoStack()->count(), steps);
    QVERIFY(window_->document()->undoStack()->canUndo());
    QVERIFY(starred());
    const QString transcript = console->transcript();
    QVERIFY2(transcript.contains("line 2: open: ") && transcript.contains("kept"), qPrintable(transcript));
    {
      DialogDriver driver({cancelNoting(fromMenu)});
      QVERIFY(openRecent(window_.get(), "case1.input"));
      QVERIFY(driver.allAnswered());
    }
    QCOMPARE(fromConsole, fromMenu);
    QCOMPARE(fromConsole.size(), 3);
    QCOMPARE(window_->document()->inputPath(), grid);
    {
      DialogDriver driver({answer(QMessageBox::Discard)});
      type("open \"" + case1 + "\"");
      QVERIFY(driver.allAnswered());
    }
    window_->job()->waitForOutcome();
    QCOMPARE(window_->document()->inputPath(), case1);
    QVERIFY(!starred());
  }

  // Issue 17: only an export that opens again as this document (the grid) marks it saved. After a .vtu
  // (the command, and File > Export VTU with its dialog) and a .pvtu the star stays and closing asks; after
  // the grid it is clean and closing does not ask.
  void onlyAGridExportMarksTheDocumentSaved() {
    run(window_->startTriangulation(SwapCriterion::MaxMin));
    QVERIFY(starred());
    const std::string dir = test::scratchDirectory("defects_saved_by_grid");
    const QString folder = QString::fromStdString(dir);
    QVERIFY(window_->runCommandToEnd("export-vtu", {folder + "/a.vtu"}));
    QVERIFY(std::filesystem::exists(dir + "/a.vtu"));
    QVERIFY(starred());
    {
      DialogDriver driver({fileDialog({}, folder + "/b.vtu")});
      QMenu* file = menuNamed(window_.get(), "File");
      QVERIFY(file && actionNamed(file, "Export VTU…"));
      actionNamed(file, "Export VTU…")->trigger();
      QVERIFY(driver.allAnswered());
    }
    QVERIFY(std::filesystem::exists(dir + "/b.vtu"));
    QVERIFY(starred());
    QVERIFY(window_->runCommandToEnd("partition", {"2"}));
    QVERIFY(window_->runCommandToEnd("export-pvtu", {folder + "/c.pvtu"}));
    QVERIFY(std::filesystem::exists(dir + "/c.pvtu"));
    QVERIFY(starred());
    window_->setBatchMode(false);
    {
      DialogDriver driver({answer(QMessageBox::Cancel)});
      QVERIFY(!window_->close());
      QVERIFY(driver.allAnswered());
      QVERIFY(window_->isVisible());
    }
    QVERIFY(window_->runCommandToEnd("export-grid", {folder + "/d.grid"}));
    QVERIFY(!starred());
    QVERIFY(window_->close());  // no question: nothing would be lost
  }

  // The message of an operation is drawn where it can be read: the pick label (now showing a cell) leaves
  // the bar's left part to it, and the message's own pixels are there.
  void statusMessagesAreVisibleBesideThePickLabel() {
    run(window_->startTriangulation(SwapCriterion::MaxMin));
    QTest::qWait(50);
    const QPoint centre = window_->view()->rect().center();
    QTest::mouseClick(window_->view(), Qt::LeftButton, {}, centre);
    auto* pick = window_->statusBar()->findChild<QLabel*>("pickLabel");
    QVERIFY(pick);
    QVERIFY2(pick->text().startsWith("Cell "), qPrintable(pick->text()));
    // A message given after the pick.
    QCOMPARE(window_->openFile(examplePath("examples/case1.input")), QString());
    run(window_->startTriangulation(SwapCriterion::MinMax));
    QTest::mouseClick(window_->view(), Qt::LeftButton, {}, centre);
    QTest::qWait(50);
    const QString message = window_->statusBar()->currentMessage();
    QVERIFY2(message.contains("cells"), qPrintable(message));
    const int needed = window_->statusBar()->fontMetrics().horizontalAdvance(message);
    QVERIFY2(pick->isVisible() && pick->geometry().left() > needed,
             qPrintable(QString("the pick label starts at x = %1; the message needs %2 px")
                            .arg(pick->geometry().left())
                            .arg(needed)));
    // The text is drawn: dark pixels in the message's part of the bar.
    const QImage bar = window_->statusBar()->grab().toImage();
    int dark = 0;
    for (int y = 0; y < bar.height(); ++y)
      for (int x = 0; x < std::min(needed, pick->geometry().left()); ++x)
        dark += qGray(bar.pixel(x, y)) < 100;
    QVERIFY2(dark > 20, qPrintable(QString("%1 dark pixels where the message is").arg(dark)));
  }

  // The log keeps every message and error of the session, stamped with the time.
  void theLogKeepsEveryMessageAndError() {
    LogPanel* log = window_->logPanel();
    QVERIFY(log);
    QVERIFY(log->text().contains("Opened") && log->text().contains("case1.input"));
    run(window_->startTriangulation(SwapCriterion::MaxMin));
    const QString triangulated = window_->statusBar()->currentMessage();
    QVERIFY(!triangulated.isEmpty());
    QVERIFY(!window_->startRefinement());  // a point cloud: refused with an error
    QVERIFY(log->text().contains(triangulated));
    QVERIFY(log->text().contains(QRegularExpression("error: Cannot refine: Refinement works on a domain")));
    // Two identical messages are two entries.
    const int before = log->entryCount();
    run(window_->startTriangulation(SwapCriterion::MaxMin));
    run(window_->startTriangulation(SwapCriterion::MaxMin));
    QCOMPARE(log->entryCount(), before + 2);
    const QStringList lines = log->text().split('\n');
    QCOMPARE(lines.size(), log->entryCount());
    for (const QString& line : lines)
      QVERIFY2(line.contains(QRegularExpression("^\\d\\d:\\d\\d:\\d\\d  ")), qPrintable(line));
  }

  // View > Panels brings back any closed dock, including the log and a dock added after the menus were made.
  void viewPanelsBringsBackEveryDock() {
    QMenu* viewMenu = menuNamed(window_.get(), "View");
    QVERIFY(viewMenu);
    QAction* panelsItem = actionNamed(viewMenu, "Panels");
    QVERIFY(panelsItem && panelsItem->menu());
    auto* late = new QDockWidget("Late panel", window_.get());
    late->setObjectName("lateDock");
    late->setWidget(new QLabel("late"));
    window_->addDockWidget(Qt::RightDockWidgetArea, late);
    const QList<QDockWidget*> docks = window_->findChildren<QDockWidget*>();
    QVERIFY(docks.size() >= 9);
    QVERIFY(std::any_of(docks.begin(), docks.end(), [](auto* d) { return d->objectName() == "logDock"; }));
    for (QDockWidget* dock : docks) {
      dock->close();
      QTest::qWait(10);
      QVERIFY(!dock->isVisible());
      QVERIFY2(clickMenuItem(panelsItem->menu(), dock->windowTitle()), qPrintable(dock->windowTitle()));
      QTRY_VERIFY2(dock->isVisible(), qPrintable(dock->windowTitle()));
    }
  }

  // The studio's .vtu of a curve domain: the points are the vertices of cells (the box corners round the
  // curves are not written), so the bounds are the domain's.
  void aCurveDomainsVtuHasTheDomainsBounds() {
    const QString input = examplePath("examples/case3.input");
    QCOMPARE(window_->openFile(input), QString());
    run(window_->startTriangulation(SwapCriterion::MaxMin));
    const std::string dir = test::scratchDirectory("defects_vtu");
    QCOMPARE(window_->exportVtu(QString::fromStdString(dir + "/case3.vtu")), QString());
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName((dir + "/case3.vtu").c_str());
    reader->Update();
    vtkUnstructuredGrid* grid = reader->GetOutput();
    const PointInput in = readPointFile(input.toStdString());
    std::size_t points = in.interior.size();
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (const auto& curve : in.curves) {
      points += curve.points.size();
      for (const Point2& p : curve.points) {
        lo[0] = std::min(lo[0], p.x), lo[1] = std::min(lo[1], p.y);
        hi[0] = std::max(hi[0], p.x), hi[1] = std::max(hi[1], p.y);
      }
    }
    // Every input point of case 3 is a vertex (none outside, none merged): the .vtu has those and no more.
    QVERIFY2(window_->statusBar()->currentMessage().count("skipped") == 0,
             qPrintable(window_->statusBar()->currentMessage()));
    QCOMPARE(grid->GetNumberOfPoints(), vtkIdType(points));
    double b[6];
    grid->GetBounds(b);
    QCOMPARE(b[0], lo[0]);
    QCOMPARE(b[1], hi[0]);
    QCOMPARE(b[2], lo[1]);
    QCOMPARE(b[3], hi[1]);
    std::vector<bool> used(std::size_t(grid->GetNumberOfPoints()), false);
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
      for (int i = 0; i < 3; ++i) used[std::size_t(grid->GetCell(c)->GetPointId(i))] = true;
    QVERIFY(std::all_of(used.begin(), used.end(), [](bool u) { return u; }));
  }
};

int main(int argc, char** argv) {
  return test::runStudioTest<StudioDefectsTest>(argc, argv, [] {
    QApplication::setApplicationName("StudioDefectsTest");
    QApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
  });
}

#include "StudioDefectsTest.moc"
