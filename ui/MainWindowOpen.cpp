// Opening files in the main window: grids, curve files and solver meshes as jobs, a solution (HARLEY, SU2's
// restart .csv, .vtu/.vtk point data) as a job on the open grid, dropped files, the open dialogs and the
// recent files. Every way in runs the `open` / `drop` command (openFromUser), which asks before unexported
// changes are lost.
#include <QAction>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMimeData>
#include <QSettings>
#include <QUrl>
#include <algorithm>

#include "MainWindow.h"
#include "commands/ActionBinding.h"
#include "model/GridSnapshot.h"
#include "model/OpenFile.h"
#include "model/RecentFiles.h"
#include "model/Settings.h"
#include "panels/InputPanel.h"
#include "panels/JobProgress.h"
#include "util/Errors.h"

namespace harley::ui {

namespace {

constexpr int kMaxRecentFiles = 8;  // the File > Open recent menu

}  // namespace

QString MainWindow::openFile(const QString& path) {
  if (const QString why = busyRefusal(path); !why.isEmpty()) return why;
  OpenOutcome opened;
  try {
    opened = readDocumentFile(path);
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  }
  installOpened(opened);
  return {};
}

bool MainWindow::startOpen(const QString& path) {
  if (job_->isRunning()) return false;
  const QString title = tr("Open %1").arg(QFileInfo(path).fileName());
  return runJob<OpenOutcome>(
      title, inputPanel_->progress(),
      [path](ProgressObserver& observer) { return readDocumentFile(path, &observer); },
      [this](OpenOutcome& opened) { installOpened(opened); });
}

void MainWindow::installOpened(OpenOutcome& opened) {
  if (opened.grid)
    document_.replaceWithMesh(std::move(*opened.grid), opened.path);
  else
    document_.replaceInput(std::move(opened.input), opened.path, std::move(opened.markers));
  addRecentFile(opened.path);
  inform(tr("Opened %1").arg(opened.path));
}

QString MainWindow::solutionRefusal(const QString& path) const {
  if (const QString why = busyRefusal(path); !why.isEmpty()) return why;
  const DocumentView current = document_.view();
  if (!current.mesh || current.gridPointCount == 0)
    return tr("%1: a solution is opened on the grid it belongs to: open the grid first (File > Open grid)")
        .arg(path);
  return {};
}

QString MainWindow::openSolution(const QString& path) {
  if (const QString why = solutionRefusal(path); !why.isEmpty()) return why;
  SolutionOutcome opened{path, {}};
  try {
    opened.state = readSolutionFor(document_.view(), path.toStdString());
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  }
  installSolution(opened);
  return {};
}

bool MainWindow::startOpenSolution(const QString& path) {
  if (job_->isRunning()) return false;
  if (const QString why = solutionRefusal(path); !why.isEmpty())
    return refuse(tr("Cannot open the solution"), why);
  // All the worker needs of the document: two counts, and the grid's points for a solution matched to them
  // by coordinates (.csv, .vtu, .vtk).
  const std::size_t gridPoints = document_.state().gridPointCount,
                    meshVertices = document_.domain().mesh.vertexCount();
  auto points =
      std::make_shared<const std::vector<Point2>>(pointsToMatch(document_.view(), path.toStdString()));
  return runJob<SolutionOutcome>(
      tr("Open %1").arg(QFileInfo(path).fileName()), inputPanel_->progress(),
      [path, points, gridPoints, meshVertices](ProgressObserver& observer) {
        return SolutionOutcome{
            path, readSolutionFor(*points, gridPoints, meshVertices, path.toStdString(), &observer)};
      },
      [this](SolutionOutcome& opened) { installSolution(opened); });
}

void MainWindow::installSolution(SolutionOutcome& opened) {
  const QString& path = opened.path;
  DocumentState after = document_.state();
  after.solution = std::move(opened.state);
  after.note = tr("solution %1").arg(QFileInfo(path).fileName());
  // Opening is an undo step (the solution follows undo), but it is no change to save.
  const bool wasClean = !document_.isModified();
  document_.commitState(std::move(after), tr("Open solution"));
  if (wasClean) document_.markSaved();
  updateTitle();
  addRecentFile(path);
  inform(tr("Opened the solution %1 (freestream Mach number %2)")
             .arg(path)
             .arg(document_.state().solution->header.fsmach));
}

FileKind MainWindow::fileKind(const QString& path) { return fileKindOf(path.toStdString()); }

QString MainWindow::openFiles(const QStringList& paths) {
  QStringList meshes, solutions;
  for (const QString& p : paths) (fileKind(p) == FileKind::Solution ? solutions : meshes) << p;
  QStringList errors;
  for (const QString& p : meshes)
    if (const QString e = openFile(p); !e.isEmpty()) errors << e;
  for (const QString& p : solutions)
    if (const QString e = openSolution(p); !e.isEmpty()) errors << e;
  return errors.join('\n');
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!event->mimeData()->hasUrls()) return;
  for (const QUrl& url : event->mimeData()->urls())
    if (!url.isLocalFile()) return;
  event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList paths;
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile()) paths << url.toLocalFile();
  if (paths.isEmpty()) return;
  event->acceptProposedAction();
  openFromUser(paths);
}

void MainWindow::openPointsDialog() {
  if (refusedNow("open")) return;  // no dialog for a file that cannot be opened now
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open points"), settings::startFolder("points", document_.inputPath()),
      tr("Point files (*.input *.dat *.txt);;Triangle .poly (*.poly);;All files (*)"));
  settings::rememberFolder("points", path);
  if (!path.isEmpty()) openFromUser({path});
}

void MainWindow::openSolutionDialog() {
  if (refusedNow("open-solution")) return;  // no dialog for a file that cannot be opened now
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open solution"), settings::startFolder("solution", document_.inputPath()),
      tr("Solution files (*.soln *.q *.new *.dat);;All files (*)"));
  settings::rememberFolder("solution", path);
  if (!path.isEmpty()) runCommand("open-solution", {path});
}

void MainWindow::openGridDialog() {
  if (refusedNow("open")) return;  // no dialog for a file that cannot be opened now
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open grid"), settings::startFolder("grid", document_.inputPath()),
      tr("HARLEY grids (*.grid *.dat);;SU2 and Gmsh meshes (*.su2 *.msh);;All files (*)"));
  settings::rememberFolder("grid", path);
  if (!path.isEmpty()) openFromUser({path});
}

QString MainWindow::openCommandFor(const QStringList& paths) {
  // Only a solution added to the open grid keeps the mesh; one file that replaces it is `open`.
  const bool replaces = std::any_of(paths.begin(), paths.end(),
                                    [](const QString& p) { return fileKind(p) != FileKind::Solution; });
  return paths.size() == 1 && replaces ? QStringLiteral("open") : QStringLiteral("drop");
}

void MainWindow::openFromUser(const QStringList& paths) {
  if (paths.isEmpty()) return;
  // The command asks before unexported changes are lost, and is refused while a job runs.
  runCommand(openCommandFor(paths), paths);
}

void MainWindow::addRecentFile(const QString& path) {
  QSettings settings;
  settings.setValue("recentFiles",
                    withRecentFile(settings.value("recentFiles").toStringList(), path, kMaxRecentFiles));
  refreshRecentMenu();
}

void MainWindow::refreshRecentMenu() {
  recentMenu_->clear();
  const QStringList files = distinctRecentFiles(QSettings().value("recentFiles").toStringList());
  for (const QString& f : files) {
    QString label = recentFileLabel(f);
    QAction* a = recentMenu_->addAction(label.replace('&', "&&"), this, [this, f] { openFromUser({f}); });
    a->setToolTip(f);
    nameCommand(a, openCommandFor({f}), {f});  // what openFromUser runs
  }
  recentMenu_->setEnabled(!files.isEmpty());
}

}  // namespace harley::ui
