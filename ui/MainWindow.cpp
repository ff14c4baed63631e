#include "MainWindow.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QRegularExpression>
#include <QSettings>
#include <QStatusBar>
#include <QTextStream>
#include <cstdio>

#include "domain/CurveValidation.h"
#include "domain/DomainFromGrid.h"
#include "domain/DomainTriangulation.h"
#include "io/GridFile.h"
#include "io/Lexer.h"
#include "io/PointFile.h"
#include "mesh/GridConversion.h"
#include "model/Commands.h"
#include "model/EngineJob.h"
#include "panels/InputPanel.h"
#include "panels/QualityPanel.h"
#include "panels/RefinementPanel.h"
#include "panels/SmoothingPanel.h"
#include "panels/TriangulatePanel.h"
#include "refine/Refinement.h"
#include "refine/Smoothing.h"
#include "render/MeshView.h"
#include "util/Errors.h"
#include "vtk/VtuWriter.h"

namespace harley::ui {

namespace {

constexpr int kMaxRecentFiles = 8;

const char* criterionName(SwapCriterion c) { return c == SwapCriterion::MaxMin ? "MaxMin" : "MinMax"; }

// A grid file starts with four counts on its first record; a point file with one (ncurves).
// Any problem in the sniffing is left for the real reader to report.
bool looksLikeGrid(const std::string& path) {
  try {
    const InputText text(path);
    Lexer lexer(text.text(), path);
    std::size_t numbersOnFirstLine = 0;
    const std::size_t firstLine = lexer.line();
    while (!lexer.atEnd() && lexer.line() == firstLine && numbersOnFirstLine < 5) {
      lexer.readReal("a number");
      ++numbersOnFirstLine;
    }
    return numbersOnFirstLine == 4;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("HARLEY Studio"));
  view_ = new MeshView;
  setCentralWidget(view_);
  job_ = new EngineJob(this);
  buildDocks();
  buildActions();
  pickLabel_ = new QLabel;
  statusBar()->addPermanentWidget(pickLabel_, 1);
  statusBar()->showMessage(tr("Open a point file (File > Open points) to begin."));

  connect(&document_, &Document::changed, this, &MainWindow::onDocumentChanged);
  connect(view_, &MeshView::picked, pickLabel_, &QLabel::setText);
  connect(qualityPanel_, &QualityPanel::colouringChanged, view_, &MeshView::setColouring);
  connect(triangulatePanel_, &TriangulatePanel::runRequested, this, [this] { startTriangulation(); });
  connect(triangulatePanel_, &TriangulatePanel::cancelRequested, job_, &EngineJob::cancel);
  connect(inputPanel_, &InputPanel::openPointsRequested, this, &MainWindow::openPointsDialog);
  connect(inputPanel_, &InputPanel::openGridRequested, this, &MainWindow::openGridDialog);
  connect(refinementPanel_, &RefinementPanel::runRequested, this, [this] { startRefinement(); });
  connect(refinementPanel_, &RefinementPanel::cancelRequested, job_, &EngineJob::cancel);
  connect(smoothingPanel_, &SmoothingPanel::runRequested, this, [this] { startSmoothing(); });
  connect(job_, &EngineJob::progress, triangulatePanel_, &TriangulatePanel::setProgress);
  connect(job_, &EngineJob::finished, this, &MainWindow::onJobFinished);
  connect(job_, &EngineJob::failed, this, [this](const QString& title, const QString& message) {
    setBusy(false);
    // A curve named in the message is shown in the view.
    const QRegularExpressionMatch curve = QRegularExpression("curve (\\d+)").match(message);
    view_->highlightCurve(curve.hasMatch() ? curve.captured(1).toInt() - 1 : -1);
    reportError(title, message);
  });
  connect(job_, &EngineJob::cancelled, this, [this](const QString& title) {
    setBusy(false);
    statusBar()->showMessage(tr("%1 cancelled; the mesh is as it was.").arg(title));
  });
  resize(1200, 800);
  onDocumentChanged();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildDocks() {
  const auto dock = [this](const QString& title, QWidget* panel, const char* name) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(panel);
    addDockWidget(Qt::LeftDockWidgetArea, d);
    return d;
  };
  inputPanel_ = new InputPanel(&document_);
  triangulatePanel_ = new TriangulatePanel;
  qualityPanel_ = new QualityPanel(&document_);
  dock(tr("Input: curves and points"), inputPanel_, "inputDock");
  dock(tr("Triangulate"), triangulatePanel_, "triangulateDock");
  dock(tr("Quality"), qualityPanel_, "qualityDock");
  refinementPanel_ = new RefinementPanel;
  smoothingPanel_ = new SmoothingPanel;
  QDockWidget* refine = dock(tr("Refinement"), refinementPanel_, "refinementDock");
  QDockWidget* smooth = dock(tr("Smoothing"), smoothingPanel_, "smoothingDock");
  addDockWidget(Qt::RightDockWidgetArea, refine);
  addDockWidget(Qt::RightDockWidgetArea, smooth);
}

void MainWindow::buildActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("Open &points…"), QKeySequence::Open, this, &MainWindow::openPointsDialog);
  file->addAction(tr("Open &grid…"), this, &MainWindow::openGridDialog);
  recentMenu_ = file->addMenu(tr("Open &recent"));
  file->addSeparator();
  exportGridAction_ = file->addAction(tr("Export HARLEY &grid…"), QKeySequence::Save, this, [this] {
    exportDialog(tr("Export HARLEY grid"), tr("HARLEY grids (*.grid *.dat);;All files (*)"),
                 &MainWindow::exportGrid);
  });
  exportVtuAction_ = file->addAction(tr("Export &VTU…"), this, [this] {
    exportDialog(tr("Export VTU"), tr("VTK unstructured grids (*.vtu)"), &MainWindow::exportVtu);
  });
  file->addAction(tr("Export &picture (PNG)…"), this, [this] {
    exportDialog(tr("Export picture"), tr("PNG images (*.png)"), &MainWindow::exportPng);
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = document_.undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = document_.undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);

  QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
  viewMenu->addAction(tr("&Fit to view"), QKeySequence(Qt::Key_F), view_, &MeshView::fitToView);

  QMenu* mesh = menuBar()->addMenu(tr("&Mesh"));
  mesh->addAction(tr("Triangulate &MaxMin"), this, [this] { startTriangulation(SwapCriterion::MaxMin); });
  mesh->addAction(tr("Triangulate Mi&nMax"), this, [this] { startTriangulation(SwapCriterion::MinMax); });
  mesh->addAction(tr("&Refine"), this, [this] { startRefinement(); });
  mesh->addAction(tr("&Smooth"), this, [this] { startSmoothing(); });

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About"), this, [this] {
    QMessageBox::about(
        this, tr("About HARLEY Studio"),
        tr("HARLEY Studio: incremental triangulation by point insertion and local edge swapping "
           "(MaxMin and MinMax), after NASA's HARLEY."));
  });
  refreshRecentMenu();
}

void MainWindow::onDocumentChanged() {
  view_->showDocument(document_);
  const bool hasMesh = document_.hasMesh();
  exportGridAction_->setEnabled(hasMesh);
  exportVtuAction_->setEnabled(hasMesh);
  triangulatePanel_->setRunEnabled(document_.hasInput());
  if (hasMesh) refinementPanel_->setCriterion(document_.mesh().criterion);
  refinementPanel_->setRunEnabled(hasMesh && !document_.mesh().curves.empty());
  std::vector<std::vector<Point2>> curves;
  if (hasMesh)
    for (const std::vector<VertexId>& c : document_.mesh().curves) {
      curves.emplace_back();
      for (VertexId v : c) curves.back().push_back(document_.mesh().mesh->point(v));
    }
  refinementPanel_->setCurves(curves);
  smoothingPanel_->setRunEnabled(hasMesh);
  QString title = tr("HARLEY Studio");
  if (!document_.inputPath().isEmpty()) title = QFileInfo(document_.inputPath()).fileName() + " - " + title;
  setWindowTitle(title + (document_.isModified() ? " *" : ""));
}

QString MainWindow::openFile(const QString& path) {
  const std::string name = path.toStdString();
  try {
    if (looksLikeGrid(name)) {
      const Grid grid = readGridFile(name);
      Domain domain = domainFromGrid(grid);
      MeshSnapshot snapshot;
      for (const DomainCurve& c : domain.curves) snapshot.curves.push_back(c.vertices);
      snapshot.mesh = std::make_shared<const Mesh>(std::move(domain.mesh));
      document_.replaceWithMesh(std::move(snapshot), path);
    } else {
      PointInput input = readPointFile(name);
      document_.replaceInput(std::move(input), path);
    }
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  } catch (const GeometryError& e) {
    return QString::fromStdString(name + ": " + e.what());
  }
  addRecentFile(path);
  statusBar()->showMessage(tr("Opened %1").arg(path));
  return {};
}

void MainWindow::openPointsDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open points"), {},
                                                    tr("Point files (*.input *.dat *.txt);;All files (*)"));
  if (path.isEmpty()) return;
  if (const QString error = openFile(path); !error.isEmpty()) reportError(tr("Cannot open the file"), error);
}

void MainWindow::openGridDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open grid"), {},
                                                    tr("HARLEY grids (*.grid *.dat);;All files (*)"));
  if (path.isEmpty()) return;
  if (const QString error = openFile(path); !error.isEmpty()) reportError(tr("Cannot open the file"), error);
}

bool MainWindow::startTriangulation() { return startTriangulation(triangulatePanel_->criterion()); }

bool MainWindow::refuse(const QString& title, const QString& why) {
  reportError(title, why);
  return false;
}

void MainWindow::setBusy(bool busy) {
  triangulatePanel_->setRunning(busy);
  refinementPanel_->setRunning(busy);
  smoothingPanel_->setRunEnabled(!busy && document_.hasMesh());
}

bool MainWindow::startTriangulation(SwapCriterion criterion) {
  if (job_->isRunning()) return false;
  if (!document_.hasInput()) return refuse(tr("Cannot triangulate"), tr("Open a point file first."));
  triangulatePanel_->setCriterion(criterion);
  view_->highlightCurve(-1);
  const PointInput input = document_.input();  // the worker's own copy
  const InsertionOrder order = triangulatePanel_->order();
  setBusy(true);
  const QString title = tr("Triangulate (%1)").arg(criterionName(criterion));
  return job_->start(title, [input, order, criterion](ProgressObserver& observer) {
    MeshSnapshot snapshot;
    snapshot.criterion = criterion;
    if (input.curves.empty()) {
      TriangulationOptions o;
      o.criterion = criterion;
      o.order = order;
      o.observer = &observer;
      PointCloudTriangulation result = triangulatePointCloud(input.interior, o);
      snapshot.mergedDuplicates = result.duplicateCount;
      snapshot.mesh = std::make_shared<const Mesh>(std::move(result.mesh));
      if (result.duplicateCount > 0)
        snapshot.note = QObject::tr("%1 duplicate points merged").arg(result.duplicateCount);
      return snapshot;
    }
    // Cases 2 and 3: the curves are checked first, so a bad one is named before anything is built.
    const std::vector<CurveSummary> curves = validateCurves(input);
    std::vector<std::vector<Point2>> polygons;
    std::vector<bool> ccw;
    for (const CurveSummary& c : curves) {
      polygons.push_back(c.points);
      ccw.push_back(c.counterClockwise);
    }
    DomainOptions o;
    o.criterion = criterion;
    o.order = order;
    o.observer = &observer;
    Domain domain = triangulateDomain(polygons, ccw, input.interior, o);
    for (const DomainCurve& c : domain.curves) snapshot.curves.push_back(c.vertices);
    QStringList notes;
    if (domain.interiorOutside)
      notes << QObject::tr("%1 interior points outside the domain skipped").arg(domain.interiorOutside);
    if (domain.interiorOnCurve)
      notes << QObject::tr("%1 interior points on a curve skipped").arg(domain.interiorOnCurve);
    if (domain.interiorDuplicates)
      notes << QObject::tr("%1 duplicate points merged").arg(domain.interiorDuplicates);
    snapshot.note = notes.join(", ");
    snapshot.mesh = std::make_shared<const Mesh>(std::move(domain.mesh));
    return snapshot;
  });
}

bool MainWindow::startRefinement() {
  if (job_->isRunning()) return false;
  if (!document_.hasMesh() || document_.mesh().curves.empty())
    return refuse(
        tr("Cannot refine"),
        tr("Refinement works on a domain bounded by curves: open a curve file and triangulate it first."));
  const RefinementOptions options = refinementPanel_->options();
  if (options.target <= 0.0 && options.maxCells == 0)
    return refuse(tr("Cannot refine"), tr("Give a target or a maximum number of cells."));
  const MeshSnapshot current = document_.mesh();
  refinementPanel_->clearPasses();
  setBusy(true);
  RefinementPanel* panel = refinementPanel_;
  const QString title = tr("Refine");
  return job_->start(title, [current, options, panel](ProgressObserver& observer) {
    Domain domain;
    domain.mesh = *current.mesh;  // refinement works on its own copy; the document keeps the original
    for (const auto& c : current.curves) domain.curves.push_back({c});
    RefinementOptions o = options;
    o.observer = &observer;
    o.onPass = [panel](const RefinementPass& pass) {
      QMetaObject::invokeMethod(
          panel, [panel, pass] { panel->addPass(pass); }, Qt::QueuedConnection);
    };
    MeshSnapshot snapshot = current;
    snapshot.criterion = o.criterion;
    try {
      const RefinementReport report = refineDomain(domain, o);
      snapshot.note = QString::fromStdString(report.stopReason);
    } catch (const OperationCancelled&) {
      // Cancel keeps the mesh so far: every insertion is whole, so it is valid.
      snapshot.note = QObject::tr("cancelled; the mesh so far is kept");
    }
    snapshot.curves.clear();
    for (const DomainCurve& c : domain.curves) snapshot.curves.push_back(c.vertices);
    snapshot.mesh = std::make_shared<const Mesh>(std::move(domain.mesh));
    return snapshot;
  });
}

bool MainWindow::startSmoothing() {
  if (job_->isRunning()) return false;
  if (!document_.hasMesh()) return refuse(tr("Cannot smooth"), tr("There is no mesh to smooth."));
  const MeshSnapshot current = document_.mesh();
  SmoothingOptions options;
  options.coefficient = smoothingPanel_->coefficient();
  options.iterations = smoothingPanel_->iterations();
  setBusy(true);
  return job_->start(tr("Smooth"), [current, options](ProgressObserver& observer) {
    Mesh mesh = *current.mesh;
    SmoothingOptions o = options;
    o.observer = &observer;
    const SmoothingReport report = smoothMesh(mesh, o);
    MeshSnapshot snapshot = current;
    snapshot.note =
        QObject::tr("%1 moves, %2 refused as they would fold a cell").arg(report.moved).arg(report.refused);
    snapshot.mesh = std::make_shared<const Mesh>(std::move(mesh));
    return snapshot;
  });
}

void MainWindow::onJobFinished(const QString& title, const MeshSnapshot& result) {
  setBusy(false);
  document_.undoStack()->push(new MeshChangeCommand(&document_, result, title));
  QString message = tr("%1: %2 cells").arg(title).arg(result.mesh->cellCount());
  if (!result.note.isEmpty()) message += "; " + result.note;
  if (title == tr("Refine")) refinementPanel_->setMessage(result.note);
  statusBar()->showMessage(message);
}

QString MainWindow::exportGrid(const QString& path) {
  if (!document_.hasMesh()) return tr("There is no mesh to export.");
  try {
    const MeshSnapshot& m = document_.mesh();
    writeGridFile(path.toStdString(),
                  m.curves.empty() ? gridFromMesh(*m.mesh) : gridFromDomain(*m.mesh, m.curves));
  } catch (const OutputError& e) {
    return QString::fromStdString(e.what());
  } catch (const GeometryError& e) {
    return QString::fromStdString(e.what());
  }
  document_.markSaved();
  onDocumentChanged();
  return {};
}

QString MainWindow::exportVtu(const QString& path) {
  if (!document_.hasMesh()) return tr("There is no mesh to export.");
  try {
    vtkio::writeVtu(path.toStdString(), *document_.mesh().mesh);
  } catch (const OutputError& e) {
    return QString::fromStdString(e.what());
  }
  document_.markSaved();
  onDocumentChanged();
  return {};
}

QString MainWindow::exportPng(const QString& path) {
  const QImage image = view_->grabImage();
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

void MainWindow::exportDialog(const QString& title, const QString& filter,
                              QString (MainWindow::*exporter)(const QString&)) {
  const QString path = QFileDialog::getSaveFileName(this, title, {}, filter);
  if (path.isEmpty()) return;
  if (const QString error = (this->*exporter)(path); !error.isEmpty()) {
    reportError(title, error);
  } else {
    statusBar()->showMessage(tr("Wrote %1").arg(path));
  }
}

void MainWindow::addRecentFile(const QString& path) {
  QSettings settings;
  QStringList files = settings.value("recentFiles").toStringList();
  files.removeAll(path);
  files.prepend(path);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  settings.setValue("recentFiles", files);
  refreshRecentMenu();
}

void MainWindow::refreshRecentMenu() {
  recentMenu_->clear();
  const QStringList files = QSettings().value("recentFiles").toStringList();
  for (const QString& f : files) {
    recentMenu_
        ->addAction(QFileInfo(f).fileName(), this,
                    [this, f] {
                      if (const QString error = openFile(f); !error.isEmpty())
                        reportError(tr("Cannot open the file"), error);
                    })
        ->setToolTip(f);
  }
  recentMenu_->setEnabled(!files.isEmpty());
}

void MainWindow::reportError(const QString& title, const QString& message) {
  statusBar()->showMessage(message);
  if (batch_) {
    std::fprintf(stderr, "harley-studio: %s\n", message.toLocal8Bit().constData());
    return;
  }
  QMessageBox::critical(this, title, message);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!batch_ && document_.isModified()) {
    const auto answer = QMessageBox::question(
        this, tr("Unsaved mesh"), tr("The mesh has changed since it was last exported. Quit anyway?"),
        QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Cancel);
    if (answer != QMessageBox::Discard) {
      event->ignore();
      return;
    }
  }
  if (job_->isRunning()) {
    job_->cancel();
    job_->waitForOutcome();
  }
  event->accept();
}

}  // namespace harley::ui
