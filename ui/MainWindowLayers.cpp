// MainWindow's boundary layer (issue 19): the Boundary layer panel's dock, its binding to the layer
// settings, its buttons and wall boxes (which run the layer commands, commands/LayerCommands.h), walls
// picked by a click on a curve in the view, the report of the layer in the mesh, and the job that grows
// it. Apart from MainWindow.cpp so that file stays about the window as a whole.
#include <QAbstractButton>
#include <QDockWidget>
#include <QScrollArea>
#include <algorithm>

#include "MainWindow.h"
#include "commands/ActionBinding.h"
#include "io/Markers.h"
#include "model/DeferredCopy.h"
#include "model/LayerOperation.h"
#include "model/LayerState.h"
#include "model/OperationSettings.h"
#include "model/Picking.h"
#include "panels/LayerPanel.h"
#include "panels/SettingsBinding.h"
#include "pipeline/LayerReport.h"
#include "render/MeshView.h"

namespace harley::ui {

namespace {

// "2  wing (wall)": each curve's number and marker, for the wall list.
QStringList curveLabels(const Document& d) {
  QStringList labels;
  const std::vector<Marker> markers = markersForCurves(d.domain().markers, d.markedCurveCount());
  for (std::size_t k = 0; k < markers.size(); ++k)
    labels << QStringLiteral("%1  %2 (%3)")
                  .arg(k + 1)
                  .arg(QString::fromStdString(markers[k].name),
                       QString::fromStdString(markerKindName(markers[k])));
  return labels;
}

QString wallsWord(const std::vector<std::size_t>& walls) {
  QStringList words;
  for (const std::size_t k : walls) words << QString::number(k);
  return words.isEmpty() ? QStringLiteral("none") : words.join(',');
}

// The report of the layer in the document's mesh (harley's lines), or empty.
QString layerReportOf(const Document& d) {
  const LayerState* layers = d.state().layers.get();
  if (!layers) return {};
  pipeline::BoundaryLayerOutcome report;
  report.firstHeight = layers->firstHeight;
  report.walls = layers->walls;
  report.statistics = layers->statistics;
  return QString::fromStdString(pipeline::layerReport(report)).trimmed();
}

}  // namespace

void MainWindow::buildLayerPanel() {
  layerPanel_ = new LayerPanel;
  auto* scroll = new QScrollArea;
  scroll->setWidget(layerPanel_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* dock = new QDockWidget(tr("Boundary layer"), this);
  dock->setObjectName("layersDock");
  dock->setWidget(scroll);
  addDockWidget(Qt::RightDockWidgetArea, dock);
  if (auto* refine = findChild<QDockWidget*>("refinementDock")) tabifyDockWidget(refine, dock);
  using S = OperationSettings;
  harley::ui::bindSettings(layerPanel_, settings_, &S::layers, &S::setLayers, &S::layersChanged,
                           &LayerPanel::settingsEdited);
  connect(layerPanel_, &LayerPanel::wallsEdited, this,
          [this](const std::vector<std::size_t>& walls) { runCommand("layers", {wallsWord(walls)}); });
  connect(layerPanel_, &LayerPanel::wallSelected, view_, [this](int k) { view_->highlightCurve(k); });
  connect(layerPanel_, &LayerPanel::growRequested, this, [this] { runCommand("grow-layers"); });
  connect(layerPanel_, &LayerPanel::clearRequested, this, [this] { runCommand("clear-layers"); });
  // Pick walls: a click on a curve (its nearest edge a segment of it, or its nearest vertex a point of it)
  // switches that curve, by the layers command.
  connect(view_, &MeshView::pickedAt, this, [this](const Point2& at) {
    if (!layerPanel_->picking() || !document_.hasMesh()) return;
    const PickResult p = pick(document_.view(), at);
    const std::uint32_t curve = p.edgeCurve != kNoId ? p.edgeCurve : p.vertexCurve;
    if (curve == kNoId) {
      layerPanel_->setMessage(tr("No curve there: click on a curve to switch it as a wall."));
      return;
    }
    layerPanel_->setMessage({});
    std::vector<std::size_t> walls = settings_->layers().walls;
    const std::size_t k = curve + 1;
    if (const auto it = std::find(walls.begin(), walls.end(), k); it != walls.end())
      walls.erase(it);
    else
      walls.push_back(k);
    std::sort(walls.begin(), walls.end());
    runCommand("layers", {wallsWord(walls)});
  });
  const auto follow = [this] {
    layerPanel_->setCurves(curveLabels(document_));
    layerPanel_->setReport(layerReportOf(document_));
  };
  connect(&document_, &Document::changed, this, follow);
  follow();
  nameCommand(layerPanel_->findChild<QAbstractButton*>("layerGrow"), "grow-layers");
  nameCommand(layerPanel_->findChild<QAbstractButton*>("layerClear"), "clear-layers");
  markNotACommand(layerPanel_->findChild<QAbstractButton*>("layerPick"),
                  tr("makes a click in the view run the layers command for the curve clicked"));
}

bool MainWindow::startLayers() {
  if (job_->isRunning()) return false;
  const QString title = tr("Grow boundary layer");
  if (!document_.hasMesh() || document_.domain().curves.empty())
    return refuse(title, tr("Boundary layers grow on a domain's curves: open a curve file and triangulate "
                            "it first."));
  if (document_.state().solution)
    return refuse(title, tr("The mesh has a flow solution, whose values no layer point would have: grow the "
                            "layer before the flow is solved."));
  if (document_.state().layers)
    return refuse(title, tr("The mesh has a boundary layer already: undo it, or triangulate again, first."));
  const pipeline::BoundaryLayerRequest request = settings_->layers().request(document_.state().criterion);
  std::optional<SizeSpec> size;
  if (!settings_->size().spec.empty()) size = settings_->size().spec;
  const auto current = document_.deferredCopy();  // the worker's own, made by the worker
  const auto work = [current, request, size](ProgressObserver& observer) {
    return growLayersSnapshot(current->get(), request, size, observer);
  };
  return runJob<MeshOutcome>(title, layerPanel_->progress(), work,
                             [this, title](MeshOutcome& outcome) { commitMesh(outcome.snapshot, title); });
}

}  // namespace harley::ui
