// MainWindow's partitioning (manual Case 5): the Partition panel's dock and wiring, its File menu entries,
// the job, and the exports. Apart from MainWindow.cpp so that file stays about the window as a whole.
#include <QDockWidget>
#include <QMenu>

#include "MainWindow.h"
#include "commands/ActionBinding.h"
#include "model/DeferredCopy.h"
#include "model/OperationSettings.h"
#include "model/PartitionExport.h"
#include "model/PartitionState.h"
#include "panels/DisplayPanel.h"
#include "panels/JobProgress.h"
#include "panels/PartitionPanel.h"
#include "render/MeshView.h"
#include "render/PartitionOverlay.h"

namespace harley::ui {

void MainWindow::buildPartition() {
  partitionPanel_ = new PartitionPanel;
  auto* dock = new QDockWidget(tr("Partition"), this);
  dock->setObjectName("partitionDock");
  dock->setWidget(partitionPanel_);
  addDockWidget(Qt::RightDockWidgetArea, dock);
  if (auto* adapt = findChild<QDockWidget*>("adaptDock")) tabifyDockWidget(adapt, dock);
  partitionOverlay_ = std::make_unique<PartitionOverlay>(view_->renderer());
  partitionOverlay_->setBoundariesVisible(partitionPanel_->boundariesOn());
  partitionOverlay_->setCommunicationVisible(partitionPanel_->communicationOn());

  // Run is the command `partition DIM` (the rest of the panel's choices are the command's defaults).
  connect(partitionPanel_, &PartitionPanel::runRequested, this,
          [this] { runCommand("partition", {QString::number(settings_->partition().dimension)}); });
  connect(partitionPanel_, &PartitionPanel::cancelRequested, this, [this] { runCommand("cancel"); });
  connect(partitionPanel_, &PartitionPanel::fiedlerBisectionChanged, displayPanel_,
          &DisplayPanel::setFiedlerBisection);
  // Colour by part and Show Fiedler vector are the colour-by command.
  connect(partitionPanel_, &PartitionPanel::colourRequested, this, [this](const ColourBy& colour) {
    if (colour.kind == ColourBy::Kind::Fiedler)
      runCommand("colour-by", {"fiedler", "bisection", QString::number(colour.bisection)});
    else
      runCommand("colour-by", {"part"});
  });
  connect(partitionPanel_, &PartitionPanel::boundariesToggled, this, [this](bool on) {
    partitionOverlay_->setBoundariesVisible(on);
    view_->requestRender();
  });
  // A part is highlighted by a click on its row, or on one of its cells in the view.
  connect(partitionPanel_, &PartitionPanel::partSelected, this, [this](int part) {
    partitionOverlay_->highlightPart(part);
    view_->requestRender();
  });
  connect(view_, &MeshView::pickedAt, this, [this] {
    const auto& parts = document_.state().partition;
    const std::optional<TriangleId> cell = view_->pickedCell();
    if (parts)
      partitionPanel_->selectPart(cell && *cell < parts->partOfSlot.size() ? int(parts->partOfSlot[*cell])
                                                                           : -1);
  });
  connect(partitionPanel_, &PartitionPanel::communicationToggled, this, [this](bool on) {
    partitionOverlay_->setCommunicationVisible(on);
    view_->requestRender();
  });
}

void MainWindow::buildPartitionExports(QMenu* file) {
  const auto add = [&](const QString& text, const QString& tip, const QString& filter, PartitionFile kind) {
    QAction* action = file->addAction(text, this, [this, text, filter, kind] {
      const QString title = QString(text).remove('&').remove(QStringLiteral("…"));
      // GRID.part.P and GRID.comm.P name the part count; the VTU files their own extension.
      const std::uint32_t parts =
          document_.state().partition ? document_.state().partition->result.partCount : 0;
      const QString extension = kind == PartitionFile::Parts      ? QString("part.%1").arg(parts)
                                : kind == PartitionFile::Schedule ? QString("comm.%1").arg(parts)
                                : kind == PartitionFile::Vtu      ? QString("vtu")
                                                                  : QString("pvtu");
      exportDialog(title, filter, extension,
                   kind == PartitionFile::Parts      ? "export-part"
                   : kind == PartitionFile::Schedule ? "export-schedule"
                   : kind == PartitionFile::Vtu      ? "export-partitioned-vtu"
                                                     : "export-pvtu");
    });
    action->setToolTip(tip);
    nameCommand(action,  // the file is asked for first
                kind == PartitionFile::Parts      ? "export-part"
                : kind == PartitionFile::Schedule ? "export-schedule"
                : kind == PartitionFile::Vtu      ? "export-partitioned-vtu"
                                                  : "export-pvtu",
                {}, true);
    partitionExportActions_.push_back(action);
  };
  add(tr("Export part &file…"), tr("GRID.part.P: each cell's part, one a line, in grid cell order"),
      tr("Part files (*.part.*);;All files (*)"), PartitionFile::Parts);
  add(tr("Export &schedule…"),
      tr("GRID.comm.P: one line per exchange, \"cycle part_a part_b shared_vertices\""),
      tr("Schedules (*.comm.*);;All files (*)"), PartitionFile::Schedule);
  add(tr("Export VTU with &parts…"), tr("The grid as one .vtu with the \"part\" cell array"),
      tr("VTK unstructured grids (*.vtu)"), PartitionFile::Vtu);
  add(tr("Export parallel VT&U (.pvtu)…"), tr("A .pvtu with one .vtu piece per part beside it"),
      tr("Parallel VTK unstructured grids (*.pvtu)"), PartitionFile::Pvtu);
  for (QAction* a : partitionExportActions_) a->setEnabled(false);
}

void MainWindow::showPartition() {
  const DocumentView m = document_.view();
  bool fiedler = false;
  if (m.partition)
    for (const BisectionRecord& b : m.partition->result.bisections)
      fiedler = fiedler || !b.fiedlerVector.empty();
  partitionPanel_->showPartition(document_.state().partition);
  partitionPanel_->setAvailable(document_.hasMesh());
  displayPanel_->setPartitionAvailable(m.partition != nullptr, fiedler);
  for (QAction* a : partitionExportActions_) a->setEnabled(m.partition != nullptr);
  partitionOverlay_->show(m);
  view_->requestRender();
}

bool MainWindow::startPartition() { return startPartition(settings_->partition().request()); }

bool MainWindow::startPartition(const PartitionRequest& request) {
  if (job_->isRunning()) return false;
  if (!document_.hasMesh())
    return refuse(tr("Cannot partition"),
                  tr("There is no mesh to partition: open a grid or triangulate first."));
  if (const std::optional<std::string> why =
          pipeline::partitionRefusal(document_.domain().mesh.cellCount(), request)) {
    // More parts than cells is mended by a smaller dimension; a dimension out of range names its range.
    const bool tooManyParts = request.dimension >= 0 && request.dimension <= kMaxPartitionDimension;
    return refuse(
        tr("Cannot partition"),
        QString::fromStdString(*why) + (tooManyParts ? tr(": choose a smaller dimension.") : QString()));
  }
  const std::size_t parts = std::size_t(1) << request.dimension;
  PartitionSettings settings = settings_->partition();
  settings.setRequest(request);
  settings_->setPartition(settings);
  const QString title = tr("Partition (%1 parts, %2)").arg(parts).arg(partitionMethodTitle(request.method));
  const auto current = document_.deferredCopy();  // the worker's own, made by the worker
  const auto work = [current, request](ProgressObserver& observer) {
    return PartitionOutcome{
        std::make_shared<const PartitionState>(partitionMesh(current->get().domain, request, &observer))};
  };
  return runJob<PartitionOutcome>(title, partitionPanel_->progress(), work,
                                  [this, title](PartitionOutcome& outcome) {
                                    // runJob enters it only into the document it started from, unchanged
                                    // since.
                                    const QString summary = partitionSummary(*outcome.state);
                                    DocumentState after = document_.state();
                                    after.partition = outcome.state;
                                    document_.commitState(std::move(after), title);
                                    if (displayPanel_->colourBy().kind == ColourBy::Kind::Uniform)
                                      displayPanel_->setColourBy(ColourBy::byPart());
                                    partitionPanel_->progress()->finish(tr("Partitioned"), true);
                                    inform(title + ": " + summary);
                                  });
}

}  // namespace harley::ui
