// Every action is a command (issue 16, item 3): each QAction of the main window's menus and toolbars (the
// editing tools included) and each button of a panel that runs an operation names a registered command in
// the binding table (commands/ActionBinding.h), and triggering it runs exactly that command through the
// registry (so the console echoes it, issue 17 item 4). Region refine and smooth, the view toggles, the
// panels' visibility (a dock's own close button too) and dropped files are commands; the registry answers
// "busy" for every command.
#include <QAbstractButton>
#include <QDialog>
#include <QDockWidget>
#include <QDropEvent>
#include <QMenuBar>
#include <QMimeData>
#include <QPointer>
#include <QPushButton>
#include <QSignalSpy>
#include <QToolBar>
#include <QUrl>
#include <QtTest>

#include "MainWindow.h"
#include "commands/ActionBinding.h"
#include "commands/CommandRegistry.h"
#include "model/DisplaySettings.h"
#include "model/EngineJob.h"
#include "model/OperationSettings.h"
#include "panels/ConsolePanel.h"
#include "panels/DisplayPanel.h"
#include "panels/LogPanel.h"
#include "panels/QualityPanel.h"
#include "render/MeshView.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"
#include "tools/EditToolbar.h"

using namespace harley;
using namespace harley::ui;

namespace {

QString example(const char* relative) { return QString::fromStdString(test::sourcePath(relative)); }

// Every action reachable from the menu bar (submenus filled as opening them fills them) and the toolbars.
QList<QAction*> windowActions(MainWindow& w) {
  QList<QAction*> out;
  std::function<void(QMenu*)> walk = [&](QMenu* menu) {
    emit menu->aboutToShow();  // View > Panels fills itself here
    for (QAction* a : menu->actions()) {
      if (a->isSeparator()) continue;
      if (a->menu())
        walk(a->menu());
      else
        out << a;
    }
  };
  for (QAction* top : w.menuBar()->actions())
    if (top->menu()) walk(top->menu());
  for (QToolBar* bar : w.findChildren<QToolBar*>())
    for (QAction* a : bar->actions())
      if (!a->isSeparator() && !out.contains(a)) out << a;
  return out;
}

// The buttons of the docked panels.
QList<QPushButton*> panelButtons(MainWindow& w) {
  QList<QPushButton*> out;
  for (QDockWidget* dock : w.findChildren<QDockWidget*>())
    for (QPushButton* b : dock->findChildren<QPushButton*>()) out << b;
  return out;
}

QString label(const QObject* o) {
  if (auto* a = qobject_cast<const QAction*>(o)) return a->text() + " (" + a->objectName() + ")";
  if (auto* b = qobject_cast<const QAbstractButton*>(o)) return b->text() + " (" + b->objectName() + ")";
  return o->objectName();
}

bool asks(const QObject* o) { return o->property(kCommandAsksProperty).toBool(); }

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

class ActionBindingTest : public QObject, test::StudioWindowFixture {
  Q_OBJECT

  CommandRegistry& registry() { return *window_->commands(); }

  // A line of the table parses as its command's arguments.
  void verifyParses(const QObject* o, bool checked) {
    const QString line = boundCommandLine(o, checked);
    const ParsedCommand p = registry().parse(line);
    QVERIFY2(p.error.isEmpty(), qPrintable(label(o) + ": " + line + ": " + p.error));
  }

  // Case 3 triangulated: a domain mesh for the operations and the edits.
  void openCase3() {
    QVERIFY(window_->runCommandToEnd("open", {"--discard", example("examples/case3.input")}));
    QVERIFY(window_->runCommandToEnd("triangulate", {"maxmin"}));
  }

  // Triggers `fire`, waits for any job it started, and checks the first command it ran was `expected`.
  void verifyRuns(const QString& what, const QString& expected, const std::function<void()>& fire) {
    QSignalSpy started(&registry(), &CommandRegistry::commandStarted);
    fire();
    window_->job()->waitForOutcome();
    QCoreApplication::processEvents();
    QVERIFY2(!started.isEmpty(), qPrintable(what + ": ran no command (expected " + expected + ")"));
    QCOMPARE(started.first().at(0).toString(), expected);
  }

  // Starts a refinement long enough to be cancelled.
  void startLongJob() {
    RefineSettings s = window_->operationSettings()->refine();
    s.target = 0;
    s.maxCells = 3'000'000;
    window_->operationSettings()->setRefine(s);
    QVERIFY(window_->startRefinement());
    QVERIFY(window_->job()->isRunning());
  }

 private slots:
  void init() { QVERIFY(openWindow()); }
  void cleanup() { closeWindow(); }

  // The table: every action and panel button names a registered command whose line parses; a control with
  // no command must say why. One without either fails here.
  void everyActionAndButtonNamesARegisteredCommand() {
    window_->runCommandToEnd("open",
                             {example("examples/case1.input")});  // a recent file in File > Open recent
    const QList<QAction*> actions = windowActions(*window_);
    QVERIFY(actions.size() >= 40);
    QStringList missing;
    for (QAction* a : actions) {
      const QString name = a->property(kCommandProperty).toString();
      if (name.isEmpty()) {
        missing << label(a);
        continue;
      }
      QVERIFY2(registry().isAvailable(name), qPrintable(label(a) + ": " + name));
      if (!asks(a)) {
        verifyParses(a, true);
        verifyParses(a, false);
      }
    }
    for (QPushButton* b : panelButtons(*window_)) {
      const QString name = b->property(kCommandProperty).toString();
      if (name.isEmpty() && b->property(kNotACommandProperty).toString().isEmpty()) {
        missing << label(b);
        continue;
      }
      if (name.isEmpty()) continue;
      QVERIFY2(registry().isAvailable(name), qPrintable(label(b) + ": " + name));
      if (!asks(b)) verifyParses(b, false);
    }
    QVERIFY2(missing.isEmpty(), qPrintable("not bound to a command: " + missing.join(", ")));
    // The controls issue 16 names are among them, as commands.
    QStringList bound;
    for (QAction* a : actions) bound << a->property(kCommandProperty).toString();
    for (const char* name : {"show", "box-zoom", "panel", "tool", "refine-region", "smooth-region",
                             "clear-region", "undo-limit", "about", "fit", "undo", "redo", "quit"})
      QVERIFY2(bound.contains(name), name);
  }

  // Triggering each action (and clicking each panel button) that takes no further answer runs its bound
  // command line through the registry, and nothing else first.
  void triggeringEachActionRunsItsCommand() {
    openCase3();
    int triggered = 0;
    QStringList skipped;
    // Guarded: opening a recent file rebuilds the recent menu, deleting its items.
    QList<QPointer<QAction>> actions;
    for (QAction* a : windowActions(*window_)) actions << a;
    for (const QPointer<QAction>& a : actions) {
      if (!a) continue;
      const QString name = a->property(kCommandProperty).toString();
      if (asks(a) || name == "quit") continue;  // quit would close the window under the test
      if (name == "cancel") startLongJob();
      if (!a->isEnabled()) {
        skipped << label(a);
        continue;
      }
      const bool willCheck = a->isCheckable() ? !a->isChecked() : false;
      verifyRuns(label(a), boundCommandLine(a, willCheck), [&a] { a->trigger(); });
      if (QTest::currentTestFailed()) return;
      ++triggered;
      for (QWidget* top : QApplication::topLevelWidgets())  // the About box, the guide's window
        if (top != window_.get() && top->isVisible() && qobject_cast<QDialog*>(top)) top->close();
    }
    for (QPushButton* b : panelButtons(*window_)) {
      const QString name = b->property(kCommandProperty).toString();
      if (name.isEmpty() || asks(b)) continue;
      if (name == "cancel") startLongJob();
      if (!b->isEnabled()) {
        skipped << label(b);
        continue;
      }
      verifyRuns(label(b), boundCommandLine(b), [b] { QTest::mouseClick(b, Qt::LeftButton); });
      if (QTest::currentTestFailed()) return;
      ++triggered;
    }
    // The Edit menu's undo and redo are enabled here (a triangulation to undo); every other disabled
    // control is a button of an operation that needs what case 3 lacks (a solution, a partition).
    QVERIFY2(triggered >= 35, qPrintable(QString::number(triggered) + "; skipped " + skipped.join(", ")));
    for (const QString& s : skipped)
      QVERIFY2(s.contains("adapt", Qt::CaseInsensitive) || s.contains("Colour by part") ||
                   s.contains("Fiedler") || s.contains("Smooth region") || s.contains("Refine region") ||
                   s.contains("Clear region") || s.contains("Undo") || s.contains("Redo"),
               qPrintable("disabled unexpectedly: " + s));
  }

  // The View menu's toggles run `show ITEM on|off`, and the command sets the display store the Display
  // panel, the menu and the view follow: the same state either way.
  void viewTogglesAndTheShowCommandAgree() {
    openCase3();
    QAction* vertices = window_->findChild<QAction*>("showVertices");
    QVERIFY(vertices && !vertices->isChecked());
    verifyRuns("Show vertices", "show vertices on", [vertices] { vertices->trigger(); });
    QVERIFY(window_->displaySettings()->options().vertices);
    QVERIFY(window_->displayPanel()->options().vertices);
    QVERIFY(window_->view()->displayOptions().vertices);
    QVERIFY(window_->runCommandToEnd("show", {"vertices", "off"}));
    QVERIFY(!vertices->isChecked());
    QVERIFY(!window_->displayPanel()->options().vertices);
    QVERIFY(!window_->view()->displayOptions().vertices);
    QVERIFY(window_->runCommandToEnd("show", {"edges", "off"}));
    QCOMPARE(window_->view()->displayOptions().edges, EdgeMode::Hidden);
    QVERIFY(!window_->runCommandToEnd("show", {"vertices", "auto"}));  // auto is for the edges only
    // The panels: hidden and shown again by the command, the Panels menu's item following.
    auto* log = window_->findChild<QDockWidget*>("logDock");
    QVERIFY(window_->runCommandToEnd("panel", {"log", "off"}));
    QTRY_VERIFY(!log->isVisible());
    QVERIFY(window_->runCommandToEnd("panel", {"log", "on"}));
    QTRY_VERIFY(log->isVisible());
    QVERIFY(!window_->runCommandToEnd("panel", {"nonesuch", "on"}));
    // colour-by and mark-worst set the store, which the panels show.
    QVERIFY(window_->runCommandToEnd("colour-by", {"aspect-ratio"}));
    QCOMPARE(window_->displayPanel()->colourBy().kind, ColourBy::Kind::Quality);
    QCOMPARE(window_->displayPanel()->colourBy().quality, CellMeasure::AspectRatio);
    QVERIFY(window_->runCommandToEnd("mark-worst", {"on"}));
    QVERIFY(window_->qualityPanel()->markWorst());
    QVERIFY(window_->view()->markedCellCount() > 0);
    // The tools.
    QVERIFY(window_->runCommandToEnd("tool", {"lasso"}));
    QCOMPARE(window_->editing()->tool(), EditToolbar::Tool::LassoRegion);
    QVERIFY(window_->editing()->toolAction(EditToolbar::Tool::LassoRegion)->isChecked());
  }

  // A dock's own close button (its title bar's) runs `panel NAME off`, as View > Panels does, so the
  // console echoes it and the log has it; the command brings it back.
  void aDocksCloseButtonRunsThePanelCommand() {
    auto* quality = window_->findChild<QDockWidget*>("qualityDock");
    QVERIFY(quality && quality->isVisible());
    auto* close = quality->findChild<QAbstractButton*>("qt_dockwidget_closebutton");
    QVERIFY(close && close->isVisible());
    QSignalSpy finished(window_->commands(), &CommandRegistry::commandFinished);
    QTest::mouseClick(close, Qt::LeftButton);
    QTRY_VERIFY(!quality->isVisible());
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toString(), QString("panel quality off"));
    QVERIFY2(window_->consolePanel()->transcript().contains("panel quality off"),
             qPrintable(window_->consolePanel()->transcript()));
    QVERIFY2(window_->logPanel()->text().contains("panel quality off"),
             qPrintable(window_->logPanel()->text()));
    QVERIFY(window_->runCommandToEnd("panel", {"quality", "on"}));
    QTRY_VERIFY(quality->isVisible());
  }

  // The Box tool's Refine region runs `refine-region box X0 Y0 X1 Y1`, and that line run again after undo
  // makes the same mesh; the Lasso's Smooth region runs `smooth-region polygon ...`.
  void regionToolsRunTheRegionCommands() {
    openCase3();
    MeshView* view = window_->view();
    QAction* box = window_->editing()->toolAction(EditToolbar::Tool::BoxRegion);
    verifyRuns("Box", "tool box", [box] { box->trigger(); });
    RefineSettings target = window_->operationSettings()->refine();
    target.measure = ShapeMeasure::MinAngle;
    target.target = 30;
    window_->operationSettings()->setRefine(target);
    // A box round the airfoil, where the triangulation's cells are long and few meet 30 degrees.
    QVERIFY(window_->runCommandToEnd("fit"));
    const QPoint from = view->widgetAt({-2.0, -2.0}).toPoint(), to = view->widgetAt({4.0, 2.0}).toPoint();
    QTest::mousePress(view, Qt::LeftButton, {}, from);
    QTest::mouseMove(view, to);
    QTest::mouseRelease(view, Qt::LeftButton, {}, to);
    QAction* refine = window_->editing()->refineRegionAction();
    QVERIFY(refine->isEnabled());
    const std::size_t before = window_->document()->view().mesh->cellCount();
    QSignalSpy started(&registry(), &CommandRegistry::commandStarted);
    refine->trigger();
    window_->job()->waitForOutcome();
    QCoreApplication::processEvents();
    QCOMPARE(started.size(), 1);
    const QString line = started.first().at(0).toString();
    QVERIFY2(line.startsWith("refine-region box "), qPrintable(line));
    const std::size_t refined = window_->document()->view().mesh->cellCount();
    QVERIFY2(refined > before, qPrintable(QString("%1 -> %2: %3 / %4")
                                              .arg(before)
                                              .arg(refined)
                                              .arg(line, window_->logPanel()->text().right(400))));
    QVERIFY(window_->runCommandToEnd("undo"));
    QCOMPARE(window_->document()->view().mesh->cellCount(), before);
    const ParsedCommand again = registry().parse(line);
    QVERIFY(!registry().runToEnd(again).failedNow());
    QCOMPARE(window_->document()->view().mesh->cellCount(), refined);

    QAction* lasso = window_->editing()->toolAction(EditToolbar::Tool::LassoRegion);
    lasso->trigger();
    const std::vector<Point2> path{{-2.0, -2.0}, {4.0, -2.0}, {4.0, 2.0}, {-2.0, 2.0}};
    QTest::mousePress(view, Qt::LeftButton, {}, view->widgetAt(path[0]).toPoint());
    for (const Point2& p : path) QTest::mouseMove(view, view->widgetAt(p).toPoint());
    QTest::mouseRelease(view, Qt::LeftButton, {}, view->widgetAt(path.back()).toPoint());
    QAction* smooth = window_->editing()->smoothRegionAction();
    QVERIFY(smooth->isEnabled());
    started.clear();
    smooth->trigger();
    window_->job()->waitForOutcome();
    QCoreApplication::processEvents();
    QCOMPARE(started.size(), 1);
    QVERIFY2(started.first().at(0).toString().startsWith("smooth-region polygon "),
             qPrintable(started.first().at(0).toString()));
    // Typed by hand: a box with the wrong count of numbers, a degenerate polygon, are refused with why.
    QVERIFY(!registry().parse("refine-region box 0 0 1").error.isEmpty());
    QVERIFY(registry().parse("refine-region polygon 0 0 1 0").error.contains("three or more points"));
    QVERIFY(
        registry().parse("refine-region box 0 0 1 1 min-angle 20 aspect-ratio 2").error.contains("not both"));
  }

  // Files dropped on the window are the `drop` command (one file that replaces the document: `open`).
  void aDropIsTheDropCommand() {
    const QString grid = example("examples/case4/channel.grid"),
                  soln = example("examples/case4/channel.soln");
    verifyRuns("drop", "drop " + soln + ' ' + grid, [this, grid, soln] {
      dropFiles(window_.get(), {soln, grid});
    });
    QVERIFY(window_->document()->hasMesh());
    QVERIFY(window_->document()->view().solution);
    verifyRuns("drop one", "open " + example("examples/case1.input"),
               [this] { dropFiles(window_.get(), {example("examples/case1.input")}); });
    QVERIFY(window_->document()->hasInput());
  }

  // While a job runs, every command that changes the document is refused by the registry, typed (Busy),
  // with one wording; the view's commands still run.
  void theRegistryAnswersBusyForEveryCommand() {
    openCase3();
    startLongJob();
    const quint64 revision = window_->document()->revision();
    int refused = 0;
    for (const QString& name : registry().names()) {
      const auto command = registry().find(name);
      if (command->whileBusy) continue;
      ParsedCommand p;  // no arguments: the busy answer comes before the handler and its arguments
      p.text = p.name = name;
      p.command = command;
      const CommandResult r = registry().runToEnd(p);
      QVERIFY2(r.failedNow() && r.refusal == CommandRefusal::Busy, qPrintable(name));
      QCOMPARE(r.message, CommandRegistry::busyMessage());
      ++refused;
    }
    QVERIFY(refused >= 25);
    QVERIFY(window_->job()->isRunning());
    QCOMPARE(window_->document()->revision(), revision);  // nothing changed it
    QVERIFY(window_->runCommandToEnd("show", {"vertices", "on"}));
    QVERIFY(window_->runCommandToEnd("cancel"));
    window_->job()->waitForOutcome();
  }
};

int main(int argc, char** argv) { return test::runStudioTest<ActionBindingTest>(argc, argv); }

#include "ActionBindingTest.moc"
