#include "MainWindow.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QAbstractButton>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTextStream>
#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "DisplayBinding.h"
#include "KeyboardRules.h"
#include "commands/ActionBinding.h"
#include "commands/CommandRegistry.h"
#include "commands/EditCommands.h"
#include "commands/RegionCommands.h"
#include "commands/SolverCommands.h"
#include "commands/StudioCommands.h"
#include "commands/ViewCommands.h"
#include "domain/CurveValidation.h"
#include "io/PointFile.h"
#include "model/AppResources.h"
#include "model/DeferredCopy.h"
#include "model/DisplaySettings.h"
#include "model/Fields.h"
#include "model/GridSnapshot.h"
#include "model/MeshOperations.h"
#include "model/OpenFile.h"
#include "model/OperationSettings.h"
#include "model/PassRelay.h"
#include "model/Settings.h"
#include "model/SizeFieldTask.h"
#include "model/UnsavedChanges.h"
#include "panels/AboutDialog.h"
#include "panels/AdaptPanel.h"
#include "panels/ConsolePanel.h"
#include "panels/DisplayPanel.h"
#include "panels/ExportDialog.h"
#include "panels/InputPanel.h"
#include "panels/JobProgress.h"
#include "panels/LogPanel.h"
#include "panels/PanelsMenu.h"
#include "panels/PartitionPanel.h"
#include "panels/QualityPanel.h"
#include "panels/RefinementPanel.h"
#include "panels/SettingsBinding.h"
#include "panels/SmoothingPanel.h"
#include "panels/SolverFileDialogs.h"
#include "panels/TriangulatePanel.h"
#include "panels/ViewActions.h"
#include "render/MeshView.h"
#include "render/PartitionOverlay.h"
#include "size/ResampleInput.h"
#include "tools/EditToolbar.h"
#include "util/Errors.h"

namespace harley::ui {

namespace {

const char* criterionName(SwapCriterion c) { return c == SwapCriterion::MaxMin ? "MaxMin" : "MinMax"; }

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("HARLEY Studio"));
  setWindowIcon(applicationIcon());
  view_ = new MeshView;
  setCentralWidget(view_);
  job_ = new EngineJob(this);
  settings_ = new OperationSettings(this);
  display_ = new DisplaySettings(this);
  commands_ = new CommandRegistry(job_, this);
  buildDocks();
  buildPartition();
  bindSettings();
  buildSizePanel();
  buildLayerPanel();
  EditToolbar::Options editing;
  editing.busy = [this] { return job_->isRunning(); };
  editing.refinement = [this] {
    RegionRefinementOptions o;
    o.refinement = settings_->refine().options();
    o.maxNewCells = o.refinement.maxCells;
    return o;
  };
  editing.smoothing = [this] {
    RegionSmoothingOptions o;
    o.coefficient = settings_->smooth().coefficient;
    o.iterations = settings_->smooth().iterations;
    return o;
  };
  // Region edits run as jobs: made on a copy on the worker, the step redone on the document's mesh. The
  // tools run them as the refine-region and smooth-region commands (commands/RegionCommands.h).
  editing.startJob = [this](bool refine, std::function<RegionEditOutcome(ProgressObserver&)> work) {
    return startRegionEdit(refine, std::move(work), {});
  };
  // The click tools' edits are commands, echoed in the console and the log as every command.
  editing.runCommand = [this](const QString& name, const QStringList& arguments) {
    runCommand(name, arguments);
  };
  editing_ = new EditToolbar(this, &document_, view_, std::move(editing));
  registerStudioCommands(*commands_, *this);
  registerEditCommands(*commands_, *editing_->controller());
  registerRegionCommands(*commands_, *this);
  registerViewCommands(*commands_, *this);
  registerSolverCommands(*commands_, *this);
  buildActions();
  new KeyboardRules(this, view_, editing_, consolePanel_, [this] {
    consoleDock_->show();
    consoleDock_->raise();
  });
  // The pick label sits at the right at its own width, leaving the rest of the bar to the messages.
  pickLabel_ = new QLabel;
  pickLabel_->setObjectName("pickLabel");
  pickLabel_->setMaximumWidth(560);
  pickLabel_->setToolTip(tr("The cell last clicked in the view"));
  statusBar()->addPermanentWidget(pickLabel_);
  // The exports' progress (they run off the GUI thread): a small bar at the right.
  exportProgress_ = new JobProgress;
  exportProgress_->setObjectName("exportProgress");
  exportProgress_->setMaximumWidth(260);
  exportProgress_->setToolTip(tr("The file being written (Esc cancels)"));
  statusBar()->addPermanentWidget(exportProgress_);
  statusBar()->showMessage(tr("Open a point file (File > Open points) to begin."));
  // The whole message on hovering, however little of it the bar has room for.
  connect(statusBar(), &QStatusBar::messageChanged, statusBar(), &QStatusBar::setToolTip);
  // Every command's end in the log, whoever ran it (the console shows them all too).
  connect(
      commands_, &CommandRegistry::commandFinished, this,
      [this](const QString& text, const QString&, const CommandResult& result) { logCommand(text, result); });

  connect(&document_, &Document::changed, this, &MainWindow::onDocumentChanged);
  // The star follows the stack after its index moved (Document::changed comes from inside undo/redo,
  // before the index does).
  connect(document_.undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
  connect(document_.undoStack(), &QUndoStack::indexChanged, this, &MainWindow::updateTitle);
  // The camera is refitted for a new file only: undo, redo and every operation keep the user's view.
  connect(&document_, &Document::replaced, view_, &MeshView::fitToView);
  connect(view_, &MeshView::picked, pickLabel_, &QLabel::setText);
  auto* cursorLabel = new QLabel;
  cursorLabel->setObjectName("cursorCoordinates");
  cursorLabel->setToolTip(tr("The cursor's position in the model's coordinates"));
  statusBar()->addPermanentWidget(cursorLabel);
  connect(view_, &MeshView::cursorMoved, cursorLabel, [cursorLabel](double x, double y) {
    cursorLabel->setText(QStringLiteral("x %1  y %2").arg(x, 0, 'g', 7).arg(y, 0, 'g', 7));
  });
  connect(displayPanel_, &DisplayPanel::optionsChanged, view_, &MeshView::setDisplayOptions);
  connect(view_, &MeshView::displayNoteChanged, displayPanel_, &DisplayPanel::setNote);
  view_->setDisplayOptions(displayPanel_->options());
  const auto command = [this](const char* name) { return [this, name] { runCommand(name); }; };
  connect(qualityPanel_, &QualityPanel::thresholdChanged, view_, &MeshView::setThreshold);
  // The quality report's buttons run its commands (commands/QualityCommands.h).
  connect(qualityPanel_, &QualityPanel::markedCellsChanged, view_, &MeshView::setMarkedCells);
  connect(qualityPanel_, &QualityPanel::goToCellRequested, this,
          [this](std::size_t cell) { runCommand("go-to-cell", {QString::number(cell)}); });
  connect(qualityPanel_, &QualityPanel::goToWorstRequested, this, command("go-to-worst"));
  connect(qualityPanel_, &QualityPanel::markWorstRequested, this,
          [this](bool on) { runCommand("mark-worst", {on ? "on" : "off"}); });
  connect(consolePanel_, &ConsolePanel::saveHistoryRequested, this, [this] {
    exportDialog(tr("Save the history"), tr("Commands files (*.cmd);;All files (*)"), "cmd", "save-history");
  });
  connect(qualityPanel_, &QualityPanel::exportRequested, this, [this] {
    exportDialog(tr("Export quality report"), tr("CSV files (*.csv)"), "csv", "export-quality");
  });
  connect(inputPanel_, &InputPanel::curveSelected, view_, [this](int k) { view_->highlightCurve(k); });
  // A marker edited in the Input list is the marker command (one undo step; a bad name is refused there).
  connect(inputPanel_, &InputPanel::markerEdited, this,
          [this](int k, const QString& name, const QString& kind) {
            QStringList arguments{QString::number(k), name};
            if (!kind.isEmpty()) arguments << kind;
            runCommand("marker", arguments);
          });
  connect(displayPanel_, &DisplayPanel::colourByChanged, view_, &MeshView::setColourBy);
  connect(displayPanel_, &DisplayPanel::contoursChanged, view_, &MeshView::setContours);
  // The Display panel's "measure" is the adapt settings' measure.
  displayPanel_->setMeasure(settings_->adapt().measureChoice());
  connect(settings_, &OperationSettings::adaptChanged, displayPanel_,
          [this, shown = settings_->adapt().measureChoice()]() mutable {
            const SolutionMeasureChoice m = settings_->adapt().measureChoice();
            if (m.ival == shown.ival && m.power == shown.power) return;
            shown = m;
            displayPanel_->setMeasure(m);
          });
  view_->setContours(displayPanel_->contoursOn(), displayPanel_->contourLevels());
  // The commands set what the view shows in one store, which the panels follow (DisplayBinding.h).
  bindDisplaySettings(display_, displayPanel_, qualityPanel_);
  // The panels' buttons run the same commands as the menus, the console and batch mode.
  connect(triangulatePanel_, &TriangulatePanel::runRequested, this, command("triangulate"));
  connect(triangulatePanel_, &TriangulatePanel::cancelRequested, this, command("cancel"));
  connect(inputPanel_, &InputPanel::openPointsRequested, this, &MainWindow::openPointsDialog);
  connect(inputPanel_, &InputPanel::openGridRequested, this, &MainWindow::openGridDialog);
  connect(refinementPanel_, &RefinementPanel::runRequested, this, command("refine"));
  connect(refinementPanel_, &RefinementPanel::cancelRequested, this, command("cancel"));
  connect(smoothingPanel_, &SmoothingPanel::runRequested, this, command("smooth"));
  connect(adaptPanel_, &AdaptPanel::runRequested, this, command("adapt"));
  connect(adaptPanel_, &AdaptPanel::againRequested, this, command("adapt-again"));
  connect(adaptPanel_, &AdaptPanel::cancelRequested, this, command("cancel"));
  // A job's progress goes to the panel that started it (runJob), and only while it runs.
  connect(job_, &EngineJob::progress, this, [this](const QString& stage, qulonglong done, qulonglong total) {
    if (jobProgress_) jobProgress_->setProgress(stage, done, total);
  });
  connect(&document_, &Document::replaced, this, &MainWindow::resetPanels);
  nameButtonCommands();
  setAcceptDrops(true);
  resize(1200, 800);
  // The docks on each side take a fifth of the width: the view keeps more than half (a saved layout,
  // restored later, overrides this).
  const int side = width() / 5;
  resizeDocks({findChild<QDockWidget*>("inputDock"), findChild<QDockWidget*>("refinementDock")}, {side, side},
              Qt::Horizontal);
  onDocumentChanged();
}

MainWindow::~MainWindow() {
  // The members (the document) die before the child widgets and the job: whatever reads the document off
  // the GUI thread (a job's worker, the Quality panel's statistics, which read it in place) ends first.
  if (job_->isRunning()) {
    job_->cancel();
    job_->waitForOutcome();
  }
  emit document_.aboutToChange();
}

void MainWindow::nameButtonCommands() {
  // The panels' buttons in the binding table (commands/ActionBinding.h): the command each one's signal
  // runs above. `asks`: its arguments come from a dialog or the panel's settings when it runs.
  struct Entry {
    QWidget* panel;
    const char* button;
    const char* command;
    QStringList arguments;
    bool asks;
  };
  const Entry entries[] = {
      {inputPanel_, "openPoints", "open", {}, true},
      {inputPanel_, "openGrid", "open", {}, true},
      {triangulatePanel_, "run", "triangulate", {}, false},
      {triangulatePanel_, "cancel", "cancel", {}, false},
      {refinementPanel_, "refine", "refine", {}, false},
      {refinementPanel_, "refineCancel", "cancel", {}, false},
      {smoothingPanel_, "smoothRun", "smooth", {}, false},
      {adaptPanel_, "adapt", "adapt", {}, false},
      {adaptPanel_, "adaptAgain", "adapt-again", {}, false},
      {adaptPanel_, "adaptCancel", "cancel", {}, false},
      {partitionPanel_, "partitionRun", "partition", {}, true},
      {partitionPanel_, "partitionCancel", "cancel", {}, false},
      {partitionPanel_, "showParts", "colour-by", {"part"}, false},
      {partitionPanel_, "showFiedler", "colour-by", {}, true},
      {qualityPanel_, "goToWorst", "go-to-worst", {}, false},
      {qualityPanel_, "exportQuality", "export-quality", {}, true},
      {consolePanel_, "saveHistory", "save-history", {}, true},
  };
  for (const Entry& e : entries)
    if (auto* b = e.panel->findChild<QAbstractButton*>(e.button))
      nameCommand(b, e.command, e.arguments, e.asks);
  if (auto* copy = logPanel_->findChild<QAbstractButton*>("copyLog"))
    markNotACommand(copy, tr("copies the log to the clipboard; it changes nothing in the studio"));
}

void MainWindow::addFileMenuAction(QAction* action) { fileMenu_->insertAction(quitAction_, action); }

void MainWindow::buildDocks() {
  const auto dock = [this](const QString& title, QWidget* panel, const char* name) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    // In a scroll area: the docks' contents never make the window taller than the screen, nor grow it
    // when a panel's text changes.
    auto* scroll = new QScrollArea;
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    d->setWidget(scroll);
    addDockWidget(Qt::LeftDockWidgetArea, d);
    return d;
  };
  inputPanel_ = new InputPanel(&document_);
  triangulatePanel_ = new TriangulatePanel;
  qualityPanel_ = new QualityPanel(&document_);
  dock(tr("Input: curves and points"), inputPanel_, "inputDock");
  dock(tr("Triangulate"), triangulatePanel_, "triangulateDock");
  dock(tr("Quality"), qualityPanel_, "qualityDock");
  displayPanel_ = new DisplayPanel;
  dock(tr("Display"), displayPanel_, "displayDock");
  refinementPanel_ = new RefinementPanel;
  smoothingPanel_ = new SmoothingPanel;
  adaptPanel_ = new AdaptPanel;
  QDockWidget* refine = dock(tr("Refinement"), refinementPanel_, "refinementDock");
  QDockWidget* smooth = dock(tr("Smoothing"), smoothingPanel_, "smoothingDock");
  QDockWidget* adapt = dock(tr("Adapt to the solution"), adaptPanel_, "adaptDock");
  addDockWidget(Qt::RightDockWidgetArea, refine);
  addDockWidget(Qt::RightDockWidgetArea, smooth);
  addDockWidget(Qt::RightDockWidgetArea, adapt);
  tabifyDockWidget(refine, adapt);
  logPanel_ = new LogPanel;
  addDockWidget(Qt::BottomDockWidgetArea, dock(tr("Log"), logPanel_, "logDock"));
  consolePanel_ = new ConsolePanel(commands_);
  consoleDock_ = dock(tr("Console"), consolePanel_, "consoleDock");
  addDockWidget(Qt::BottomDockWidgetArea, consoleDock_);
}

void MainWindow::bindSettings() {
  using S = OperationSettings;
  harley::ui::bindSettings(triangulatePanel_, settings_, &S::triangulate, &S::setTriangulate,
                           &S::triangulateChanged, &TriangulatePanel::settingsEdited);
  harley::ui::bindSettings(refinementPanel_, settings_, &S::refine, &S::setRefine, &S::refineChanged,
                           &RefinementPanel::settingsEdited);
  harley::ui::bindSettings(smoothingPanel_, settings_, &S::smooth, &S::setSmooth, &S::smoothChanged,
                           &SmoothingPanel::settingsEdited);
  harley::ui::bindSettings(adaptPanel_, settings_, &S::adapt, &S::setAdapt, &S::adaptChanged,
                           &AdaptPanel::settingsEdited);
  harley::ui::bindSettings(partitionPanel_, settings_, &S::partition, &S::setPartition, &S::partitionChanged,
                           &PartitionPanel::settingsEdited);
}

void MainWindow::buildActions() {
  // Every action runs a command (commands/ActionBinding.h): fixed ones by bindCommand; those that ask for a
  // file or a number first are named in the table (nameCommand) and run the command with the answer.
  const RunCommand run = [this](const QString& name, const QStringList& arguments) {
    runCommand(name, arguments);
  };
  QMenu* file = menuBar()->addMenu(tr("&File"));
  nameCommand(file->addAction(tr("Open &points…"), QKeySequence::Open, this, &MainWindow::openPointsDialog),
              "open", {}, true);
  nameCommand(file->addAction(tr("Open &grid…"), this, &MainWindow::openGridDialog), "open", {}, true);
  QAction* importAirfoil =
      file->addAction(tr("&Import airfoil…"), this, [this] { importAirfoilDialog(*this); });
  importAirfoil->setObjectName("importAirfoil");
  nameCommand(importAirfoil, "import-airfoil", {}, true);
  openSolutionAction_ = file->addAction(tr("Open &solution…"), this, &MainWindow::openSolutionDialog);
  openSolutionAction_->setToolTip(
      tr("A flow solution for the grid that is open (as many points, in its order)"));
  nameCommand(openSolutionAction_, "open-solution", {}, true);
  recentMenu_ = file->addMenu(tr("Open &recent"));
  recentMenu_->setObjectName("recentMenu");
  file->addSeparator();
  exportGridAction_ =
      file->addAction(tr("Export HARLEY &grid…"), QKeySequence::Save, this, [this] { exportGridDialog(); });
  nameCommand(exportGridAction_, "export-grid", {}, true);
  exportSolutionAction_ = file->addAction(tr("Export s&olution…"), this, [this] {
    exportDialog(tr("Export solution"), tr("Solution files (*.soln *.q *.new);;All files (*)"), "soln",
                 "export-solution");
  });
  nameCommand(exportSolutionAction_, "export-solution", {}, true);
  exportVtuAction_ = file->addAction(tr("Export &VTU…"), this, [this] {
    exportDialog(tr("Export VTU"), tr("VTK unstructured grids (*.vtu)"), "vtu", "export-vtu");
  });
  nameCommand(exportVtuAction_, "export-vtu", {}, true);
  // Solver-ready meshes (panels/SolverFileDialogs.h): each dialog runs its commands.
  QAction* exportSolver =
      file->addAction(tr("Export for so&lver…"), this, [this] { solverExportDialog(*this); });
  exportSolver->setObjectName("exportForSolver");
  nameCommand(exportSolver, "export-su2", {}, true);
  buildPartitionExports(file);
  nameCommand(
      file->addAction(
          tr("Export &picture (PNG)…"), this,
          [this] { exportDialog(tr("Export picture"), tr("PNG images (*.png)"), "png", "screenshot"); }),
      "screenshot", {}, true);
  file->addSeparator();
  fileMenu_ = file;
  quitAction_ = file->addAction(tr("&Quit"));
  quitAction_->setShortcut(QKeySequence::Quit);
  bindCommand(quitAction_, run, "quit");

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  // Edit > Undo and Redo run the undo and redo commands (refused there while a job runs).
  addUndoRedoActions(*this, *edit);
  edit->addSeparator();
  edit->addAction(editing_->undoLimitAction());

  QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
  const auto add = [this, &run](QMenu* menu, const QString& text, const QKeySequence& key,
                                const QString& name, const QStringList& arguments = {}) {
    QAction* a = menu->addAction(text);
    if (!key.isEmpty()) a->setShortcut(key);
    bindCommand(a, run, name, arguments);
    return a;
  };
  add(viewMenu, tr("&Fit to view"), QKeySequence(Qt::Key_F), "fit");
  QAction* console = panelToggleAction(consoleDock_, run, this);
  console->setText(tr("&Console"));
  console->setObjectName("consoleAction");
  console->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_QuoteLeft));
  console->setToolTip(tr("Show or hide the command console"));
  viewMenu->addAction(console);
  addPanelsMenu(this, viewMenu, run);
  addDisplayActions(viewMenu, display_, view_, run);

  QMenu* mesh = menuBar()->addMenu(tr("&Mesh"));
  add(mesh, tr("Triangulate &MaxMin"), QKeySequence(tr("Ctrl+T")), "triangulate", {"maxmin"});
  add(mesh, tr("Triangulate Mi&nMax"), QKeySequence(tr("Ctrl+Shift+T")), "triangulate", {"minmax"});
  add(mesh, tr("&Refine"), QKeySequence(tr("Ctrl+R")), "refine");
  add(mesh, tr("&Smooth"), QKeySequence(tr("Ctrl+M")), "smooth");
  // Esc: the cancel command when a job runs (Esc otherwise belongs to the view and the tools).
  QAction* cancel =
      mesh->addAction(tr("&Cancel the running operation"), QKeySequence(Qt::Key_Escape), this, [this] {
        if (job_->isRunning()) runCommand("cancel");
      });
  cancel->setObjectName("cancelJob");
  nameCommand(cancel, "cancel");
  add(mesh, tr("&Adapt to the solution"), {}, "adapt");
  add(mesh, tr("Adapt a&gain"), {}, "adapt-again");

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* guide = add(help, tr("&User guide"), {}, "user-guide");
  guide->setObjectName("userGuideAction");
  guide->setToolTip(tr("The user guide, as installed (the user-guide command)"));
  QAction* reference = add(help, tr("&Command reference"), {}, "command-reference");
  reference->setObjectName("commandReferenceAction");
  reference->setToolTip(tr("Every command's syntax and help (the command-reference command)"));
  help->addSeparator();
  QAction* about = add(help, tr("&About HARLEY Studio"), {}, "about");
  about->setObjectName("aboutAction");
  about->setToolTip(tr("The version, and the licences of the libraries and data HARLEY Studio uses"));
  refreshRecentMenu();
}

void MainWindow::onDocumentChanged() {
  if (const EditChanges* edit = document_.editChanges())
    view_->applyEdit(document_.view(), *edit);  // only the changed cells
  else
    view_->showDocument(document_);
  const bool hasMesh = document_.hasMesh();
  exportGridAction_->setEnabled(hasMesh);
  exportVtuAction_->setEnabled(hasMesh);
  triangulatePanel_->setRunEnabled(document_.hasInput());
  if (hasMesh) {  // refinement swaps as the mesh was made
    RefineSettings refine = settings_->refine();
    refine.criterion = document_.state().criterion;
    settings_->setRefine(refine);
  }
  refinementPanel_->setRunEnabled(hasMesh && !document_.domain().curves.empty());
  std::vector<std::vector<Point2>> curves;
  if (hasMesh)
    for (const DomainCurve& c : document_.domain().curves) {
      curves.emplace_back();
      for (VertexId v : c.vertices) curves.back().push_back(document_.domain().mesh.point(v));
    }
  refinementPanel_->setCurves(curves);
  smoothingPanel_->setRunEnabled(hasMesh && !job_->isRunning());
  const DocumentView m = document_.view();
  const bool hasSolution = hasMesh && m.solution;
  openSolutionAction_->setEnabled(hasMesh && m.gridPointCount > 0);
  exportSolutionAction_->setEnabled(hasSolution && !m.curves.empty());
  displayPanel_->setSolutionAvailable(hasSolution);
  adaptPanel_->setAvailable(hasSolution && !m.curves.empty(), hasSolution && m.solution->cycle > 0);
  adaptPanel_->showFor(document_.state().solution.get());  // the cycle's passes while its result is shown
  showPartition();
  updateTitle();
}

void MainWindow::updateTitle() {
  QString title = tr("HARLEY Studio");
  if (!document_.inputPath().isEmpty()) title = QFileInfo(document_.inputPath()).fileName() + " - " + title;
  setWindowTitle(title + (document_.isModified() ? " *" : ""));
}

void MainWindow::runCommand(const QString& name, const QStringList& arguments) {
  const ParsedCommand parsed = commands_->parse(name, arguments);
  const auto command = parsed.command;
  commands_->run(parsed, [this, command, name](const CommandResult& result) {
    showCommandResult(command && !command->title.isEmpty() ? command->title : name, result);
  });
}

bool MainWindow::runCommandToEnd(const QString& name, const QStringList& arguments) {
  const ParsedCommand parsed = commands_->parse(name, arguments);
  const CommandResult result = commands_->runToEnd(parsed);
  showCommandResult(parsed.command && !parsed.command->title.isEmpty() ? parsed.command->title : name,
                    result);
  return !result.failedNow();
}

void MainWindow::showCommandResult(const QString& title, const CommandResult& result) {
  // The log has the command's end already (logCommand); here it is shown.
  if (result.failedNow()) {
    switch (result.refusal) {
      case CommandRefusal::None:
      case CommandRefusal::UnexportedChanges:
        presentError(title, result.message);
        break;
      case CommandRefusal::Cancelled:  // the person's own choice: no error to show
        statusBar()->showMessage(result.message);
        break;
      case CommandRefusal::EditRefused:  // a click the editor refused: said without a dialog
        statusBar()->showMessage(tr("Refused: %1").arg(result.message));
        break;
      case CommandRefusal::Busy:           // wait, or cancel: no error to acknowledge
      case CommandRefusal::NotApplicable:  // nothing to do it on (the whole reason in the tooltip and log)
        statusBar()->showMessage(result.message);
        QApplication::beep();
        break;
    }
  } else if (result.quit) {
    close();
  } else if (!result.output.isEmpty()) {
    statusBar()->showMessage(result.output.section('\n', 0, 0));
  }
}

void MainWindow::logCommand(const QString& text, const CommandResult& result) {
  if (result.failedNow() && result.refusal == CommandRefusal::Cancelled)  // the user's choice: no error
    logPanel_->add(LogPanel::Level::Message, text + ": " + result.message);
  else if (result.failedNow())
    logPanel_->add(LogPanel::Level::Error, text + ": " + result.message);
  else if (!result.quit)
    logPanel_->add(LogPanel::Level::Message,
                   result.output.isEmpty() ? text : text + ": " + result.output.section('\n', 0, 0));
}

MainWindow::ReportCapture::ReportCapture(MainWindow& window) : window_(window) {
  window_.captures_.push_back(&messages_);
}

MainWindow::ReportCapture::~ReportCapture() { std::erase(window_.captures_, &messages_); }

bool MainWindow::startTriangulation() { return startTriangulation(settings_->triangulate().criterion); }

bool MainWindow::refuse(const QString& title, const QString& why) {
  reportError(title, why);
  return false;
}

void MainWindow::setBusy(bool busy) {
  triangulatePanel_->setRunning(busy);
  refinementPanel_->setRunning(busy);
  adaptPanel_->setRunning(busy);
  partitionPanel_->setRunning(busy);
  smoothingPanel_->setRunEnabled(!busy && document_.hasMesh());
}

template <class Outcome>
bool MainWindow::runJob(const QString& title, JobProgress* progress,
                        std::function<Outcome(ProgressObserver&)> work, std::function<void(Outcome&)> done,
                        std::function<void(const JobFailure&)> onFailure) {
  if (job_->isRunning()) return false;
  // The result belongs to the document as it is now: if anything replaced or changed it meanwhile, the
  // result is dropped (with a message) instead of landing in another file's window.
  const quint64 revision = document_.revision();
  const auto end = [this, progress](const QString& text, bool completed) {
    jobProgress_ = nullptr;
    progress->finish(text, completed);
    setBusy(false);
  };
  jobProgress_ = progress;
  progress->start();
  setBusy(true);
  // A job a command started has its failure told by the command's result; others report it here.
  const bool callerReports = !captures_.empty();
  const bool started = job_->start<Outcome>(
      title, std::move(work),
      [this, title, revision, end, done = std::move(done)](Outcome& outcome) {
        if (document_.revision() != revision) {
          end(tr("Dropped"), false);
          inform(tr("%1: the result was dropped, as the document changed while it ran.").arg(title));
          return;
        }
        end(tr("%1: done").arg(title), true);
        done(outcome);
      },
      [this, title, end, callerReports, onFailure = std::move(onFailure)](const JobFailure& failure) {
        end(tr("%1: failed").arg(title), false);
        if (onFailure) onFailure(failure);
        if (callerReports)
          statusBar()->showMessage(failure.message);
        else
          reportError(title, failure.message);
      },
      [this, title, end] {
        end(tr("%1: cancelled").arg(title), false);
        inform(tr("%1 cancelled; the mesh is as it was.").arg(title));
      });
  if (!started) end({}, false);
  return started;
}

// The partition's job is started in MainWindowPartition.cpp, the exports' in MainWindowExport.cpp, opening a
// file and a solution in MainWindowOpen.cpp.
template bool MainWindow::runJob<MeshOutcome>(const QString&, JobProgress*,
                                              std::function<MeshOutcome(ProgressObserver&)>,
                                              std::function<void(MeshOutcome&)>,
                                              std::function<void(const JobFailure&)>);
template bool MainWindow::runJob<PartitionOutcome>(const QString&, JobProgress*,
                                                   std::function<PartitionOutcome(ProgressObserver&)>,
                                                   std::function<void(PartitionOutcome&)>,
                                                   std::function<void(const JobFailure&)>);
template bool MainWindow::runJob<ExportOutcome>(const QString&, JobProgress*,
                                                std::function<ExportOutcome(ProgressObserver&)>,
                                                std::function<void(ExportOutcome&)>,
                                                std::function<void(const JobFailure&)>);
template bool MainWindow::runJob<OpenOutcome>(const QString&, JobProgress*,
                                              std::function<OpenOutcome(ProgressObserver&)>,
                                              std::function<void(OpenOutcome&)>,
                                              std::function<void(const JobFailure&)>);
template bool MainWindow::runJob<SolutionOutcome>(const QString&, JobProgress*,
                                                  std::function<SolutionOutcome(ProgressObserver&)>,
                                                  std::function<void(SolutionOutcome&)>,
                                                  std::function<void(const JobFailure&)>);

void MainWindow::commitMesh(DocumentCopy& result, const QString& title) {
  QString message = tr("%1: %2 cells").arg(title).arg(result.domain.mesh.cellCount());
  if (!result.state.note.isEmpty()) message += "; " + result.state.note;
  document_.commitDomain(std::move(result), title);
  inform(message);
}

bool MainWindow::startTriangulation(SwapCriterion criterion) {
  if (job_->isRunning()) return false;
  if (!document_.hasInput()) return refuse(tr("Cannot triangulate"), tr("Open a point file first."));
  TriangulateSettings settings = settings_->triangulate();
  settings.criterion = criterion;
  settings_->setTriangulate(settings);
  view_->highlightCurve(-1);
  const PointInput input = document_.input();  // the worker's own copy
  const QString title = tr("Triangulate (%1)").arg(criterionName(criterion));
  pipeline::TriangulateRequest request;
  request.criterion = criterion;
  request.order = settings.order;
  request.markers = document_.domain().markers;  // named before the mesh: the input's curves' markers
  // The size field's curve spacings resample the curves first, as harley's --curve-spacing does.
  const std::vector<CurveSpacing> spacings = settings_->size().spec.curveSpacing;
  const double cornerAngle = settings_->refine().cornerAngle;
  const auto work = [input, request, spacings, cornerAngle](ProgressObserver& observer) {
    pipeline::TriangulateRequest r = request;
    r.observer = &observer;
    std::vector<CurveResampled> resampled;
    MeshOutcome outcome =
        triangulateSnapshot(resampleInputCurves(input, spacings, cornerAngle, &resampled), r);
    QStringList notes;
    for (const CurveResampled& c : resampled)
      notes << tr("curve %1 resampled: %2 -> %3 points").arg(c.curve).arg(c.before).arg(c.after);
    if (!outcome.snapshot.state.note.isEmpty()) notes << outcome.snapshot.state.note;
    outcome.snapshot.state.note = notes.join(", ");
    return outcome;
  };
  return runJob<MeshOutcome>(
      title, triangulatePanel_->progress(), work,
      [this, title](MeshOutcome& outcome) { commitMesh(outcome.snapshot, title); },
      [this](const JobFailure& failure) {
        // A bad curve is drawn red, its point marked: the error says which as data.
        try {
          std::rethrow_exception(failure.error);
        } catch (const CurveError& e) {
          view_->highlightCurve(int(e.curve()), int(e.point()));
        } catch (...) {
          view_->highlightCurve(-1);
        }
      });
}

bool MainWindow::startRefinement(bool toSize) {
  if (job_->isRunning()) return false;
  if (!document_.hasMesh() || document_.domain().curves.empty())
    return refuse(
        tr("Cannot refine"),
        tr("Refinement works on a domain bounded by curves: open a curve file and triangulate it first."));
  const RefinementOptions options = settings_->refine().options();
  std::optional<SizeSpec> size;
  if (toSize) size = settings_->size().spec;
  if (size && size->empty())
    return refuse(tr("Cannot refine"), tr("Give the size field's parts first (size-max, attractor, ...)."));
  if (!size && options.target <= 0.0 && options.maxCells == 0)
    return refuse(tr("Cannot refine"), tr("Give a target or a maximum number of cells."));
  const auto current = document_.deferredCopy();  // the worker's own, made by the worker
  refinementPanel_->clearPasses();
  RefinementPanel* panel = refinementPanel_;
  const QString title = size ? tr("Refine to size") : tr("Refine");
  const auto work = [current, options, panel, size](ProgressObserver& observer) {
    return refineSnapshot(
        current->get(), options, observer,
        PassRelay(panel, [panel](const std::vector<RefinementPass>& passes) { panel->addPasses(passes); }),
        size);
  };
  return runJob<MeshOutcome>(title, refinementPanel_->progress(), work, [this, title](MeshOutcome& outcome) {
    commitMesh(outcome.snapshot, title);
    refinementPanel_->setMessage(document_.state().note);
  });
}

bool MainWindow::startSmoothing() {
  if (job_->isRunning()) return false;
  if (!document_.hasMesh()) return refuse(tr("Cannot smooth"), tr("There is no mesh to smooth."));
  const auto current = document_.deferredCopy();  // the worker's own, made by the worker
  const SmoothingOptions options = settings_->smooth().options();
  const QString title = tr("Smooth");
  const auto work = [current, options](ProgressObserver& observer) {
    return smoothSnapshot(current->get(), options, observer);
  };
  return runJob<MeshOutcome>(title, smoothingPanel_->progress(), work,
                             [this, title](MeshOutcome& outcome) { commitMesh(outcome.snapshot, title); });
}

bool MainWindow::startAdaptation() {
  if (job_->isRunning()) return false;
  const DocumentView view = document_.view();
  if (!view.mesh || !view.solution || view.curves.empty())
    return refuse(tr("Cannot adapt"),
                  tr("Adaptation needs a grid and its solution: open a grid (File > Open grid), then its "
                     "solution (File > Open solution)."));
  AdaptationOptions options = settings_->adapt().options();
  options.measure.gamma = view.solution->gamma;
  if (options.maxError <= 0.0 && options.maxCells == 0)
    return refuse(tr("Cannot adapt"), tr("Give a maximum error or a maximum number of cells."));
  try {
    options.measure.validate();
  } catch (const std::invalid_argument& e) {
    return refuse(tr("Cannot adapt"), QString::fromUtf8(e.what()));
  }
  const std::optional<SmoothingOptions> smoothing = settings_->adapt().smoothing();
  adaptPanel_->clearPasses();
  AdaptPanel* panel = adaptPanel_;
  const int cycle = view.solution->cycle + 1;
  const QString title = tr("Adapt (cycle %1)").arg(cycle);
  const auto current = document_.deferredCopy();  // the worker's own, made by the worker
  const auto work = [current, options, smoothing, panel](ProgressObserver& observer) {
    return adaptSnapshot(
        current->get(), options, smoothing, observer,
        PassRelay(panel, [panel](const std::vector<RefinementPass>& passes) { panel->addPasses(passes); }));
  };
  return runJob<AdaptOutcome>(title, adaptPanel_->progress(), work, [this, title](AdaptOutcome& outcome) {
    adaptPanel_->keepFor(outcome.snapshot.state.solution);
    commitMesh(outcome.snapshot, title);
    const DocumentView adapted = document_.view();
    adaptPanel_->progress()->finish(tr("Cycle %1 done").arg(adapted.solution->cycle), true);
    adaptPanel_->setMessage(tr("Cycle %1: %2 -> %3 cells; %4 (worst measure %5)")
                                .arg(adapted.solution->cycle)
                                .arg(outcome.cellsBefore)
                                .arg(adapted.mesh->cellCount())
                                .arg(adapted.note)
                                .arg(outcome.report.worst, 0, 'g', 8));
  });
}

bool MainWindow::startAdaptAgain() {
  if (job_->isRunning()) return false;
  const DocumentView current = document_.view();
  if (!current.mesh || !current.solution || current.solution->cycle == 0)
    return refuse(tr("Cannot adapt again"),
                  tr("Adapt once first: \"Adapt again\" runs the next cycle on the result."));
  const SolutionState& s = *current.solution;
  if (s.cycleMaxCells > 0 && s.cycleCellsBefore > 0) {
    // The same growth as the last cycle's (the manual's 5000 -> 10000 -> 15000 grows by its own choice).
    const double factor = double(s.cycleMaxCells) / double(s.cycleCellsBefore);
    AdaptSettings adapt = settings_->adapt();
    adapt.maxCells = std::size_t(std::llround(double(current.mesh->cellCount()) * factor));
    settings_->setAdapt(adapt);
  }
  return startAdaptation();
}

bool MainWindow::startRegionEdit(bool refine, std::function<RegionEditOutcome(ProgressObserver&)> work,
                                 std::function<void(const EditResult&)> applied) {
  const QString title = refine ? tr("Refine region") : tr("Smooth region");
  return runJob<RegionEditOutcome>(title, refine ? refinementPanel_->progress() : smoothingPanel_->progress(),
                                   std::move(work),
                                   [this, applied = std::move(applied)](RegionEditOutcome& outcome) {
                                     const EditResult r = editing_->controller()->applyRegionEdit(outcome);
                                     if (applied) applied(r);
                                   });
}

// The view drawn at `size`: the camera's scale grows so the part of the model the view shows fits (the
// parallel scale is half the height shown), then both come back.
QImage MainWindow::grabViewAt(const QSize& size) {
  vtkCamera* camera = view_->renderer()->GetActiveCamera();
  const double scale = camera->GetParallelScale();
  const QSize old = view_->size();
  const double oldAspect = double(old.width()) / double(std::max(1, old.height()));
  const double newAspect = double(size.width()) / double(size.height());
  view_->resize(size);
  camera->SetParallelScale(scale * std::max(1.0, oldAspect / newAspect));
  const QImage image = view_->grabImage();
  view_->resize(old);
  camera->SetParallelScale(scale);
  view_->requestRender();
  return image;
}

QString MainWindow::exportPng(const QString& path, std::optional<QSize> size) {
  sizeFieldTask_->deliverNow();  // h, built on a worker, when the view colours by it
  view_->waitForScene(true);  // the document's picture in full detail, not the one before or its coarse copy
  const QImage image = size ? grabViewAt(*size) : view_->grabImage();
  if (image.isNull()) return tr("The view has no picture yet.");
  // Through a temporary file and a rename, as every output.
  const QString temp = path + ".tmp.png";
  if (!image.save(temp, "PNG")) {
    QFile::remove(temp);
    return tr("cannot write %1").arg(path);
  }
  QFile::remove(path);
  if (!QFile::rename(temp, path)) {
    QFile::remove(temp);
    return tr("cannot write %1").arg(path);
  }
  return {};
}

bool MainWindow::exportDialog(const QString& title, const QString& filter, const QString& extension,
                              const QString& command) {
  const QString path = askExportPath(this, title, filter, extension, document_.inputPath());
  if (path.isEmpty()) return false;
  return runCommandToEnd(command, {path});
}

bool MainWindow::exportGridDialog() {
  return exportDialog(tr("Export HARLEY grid"), tr("HARLEY grids (*.grid *.dat);;All files (*)"), "grid",
                      "export-grid");
}

QString MainWindow::busyRefusal(const QString& what) const {
  if (!job_->isRunning()) return {};
  return what + ": " + CommandRegistry::busyMessage();
}

bool MainWindow::refusedNow(const QString& command) {
  const auto c = commands_->find(command);
  const CommandResult why = commands_->refusalNow(*c);
  if (!why.failedNow()) return false;
  showCommandResult(c->title.isEmpty() ? command : c->title, why);
  return true;
}

bool MainWindow::mayLoseMesh(const QString& question) {
  if (batch_) return true;
  return harley::ui::mayLoseMesh(this, document_, question, [this] { return exportGridDialog(); });
}

ChangesVerdict MainWindow::mayReplaceDocument(ChangesRule rule) {
  return decideUnexportedChanges(document_, rule,
                                 [this] { return mayLoseMesh(tr("Open another file anyway?")); });
}

void MainWindow::resetPanels() {
  for (JobProgress* p : {triangulatePanel_->progress(), refinementPanel_->progress(),
                         smoothingPanel_->progress(), adaptPanel_->progress(), partitionPanel_->progress()})
    p->reset();
  refinementPanel_->clearPasses();
  adaptPanel_->clearPasses();
  pickLabel_->clear();
}

void MainWindow::inform(const QString& message) {
  logPanel_->add(LogPanel::Level::Message, message);
  statusBar()->showMessage(message);
}

void MainWindow::reportError(const QString& title, const QString& message) {
  // Under a capture the message becomes a command's failure, which the log takes when the command ends.
  if (captures_.empty()) logPanel_->add(LogPanel::Level::Error, title + ": " + message);
  presentError(title, message);
}

void MainWindow::presentError(const QString& title, const QString& message) {
  statusBar()->showMessage(message);
  if (!captures_.empty()) {
    captures_.back()->append(message);
    return;
  }
  if (batch_) {
    std::fprintf(stderr, "harley-studio: %s\n", message.toLocal8Bit().constData());
    return;
  }
  QMessageBox::critical(this, title, message);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!mayLoseMesh(tr("Quit anyway?"))) {
    event->ignore();
    return;
  }
  if (job_->isRunning()) {
    job_->cancel();
    job_->waitForOutcome();
  }
  event->accept();
}

}  // namespace harley::ui
