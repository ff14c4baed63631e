#include "render/MeshView.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLookupTable.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProp3D.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QRubberBand>
#include <QTimer>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/Predicates.h"
#include "model/BackgroundTask.h"
#include "model/Picking.h"
#include "render/CellNumbers.h"
#include "render/ColourLegend.h"
#include "render/ContourLines.h"
#include "render/InteractionLod.h"
#include "render/MarkerColours.h"
#include "render/ScaleBar.h"
#include "solution/FlowState.h"
#include "tools/EditTool.h"
#include "triangulate/Locate.h"
#include "vtk/MeshToVtk.h"

namespace harley::ui {

namespace {

// Flat colours: a 2-D mesh has no shading to show, and flat colours keep what the user (and the GUI
// tests) see exactly the colours chosen.
void makeFlat(vtkActor* actor, const double rgb[3]) {
  vtkProperty* p = actor->GetProperty();
  p->SetColor(rgb[0], rgb[1], rgb[2]);
  p->SetAmbient(1.0);
  p->SetDiffuse(0.0);
  p->SetSpecular(0.0);
}

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* data,
                                   vtkSmartPointer<vtkPolyDataMapper>* mapperOut = nullptr) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  if (mapperOut) *mapperOut = mapper;
  return actor;
}

// How far overlays are lifted towards the camera (which looks down -z), in units of the frame: over the
// cells, and in this order over each other.
constexpr double kVerticesLift = 1e-3, kCurvesLift = 2e-3, kHighlightLift = 4e-3, kPickLift = 5e-3,
                 kMarksLift = 4.5e-3, kOverlayLift = 6e-3;

}  // namespace

MeshView::MeshView(QWidget* parent) : VtkRenderWidget(parent) {
  renderer()->GetActiveCamera()->ParallelProjectionOn();
  lookupTable_ = vtkSmartPointer<vtkLookupTable>::New();
  lookupTable_->SetHueRange(0.667, 0.0);  // blue (low) to red (high)
  lookupTable_->Build();
  legend_ = std::make_unique<ColourLegend>(renderer());
  lookupTable_->SetNanColor(0.82, 0.82, 0.82, 1.0);  // where a field is not defined (a Fiedler vector's)
  scaleBar_ = std::make_unique<ScaleBar>(renderer());
  cellNumbers_ = std::make_unique<CellNumbers>(renderer());
  frameMatrix_ = vtkSmartPointer<vtkMatrix4x4>::New();
  // Every 3-D prop is drawn through the frame, whoever added it (see render/RenderData.h).
  frameObserver_ = renderer()->AddObserver(vtkCommand::StartEvent, this, &MeshView::frameProps);
  band_ = new QRubberBand(QRubberBand::Rectangle, this);
  lod_ = std::make_unique<InteractionLod>(renderer());
  lodIdle_ = new QTimer(this);
  lodIdle_->setSingleShot(true);
  lodIdle_->setInterval(kLodIdleMs);
  connect(lodIdle_, &QTimer::timeout, this, [this] {
    if (!dragging_) endMove();
  });
  sceneTask_ = std::make_unique<BackgroundTask>();
  // The cursor's coordinates follow it without a button pressed.
  setMouseTracking(true);
}

MeshView::~MeshView() {
  // A build under way ends first (it may read the document and it hands its scene to this view).
  if (gate_) gate_->cancel();
  sceneTask_.reset();
  QObject::disconnect(aboutToChange_);
  QObject::disconnect(changeAbandoned_);
  renderer()->RemoveObserver(frameObserver_);
}

void MeshView::frameProps(vtkObject*, unsigned long, void*) {
  vtkPropCollection* props = renderer()->GetViewProps();
  props->InitTraversal();
  while (vtkProp* p = props->GetNextProp())
    if (auto* p3 = vtkProp3D::SafeDownCast(p); p3 && p3->GetUserMatrix() != frameMatrix_.Get())
      p3->SetUserMatrix(frameMatrix_);
  // The copy follows what changed since the last frame (a new field, an edit) while it is drawn.
  applyLod();
  // Overlays come and go: the clipping range always holds them all.
  renderer()->ResetCameraClippingRange();
  // The legend fits the window as it is now (a screenshot's size included).
  layoutLegend();
}

void MeshView::setFrame(const ViewFrame& frame) {
  // Keep what the camera shows, in model units: only its render coordinates change.
  vtkCamera* camera = renderer()->GetActiveCamera();
  double focal[3], position[3];
  camera->GetFocalPoint(focal);
  camera->GetPosition(position);
  const Point2 centre = frame_.toModel(focal[0], focal[1]);
  const double ratio = frame_.scale / frame.scale;
  const auto f = frame.toRender(centre);
  camera->SetParallelScale(camera->GetParallelScale() * ratio);
  camera->SetFocalPoint(f[0], f[1], focal[2] * ratio);
  camera->SetPosition(f[0], f[1], position[2] * ratio);
  frame_ = frame;
  // A new matrix object, so every prop sees a new user matrix (and recomputes its own).
  frameMatrix_ = vtkSmartPointer<vtkMatrix4x4>::New();
  frameMatrix_->DeepCopy(frame.matrix().data());
}

void MeshView::watch(const Document& document) {
  if (document_ == &document) return;
  QObject::disconnect(aboutToChange_);
  QObject::disconnect(changeAbandoned_);
  document_ = &document;
  // Direct: the document is written right after it returns.
  aboutToChange_ = connect(&document, &Document::aboutToChange, this, &MeshView::documentAboutToChange,
                           Qt::DirectConnection);
  // A change that does not happen (a refused edit) sends no changed(): the build it stopped starts again.
  changeAbandoned_ = connect(
      &document, &Document::changeAbandoned, this,
      [this] {
        if (sceneOutOfDate_ && document_) showDocument(*document_);
      },
      Qt::DirectConnection);
}

void MeshView::documentAboutToChange() {
  if (!gate_ || !gate_->abandon()) return;  // no build reading the document
  // The build stopped reading and will not deliver: the change's changed() asks for a new one, or its
  // changeAbandoned() builds again from the document as it is.
  gate_.reset();
  sceneOutOfDate_ = true;
}

void MeshView::showDocument(const Document& document) {
  watch(document);
  if (highlightActor_) renderer()->RemoveActor(highlightActor_);
  highlightActor_ = nullptr;
  highlighted_ = -1;
  if (pickActor_) renderer()->RemoveActor(pickActor_);
  pickActor_ = nullptr;
  picked_.reset();
  cellNumber_.clear();
  snapshot_ = document.view();
  inputCurves_.clear();
  for (const InputCurve& c : document.input().curves) inputCurves_.push_back(c.points);
  if (snapshot_.mesh) {
    requestScene();
    return;
  }
  // No mesh: the input's points and curves, at once; a build under way is not wanted any more.
  ++sceneGeneration_;
  if (gate_) gate_->cancel();
  gate_.reset();
  scenePending_ = sceneOutOfDate_ = false;
  clearMesh();
  bounds_ = {};
  for (const Point2& p : document.input().interior) bounds_.add(p);
  for (const InputCurve& c : document.input().curves)
    for (const Point2& p : c.points) bounds_.add(p);
  if (!frame_.suits(bounds_)) setFrame(ViewFrame::around(bounds_));
  meanEdge_ = 0.0;
  if (!document.input().interior.empty()) {
    pointsActor_ = actorFor(vtkio::pointsToPolyData(document.input().interior));
    const double yellow[3] = {1.0, 0.85, 0.2};
    makeFlat(pointsActor_, yellow);
    pointsActor_->GetProperty()->SetPointSize(4);
    renderer()->AddActor(pointsActor_);
  }
  curves_ = inputCurves_;
  buildCurves();
  showFieldPicture();
  applyOptions();
  if (fitPending_) {
    fitPending_ = false;
    fitToView();
  }
  emit shown();
  emit sceneReady();
}

void MeshView::clearMesh() {
  for (vtkActor* a : {meshActor_.Get(), pointsActor_.Get(), contourActor_.Get(), dashedContourActor_.Get(),
                      verticesActor_.Get(), pictureActor_.Get()})
    if (a) renderer()->RemoveActor(a);
  meshActor_ = pointsActor_ = contourActor_ = dashedContourActor_ = verticesActor_ = pictureActor_ = nullptr;
  pictureData_ = nullptr;
  pictureMapper_ = nullptr;
  contourSegments_ = dashedContourSegments_ = 0;
  solidLevels_.clear();
  dashedLevels_.clear();
  meshMapper_ = nullptr;
  meshData_ = nullptr;
  slots_.clear();
  incrementalValid_ = false;
  cellNumber_.clear();
}

SceneRequest MeshView::sceneRequest() const {
  SceneRequest r;
  r.colourBy = colourBy_;
  r.threshold = threshold_;
  r.contours = contoursOn_;
  r.contourLevels = contourLevels_;
  r.lodMinCells = lod_->minCells();
  r.lodTargetCells = lod_->targetCells();
  return r;
}

bool MeshView::buildsInBackground() const {
  // The worker keeps the document's state alive and is stopped by its aboutToChange: it needs the document.
  return document_ && snapshot_.mesh && snapshot_.mesh->cellCount() >= backgroundCells_;
}

void MeshView::requestScene() {
  sceneOutOfDate_ = false;
  const quint64 generation = ++sceneGeneration_;
  if (gate_) gate_->cancel();  // an older build's scene is not wanted any more
  gate_.reset();
  const SceneRequest request = sceneRequest();
  if (!buildsInBackground()) {
    const auto never = [] { return false; };
    MeshScene scene;
    readScene(snapshot_, request, scene, never);
    finishScene(scene, request, never);
    installScene(std::move(scene));
    return;
  }
  scenePending_ = true;
  auto gate = std::make_shared<SceneGate>();
  gate_ = gate;
  // What the snapshot points to in the state lives as long as the build (a state change replaces it without
  // aboutToChange); the domain is the live one, read only while the gate is held.
  const std::shared_ptr<const SolutionState> solution = document_->state().solution;
  const std::shared_ptr<const PartitionState> partition = document_->state().partition;
  sceneTask_->run([this, view = snapshot_, request, gate, solution, partition,
                   generation](const std::atomic<bool>& stop) -> std::function<void()> {
    const auto stopped = [&] { return stop.load() || gate->abandoned(); };
    if (!gate->enter()) return {};
    auto scene = std::make_shared<MeshScene>();
    try {
      const bool read = readScene(view, request, *scene, stopped);
      gate->leave();
      if (!read || stopped() || !finishScene(*scene, request, stopped)) return {};
    } catch (const std::exception& e) {
      // (Out of memory, say.) The previous picture stays, still pending: the next change builds again.
      gate->leave();
      qWarning("MeshView: the scene could not be built: %s", e.what());
      return {};
    }
    return [this, scene, generation] {
      if (generation != sceneGeneration_) return;  // a newer request was made meanwhile
      ++backgroundBuilds_;
      installScene(std::move(*scene));
    };
  });
}

void MeshView::waitForScene(bool fullDetail) {
  if (sceneOutOfDate_ && document_) showDocument(*document_);
  if (scenePending_) sceneTask_->deliverNow();
  if (fullDetail && !dragging_) endMove();
}

void MeshView::installScene(MeshScene scene) {
  gate_.reset();
  clearMesh();
  meshData_ = scene.mesh;
  slots_ = std::move(scene.cellSlots);
  incremental_ = std::move(scene.incremental);
  incrementalValid_ = scene.incrementalValid;
  bounds_ = scene.bounds;
  if (!frame_.suits(bounds_)) setFrame(ViewFrame::around(bounds_));
  meanEdge_ = scene.meanEdge;
  // The mesh's own curves (an opened grid's, or the input's as refinement split them), else the input's.
  curves_ = scene.curves.empty() ? inputCurves_ : std::move(scene.curves);
  buildCurves();
  if (highlighted_ >= int(curves_.size())) highlightCurve(-1);
  meshActor_ = actorFor(meshData_, &meshMapper_);
  makeFlat(meshActor_, kMeshColour);
  meshActor_->GetProperty()->SetEdgeColor(0.10, 0.12, 0.22);
  renderer()->AddActor(meshActor_);
  field_ = std::move(scene.field);
  applyFieldColours();
  installContours(std::move(scene.contours));
  if (scene.lod) lod_->adopt(scene.lod, scene.lodGrid, meshData_, scene.lodSeconds);
  scenePending_ = false;
  // A new large picture is drawn coarse first (the copy takes a tenth of the full mesh's first frame, whose
  // buffers are built then), and in full detail when the idle time has passed, as after a move.
  if (shownCellCount() > lod_->minCells()) {
    moving_ = true;
    lodIdle_->start();
  }
  showPick();
  applyOptions();
  if (fitPending_) {
    fitPending_ = false;
    fitToView();
  }
  emit shown();
  emit sceneReady();
}

void MeshView::buildCurves() {
  if (curvesActor_) renderer()->RemoveActor(curvesActor_);
  curvesActor_ = nullptr;
  if (curves_.empty()) return;
  vtkSmartPointer<vtkPolyData> lines = polylines(curves_, true);
  curvesByMarker_ = options_.markers;
  if (curvesByMarker_) colourCurvesByMarker(*lines);
  curvesActor_ = actorFor(lines);
  const double orange[3] = {1.0, 0.55, 0.1};
  makeFlat(curvesActor_, orange);
  if (curvesByMarker_) {
    curvesActor_->GetMapper()->ScalarVisibilityOn();
    curvesActor_->GetMapper()->SetScalarModeToUseCellData();
    curvesActor_->GetMapper()->SetColorModeToDirectScalars();
    curvesActor_->GetProperty()->SetLineWidth(3);
  }
  if (!curvesByMarker_) curvesActor_->GetProperty()->SetLineWidth(2);
  curvesActor_->SetPosition(0.0, 0.0, kCurvesLift * frame_.scale);
  renderer()->AddActor(curvesActor_);
  showMarkerLegend();
}

void MeshView::showMarkerLegend() {
  if (field_) return;  // the field's legend has the place
  if (!options_.markers || curves_.empty()) {
    if (legend_->categorical() || !options_.markers) legend_->hide();
    return;
  }
  const std::vector<Marker> markers =
      markersForCurves(document_ ? document_->domain().markers : std::vector<Marker>{}, curves_.size());
  legend_->showCategories(tr("Boundary markers"), markerLegendEntries(markers));
  layoutLegend();
}

void MeshView::applyEdit(const DocumentView& snapshot, const EditChanges& changes) {
  snapshot_ = snapshot;
  if (!snapshot_.mesh) return;
  if (!scenePending_ && (!meshData_ || !meshActor_)) return;  // the document's next change rebuilds all
  const Mesh& mesh = *snapshot_.mesh;
  // By parts only in the layout the incremental update follows: every cell shown, in slot order (with a
  // threshold an edit can move cells into or out of the shown set: rebuild), and only on the picture of
  // the mesh before the edit (not while a newer one is being built).
  if (!scenePending_ && !threshold_ && incrementalValid_ && incremental_.apply(meshData_, mesh, changes)) {
    ++incrementalUpdates_;
    slots_ = shownSlots(mesh);
    meshGeometryChanged();
    applyField();
    applyContours();
    applyOptions();
    emit shown();
  } else {
    ++rebuildUpdates_;
    requestScene();  // shown() follows when the scene is installed
  }
}

void MeshView::meshGeometryChanged() {
  const Mesh& mesh = *snapshot_.mesh;
  cellNumber_.clear();
  bounds_ = cellBounds(mesh);
  if (!frame_.suits(bounds_)) setFrame(ViewFrame::around(bounds_));
  meanEdge_ = meanEdgeOf(mesh);
  if (!snapshot_.curves.empty()) {
    curves_.clear();
    for (const DomainCurve& c : snapshot_.curves) {
      curves_.emplace_back();
      for (VertexId v : c.vertices) curves_.back().push_back(mesh.point(v));
    }
    buildCurves();
  }
  // The vertices' cells follow the shown cells: applyOptions makes them again.
  if (verticesActor_) renderer()->RemoveActor(verticesActor_);
  verticesActor_ = nullptr;
  showPick();
}

void MeshView::setTool(EditTool* tool) {
  if (tool_ && tool_ != tool) tool_->cancel();
  tool_ = tool;
  toolDragging_ = false;
}

void MeshView::setOverlay(const std::vector<std::vector<Point2>>& polylines, bool closed) {
  if (overlayActor_) renderer()->RemoveActor(overlayActor_);
  overlayActor_ = nullptr;
  overlayData_ = nullptr;
  if (!polylines.empty()) {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    for (const std::vector<Point2>& line : polylines) {
      if (line.size() < 2) continue;
      const vtkIdType first = points->GetNumberOfPoints();
      for (const Point2& p : line) points->InsertNextPoint(p.x, p.y, 0.0);
      const vtkIdType n = vtkIdType(line.size());
      for (vtkIdType k = 0; k + 1 < n + (closed && n > 2 ? 1 : 0); ++k) {
        const vtkIdType segment[2] = {first + k, first + (k + 1) % n};
        lines->InsertNextCell(2, segment);
      }
    }
    overlayData_ = vtkSmartPointer<vtkPolyData>::New();
    overlayData_->SetPoints(points);
    overlayData_->SetLines(lines);
    overlayActor_ = actorFor(overlayData_);
    const double magenta[3] = {0.85, 0.0, 0.75};
    makeFlat(overlayActor_, magenta);
    overlayActor_->GetProperty()->SetLineWidth(2.5);
    // Over the cells, their edges and the other overlays (model units: the frame's matrix follows).
    overlayActor_->SetPosition(0.0, 0.0, kOverlayLift * frame_.scale);
    renderer()->AddActor(overlayActor_);
  }
  requestRender();
}

vtkPolyData* MeshView::meshData() const { return meshData_; }

long long MeshView::overlayLineCount() const { return overlayData_ ? overlayData_->GetNumberOfLines() : 0; }

QPointF MeshView::widgetAt(const Point2& world) const {
  const int* size = renderWindow()->GetSize();
  double focal[3];
  renderer()->GetActiveCamera()->GetFocalPoint(focal);
  const double wpp = worldPerDevicePixel();
  const auto r = frame_.toRender(world);
  const double dx = (r[0] - focal[0]) / wpp + 0.5 * size[0];
  const double dy = (r[1] - focal[1]) / wpp + 0.5 * size[1];
  // VTK display (device pixels, origin bottom-left) back to widget (logical) pixels: toVtkDisplay inverted.
  const double ratio = devicePixelRatioF();
  const double deviceHeight = (this->size() * ratio).height();
  return {dx / ratio, (deviceHeight - 1.0 - dy) / ratio};
}

void MeshView::setDisplayOptions(const DisplayOptions& options) {
  options_ = options;
  applyOptions();
}

void MeshView::setThreshold(const std::optional<CellThreshold>& threshold) {
  if (threshold == threshold_) return;
  threshold_ = threshold;
  if (!snapshot_.mesh) return;
  requestScene();
}

void MeshView::applyOptions() {
  if (curvesActor_ && curvesByMarker_ != options_.markers) buildCurves();  // coloured anew
  if (curvesActor_) curvesActor_->SetVisibility(options_.curves);
  if (options_.vertices && meshData_ && !verticesActor_ && !scenePending_) {
    vtkNew<vtkPolyData> data;
    data->SetPoints(meshData_->GetPoints());
    data->SetVerts(vertexCells(*snapshot_.mesh, slots_));
    verticesActor_ = actorFor(data);
    const double dark[3] = {0.08, 0.08, 0.1};
    makeFlat(verticesActor_, dark);
    verticesActor_->GetProperty()->SetPointSize(5);
    verticesActor_->SetPosition(0.0, 0.0, kVerticesLift * frame_.scale);
    renderer()->AddActor(verticesActor_);
  }
  if (verticesActor_) verticesActor_->SetVisibility(options_.vertices);
  if (!options_.cellNumbers) cellNumbers_->clear();
  cameraChanged();
}

bool MeshView::verticesDrawn() const { return verticesActor_ && verticesActor_->GetVisibility(); }

bool MeshView::curvesDrawn() const { return curvesActor_ && curvesActor_->GetVisibility(); }

int MeshView::cellNumberCount() const { return cellNumbers_->labelCount(); }

bool MeshView::scaleBarDrawn() const { return scaleBar_->visible() && scaleBar_->pixels() > 0; }

void MeshView::cameraChanged() {
  const double modelPerPixel = worldPerDevicePixel() * frame_.scale;
  // Edges: the user's choice, or (automatic) only when they are a few pixels apart and not too many.
  bool edges = false;
  edgeNote_.clear();
  if (meshActor_) {
    switch (options_.edges) {
      case EdgeMode::Shown:
        edges = true;
        break;
      case EdgeMode::Hidden:
        break;
      case EdgeMode::Automatic: {
        const double pixels = modelPerPixel > 0 ? meanEdge_ / modelPerPixel : 0.0;
        if (shownCellCount() > DisplayOptions::kMaxAutoEdgeCells)
          edgeNote_ = tr("Edges hidden: %1 cells (automatic edges stop at %2; choose Edges: shown)")
                          .arg(shownCellCount())
                          .arg(DisplayOptions::kMaxAutoEdgeCells);
        else if (pixels < DisplayOptions::kMinEdgePixels)
          edgeNote_ = tr("Edges hidden: about %1 px apart at this zoom (zoom in, or choose Edges: shown)")
                          .arg(pixels, 0, 'f', 1);
        else
          edges = true;
        break;
      }
    }
    meshActor_->GetProperty()->SetEdgeVisibility(edges);
  }
  if (edges != edgesDrawn_) {
    edgesDrawn_ = edges;
    emit edgesDrawnChanged(edges);
  }
  // Cell numbers, when few cells are in view.
  numbersNote_.clear();
  // (Not while a newer scene is being built: the cells shown are not the document's.)
  if (options_.cellNumbers && snapshot_.mesh && meshData_ && !scenePending_) {
    const Mesh& mesh = *snapshot_.mesh;
    if (cellNumber_.empty()) {
      cellNumber_.assign(mesh.triangleSlotCount(), 0);
      std::size_t n = 0;
      for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
        if (mesh.isCell(t)) cellNumber_[t] = ++n;
    }
    vtkCamera* camera = renderer()->GetActiveCamera();
    double focal[3];
    camera->GetFocalPoint(focal);
    const int* size = renderWindow()->GetSize();
    const double halfH = camera->GetParallelScale();
    const double halfW = size[1] > 0 ? halfH * double(size[0]) / double(size[1]) : halfH;
    const double box[4] = {focal[0] - halfW, focal[0] + halfW, focal[1] - halfH, focal[1] + halfH};
    const long long inView =
        cellNumbers_->update(mesh, slots_, cellNumber_, frame_, box, DisplayOptions::kMaxNumberedCells);
    if (inView > DisplayOptions::kMaxNumberedCells)
      numbersNote_ = tr("Cell numbers: %1 cells in view; zoom in to %2 or fewer")
                         .arg(inView)
                         .arg(DisplayOptions::kMaxNumberedCells);
  }
  scaleBar_->update(modelPerPixel, devicePixelRatioForVtk());
  scaleBar_->setVisible(options_.scaleBar && !bounds_.empty());
  updateNote();
  applyLod();
  requestRender();
}

void MeshView::applyLod() {
  const bool lod = lod_->update(moving_, meshActor_, meshMapper_, meshData_);
  if (verticesActor_) verticesActor_->SetVisibility(options_.vertices && !lod);
}

void MeshView::endMove() {
  lodIdle_->stop();
  if (!moving_) return;
  moving_ = false;
  const bool wasShown = lod_->shown();
  applyLod();
  if (wasShown) requestRender();
}

bool MeshView::lodShown() const { return lod_->shown(); }

void MeshView::updateNote() {
  QStringList parts;
  if (!edgeNote_.isEmpty()) parts << edgeNote_;
  if (!numbersNote_.isEmpty()) parts << numbersNote_;
  const QString note = parts.join('\n');
  if (note == note_) return;
  note_ = note;
  emit displayNoteChanged(note_);
}

MeshView::ModelWindow MeshView::modelWindow() const {
  double focal[3];
  renderer()->GetActiveCamera()->GetFocalPoint(focal);
  return {frame_.toModel(focal[0], focal[1]),
          renderer()->GetActiveCamera()->GetParallelScale() * frame_.scale};
}

void MeshView::showPick() {
  if (pickActor_) renderer()->RemoveActor(pickActor_);
  pickActor_ = nullptr;
  if (picked_ && snapshot_.mesh && *picked_ < snapshot_.mesh->triangleSlotCount() &&
      snapshot_.mesh->isCell(*picked_)) {
    const Triangle& T = snapshot_.mesh->triangle(*picked_);
    const std::vector<Point2> corners = {snapshot_.mesh->point(T.v[0]), snapshot_.mesh->point(T.v[1]),
                                         snapshot_.mesh->point(T.v[2])};
    pickActor_ = actorFor(polylines(std::span(&corners, 1), true));
    const double yellow[3] = {1.0, 0.95, 0.0};
    makeFlat(pickActor_, yellow);
    pickActor_->GetProperty()->SetLineWidth(3);
    pickActor_->SetPosition(0.0, 0.0, kPickLift * frame_.scale);
    renderer()->AddActor(pickActor_);
  } else {
    picked_.reset();
  }
  requestRender();
}

void MeshView::focusCell(TriangleId slot) {
  if (!snapshot_.mesh || slot >= snapshot_.mesh->triangleSlotCount() || !snapshot_.mesh->isCell(slot)) return;
  const Triangle& T = snapshot_.mesh->triangle(slot);
  ModelBounds box;
  Point2 centre{0.0, 0.0};
  for (VertexId v : T.v) {
    const Point2& p = snapshot_.mesh->point(v);
    box.add(p);
    centre.x += p.x / 3.0, centre.y += p.y / 3.0;
  }
  const double extent = std::max(box.width(), box.height());
  const double half = std::min(modelWindow().halfHeight, 5.0 * extent);
  zoomToBox({centre.x - half, centre.y - half}, {centre.x + half, centre.y + half});
  picked_ = slot;
  showPick();
  emit picked(describe(centre));
  emit pickedAt(centre);
}

void MeshView::setMarkedCells(const std::vector<std::array<Point2, 3>>& cells) {
  if (marksActor_) renderer()->RemoveActor(marksActor_);
  marksActor_ = nullptr;
  markedCells_ = cells.size();
  if (!cells.empty()) {
    std::vector<std::vector<Point2>> outlines;
    for (const std::array<Point2, 3>& c : cells) outlines.push_back({c[0], c[1], c[2]});
    marksActor_ = actorFor(polylines(outlines, true));
    const double red[3] = {0.9, 0.15, 0.1};
    makeFlat(marksActor_, red);
    marksActor_->GetProperty()->SetLineWidth(3);
    marksActor_->SetPosition(0.0, 0.0, kMarksLift * frame_.scale);
    renderer()->AddActor(marksActor_);
  }
  requestRender();
}

void MeshView::highlightCurve(int k, int point) {
  if (k == highlighted_ && k < 0 && !highlightActor_) return;  // nothing changes: no costly re-render
  if (highlightActor_) renderer()->RemoveActor(highlightActor_);
  highlightActor_ = nullptr;
  highlighted_ = k >= 0 && k < int(curves_.size()) ? k : -1;
  if (highlighted_ >= 0) {
    const std::vector<Point2>& curve = curves_[std::size_t(k)];
    vtkSmartPointer<vtkPolyData> data = polylines(std::span(&curve, 1), true);
    if (point >= 0 && point < int(curve.size())) {
      // curvesToPolyData numbers the curve's points in order: mark the one named.
      vtkNew<vtkCellArray> marker;
      const vtkIdType id = point;
      marker->InsertNextCell(1, &id);
      data->SetVerts(marker);
    }
    highlightActor_ = actorFor(data);
    const double red[3] = {0.95, 0.1, 0.1};
    makeFlat(highlightActor_, red);
    highlightActor_->GetProperty()->SetLineWidth(4);
    highlightActor_->GetProperty()->SetPointSize(12);
    highlightActor_->GetProperty()->RenderPointsAsSpheresOn();
    highlightActor_->SetPosition(0.0, 0.0, kHighlightLift * frame_.scale);
    renderer()->AddActor(highlightActor_);
  }
  requestRender();
}

void MeshView::setColourBy(const ColourBy& choice) {
  colourBy_ = choice;
  if (snapshot_.mesh && (scenePending_ || buildsInBackground())) {
    requestScene();  // the field, its array, the contours and the level of detail's copy, on the worker
  } else if (!snapshot_.mesh) {
    showFieldPicture();
  } else {
    applyField();
    applyContours();
  }
  requestRender();
}

void MeshView::setColouring(std::optional<CellMeasure> measure) {
  setColourBy(measure ? ColourBy::byQuality(*measure) : ColourBy::uniform());
}

void MeshView::setContours(bool on, int levels) {
  contoursOn_ = on;
  contourLevels_ = std::max(1, levels);
  if (snapshot_.mesh && (scenePending_ || buildsInBackground()))
    requestScene();
  else if (!snapshot_.mesh)
    showFieldPicture();  // its contour lines are built with it
  else
    applyContours();
  requestRender();
}

void MeshView::showFieldPicture() {
  if (pictureActor_) renderer()->RemoveActor(pictureActor_);
  pictureActor_ = nullptr;
  pictureData_ = nullptr;
  pictureMapper_ = nullptr;
  field_.reset();
  applyFieldColours();
  installContours({});
  if (colourBy_.kind != ColourBy::Kind::Size || !colourBy_.sizeField || inputCurves_.empty()) return;
  // Built on the worker (its contour lines take a quarter of a second): it reads only the field and the
  // curves it is given; the picture shown until then is the curves alone.
  const quint64 generation = ++sceneGeneration_;
  if (gate_) gate_->cancel();
  gate_.reset();
  scenePending_ = true;
  const bool contours = contoursOn_;
  const int levels = contourLevels_;
  sceneTask_->run([this, field = colourBy_.sizeField, curves = inputCurves_, contours, levels,
                   generation](const std::atomic<bool>& stop) -> std::function<void()> {
    auto picture = std::make_shared<SizeFieldPicture>(sizeFieldPicture(*field, curves));
    auto lines = std::make_shared<SceneContours>();
    if (stop) return {};
    if (contours && picture->data) {
      const double* b = picture->data->GetBounds();
      const double size = std::max({b[1] - b[0], b[3] - b[2], 1e-30});
      *lines =
          contourScene(picture->data->GetPoints(), picture->data->GetPolys(), picture->field, levels, size);
    }
    return [this, picture, lines, generation] {
      if (generation != sceneGeneration_) return;  // a newer request was made meanwhile
      installPicture(std::move(*picture), std::move(*lines));
    };
  });
}

void MeshView::installPicture(SizeFieldPicture picture, SceneContours contours) {
  scenePending_ = false;
  if (picture.data) {
    pictureData_ = picture.data;
    pictureActor_ = actorFor(pictureData_, &pictureMapper_);
    makeFlat(pictureActor_, kMeshColour);
    renderer()->AddActor(pictureActor_);
    field_ = std::move(picture.field);
  }
  applyFieldColours();
  installContours(std::move(contours));
  if (fitPending_) {
    fitPending_ = false;
    fitToView();
  }
  requestRender();
  emit sceneReady();
}

vtkPolyData* MeshView::colouredData() const { return meshData_ ? meshData_.Get() : pictureData_.Get(); }

void MeshView::applyField() {
  if (!snapshot_.mesh) {
    showFieldPicture();
    return;
  }
  field_ = evaluateField(snapshot_, colourBy_);
  if (meshData_) attachField(meshData_, field_, slots_);
  applyFieldColours();
}

void MeshView::applyFieldColours() {
  vtkPolyDataMapper* mapper = meshMapper_ ? meshMapper_.Get() : pictureMapper_.Get();
  if (!mapper || !field_) {
    if (mapper) mapper->ScalarVisibilityOff();
    legend_->hide();
    showMarkerLegend();
    return;
  }
  const MeshField& f = *field_;
  if (f.location == MeshField::Location::Cell) {
    mapper->SetScalarModeToUseCellFieldData();
  } else {
    mapper->SetScalarModeToUsePointFieldData();
    // Colours interpolated across each cell from its corners' values (not the corners' colours).
    mapper->InterpolateScalarsBeforeMappingOn();
  }
  double range[2] = {f.colourMin, f.colourMax};
  if (f.categorical) {
    // The field's own colour per label, or distinct ones spread round the hue circle.
    const int labels =
        f.categoryColours.empty() ? std::max(1, int(std::lround(f.max)) + 1) : int(f.categoryColours.size());
    lookupTable_->SetNumberOfTableValues(labels);
    std::vector<ColourLegend::Entry> entries;
    for (int k = 0; k < labels; ++k) {
      double rgb[3];
      if (f.categoryColours.empty())
        vtkMath::HSVToRGB(std::fmod(k * 0.618033988749895, 1.0), 0.65, 0.95, rgb, rgb + 1, rgb + 2);
      else
        std::copy_n(f.categoryColours[std::size_t(k)].begin(), 3, rgb);
      lookupTable_->SetTableValue(k, rgb[0], rgb[1], rgb[2], 1.0);
      entries.push_back({QString::number(k), {rgb[0], rgb[1], rgb[2]}});
    }
    legend_->showCategories(colourBarTitle(), std::move(entries));
    range[0] = -0.5;
    range[1] = labels - 0.5;
  } else {
    lookupTable_->SetNumberOfTableValues(256);
    lookupTable_->SetHueRange(0.667, 0.0);  // blue (low) to red (high)
    lookupTable_->SetRange(range);
    lookupTable_->ForceBuild();
  }
  lookupTable_->SetRange(range);
  mapper->SelectColorArray(f.name.c_str());
  mapper->SetLookupTable(lookupTable_);
  mapper->SetScalarRange(range);
  mapper->UseLookupTableScalarRangeOff();
  mapper->ScalarVisibilityOn();
  if (!f.categorical) legend_->showRamp(colourBarTitle(), lookupTable_, range[0], range[1]);
  layoutLegend();
}

void MeshView::layoutLegend() {
  const int* size = renderWindow()->GetSize();
  legend_->layout(size[0], size[1], renderWindow()->GetDPI());
}

QString MeshView::colourBarTitle() const {
  if (!field_) return {};
  if (field_->categorical) return field_->title;  // the swatches say the rest
  QString title = QStringLiteral("%1\n%2 .. %3")
                      .arg(field_->title)
                      .arg(field_->min, 0, 'g', 4)
                      .arg(field_->max, 0, 'g', 4);
  // The colours stop short of the values (aspect ratios are clipped): say where.
  if (!field_->categorical && field_->max > field_->colourMax)
    title += QStringLiteral("\ntop colour: \u2265 %1").arg(field_->colourMax, 0, 'g', 4);
  return title;
}

QString MeshView::colourArrayName() const {
  vtkPolyDataMapper* mapper = meshMapper_ ? meshMapper_.Get() : pictureMapper_.Get();
  if (!mapper || !mapper->GetScalarVisibility()) return {};
  return QString::fromUtf8(mapper->GetArrayName());
}

void MeshView::applyContours() {
  SceneContours contours;
  vtkPolyData* under = colouredData();
  if (contoursOn_ && under)
    // Before meshing, the picture's field is h itself.
    if (const std::optional<MeshField> scalar = meshData_ ? contourFieldFor(snapshot_, colourBy_) : field_) {
      const double* b = under->GetBounds();
      const double size = std::max({b[1] - b[0], b[3] - b[2], 1e-30});
      contours = contourScene(under->GetPoints(), under->GetPolys(), *scalar, contourLevels_, size);
    }
  installContours(std::move(contours));
}

void MeshView::installContours(SceneContours contours) {
  for (vtkActor* a : {contourActor_.Get(), dashedContourActor_.Get()})
    if (a) renderer()->RemoveActor(a);
  contourActor_ = dashedContourActor_ = nullptr;
  contourSegments_ = contours.solidSegments;
  dashedContourSegments_ = contours.dashedSegments;
  solidLevels_ = std::move(contours.solidLevels);
  dashedLevels_ = std::move(contours.dashedLevels);
  vtkPolyData* under = colouredData();
  if (!under) return;
  const auto draw = [&](vtkPolyData* lines) {
    if (!lines) return vtkSmartPointer<vtkActor>();
    const double* b = under->GetBounds();
    const double size = std::max({b[1] - b[0], b[3] - b[2], 1e-30});
    vtkSmartPointer<vtkActor> actor = actorFor(lines);
    makeFlat(actor, kContourColour);
    actor->GetProperty()->SetLineWidth(1.5);
    // Over the cells and their edges: lift the lines a little towards the camera (which looks down -z).
    actor->SetPosition(0.0, 0.0, 1e-3 * size);
    renderer()->AddActor(actor);
    return actor;
  };
  contourActor_ = draw(contours.solid);
  dashedContourActor_ = draw(contours.dashed);
}

long long MeshView::contourDashCount() const {
  if (!dashedContourActor_) return 0;
  return vtkPolyData::SafeDownCast(dashedContourActor_->GetMapper()->GetInput())->GetNumberOfLines();
}

void MeshView::fitToView() {
  if (scenePending_) {
    fitPending_ = true;  // to the new scene's bounds, when it is installed
    return;
  }
  vtkCamera* camera = renderer()->GetActiveCamera();
  if (bounds_.empty()) {
    renderer()->ResetCamera();
  } else {
    const auto lo = frame_.toRender({bounds_.xmin, bounds_.ymin});
    const auto hi = frame_.toRender({bounds_.xmax, bounds_.ymax});
    const double cx = 0.5 * (lo[0] + hi[0]), cy = 0.5 * (lo[1] + hi[1]);
    const int* size = renderWindow()->GetSize();
    // The legend's width at the right is left free: the content is fitted into the rest, centred there.
    layoutLegend();
    const double free = std::max(0.25 * size[0], size[0] - legend_->reservedWidth());
    const double aspect = free > 0 && size[1] > 0 ? free / double(size[1]) : 1.0;
    double scale = 1.05 * std::max(0.5 * (hi[1] - lo[1]), 0.5 * (hi[0] - lo[0]) / aspect);
    if (!(scale > 0.0)) scale = 1.0;
    const double shift = size[1] > 0 ? 0.5 * (size[0] - free) * 2.0 * scale / size[1] : 0.0;
    camera->SetFocalPoint(cx + shift, cy, 0.0);
    camera->SetPosition(cx + shift, cy, 10.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetParallelScale(scale);
  }
  cameraChanged();
}

void MeshView::zoomToBox(const Point2& a, const Point2& b) {
  const auto p = frame_.toRender(a), q = frame_.toRender(b);
  const double w = std::abs(q[0] - p[0]), h = std::abs(q[1] - p[1]);
  if (!(w > 0.0) && !(h > 0.0)) return;
  const int* size = renderWindow()->GetSize();
  const double aspect = size[0] > 0 && size[1] > 0 ? double(size[0]) / double(size[1]) : 1.0;
  vtkCamera* camera = renderer()->GetActiveCamera();
  double position[3];
  camera->GetPosition(position);
  const double cx = 0.5 * (p[0] + q[0]), cy = 0.5 * (p[1] + q[1]);
  camera->SetFocalPoint(cx, cy, 0.0);
  camera->SetPosition(cx, cy, position[2]);
  camera->SetParallelScale(std::max(0.5 * h, 0.5 * w / aspect));
  cameraChanged();
}

void MeshView::armBoxZoom(bool on) {
  if (on == boxZoomArmed_) return;
  boxZoomArmed_ = on;
  setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
  emit boxZoomArmedChanged(on);
}

double MeshView::worldPerDevicePixel() const {
  const int* size = renderWindow()->GetSize();
  const double height = size[1] > 0 ? size[1] : 1;
  return 2.0 * renderer()->GetActiveCamera()->GetParallelScale() / height;
}

Point2 MeshView::renderAt(const QPointF& widgetPos) const {
  const QPointF d = toVtkDisplay(widgetPos);
  const int* size = renderWindow()->GetSize();
  double focal[3];
  renderer()->GetActiveCamera()->GetFocalPoint(focal);
  const double wpp = worldPerDevicePixel();
  return {focal[0] + (d.x() - 0.5 * size[0]) * wpp, focal[1] + (d.y() - 0.5 * size[1]) * wpp};
}

Point2 MeshView::worldAt(const QPointF& widgetPos) const {
  const Point2 r = renderAt(widgetPos);
  return frame_.toModel(r.x, r.y);
}

void MeshView::mousePressEvent(QMouseEvent* event) {
  pressPos_ = lastPos_ = event->pos();
  // Shift-drag (or an armed box zoom) zooms whatever the tool; a plain press goes to the tool, and one it
  // declines pans and picks.
  if (event->button() == Qt::LeftButton && (boxZoomArmed_ || event->modifiers() & Qt::ShiftModifier)) {
    boxing_ = true;
    band_->setGeometry(QRect(pressPos_, QSize()));
    band_->show();
  } else if (tool_ && event->button() == Qt::LeftButton &&
             (tool_->setModifiers(event->modifiers()), tool_->press(worldAt(event->position())))) {
    toolDragging_ = true;
  } else {
    dragging_ = true;
  }
  event->accept();
}

void MeshView::mouseMoveEvent(QMouseEvent* event) {
  const Point2 at = worldAt(event->position());
  emit cursorMoved(at.x, at.y);
  if (boxing_) {
    band_->setGeometry(QRect(pressPos_, event->pos()).normalized());
    return;
  }
  if (toolDragging_ && tool_) {
    tool_->setModifiers(event->modifiers());
    tool_->drag(at);
    return;
  }
  if (!dragging_) return;
  // Pan: move camera and focal point together by the world distance the cursor moved.
  const double wpp = worldPerDevicePixel() * devicePixelRatioForVtk();
  const QPoint delta = event->pos() - lastPos_;
  lastPos_ = event->pos();
  vtkCamera* camera = renderer()->GetActiveCamera();
  double focal[3], position[3];
  camera->GetFocalPoint(focal);
  camera->GetPosition(position);
  const double dx = -delta.x() * wpp, dy = delta.y() * wpp;
  camera->SetFocalPoint(focal[0] + dx, focal[1] + dy, focal[2]);
  camera->SetPosition(position[0] + dx, position[1] + dy, position[2]);
  moving_ = true;
  cameraChanged();
}

void MeshView::mouseReleaseEvent(QMouseEvent* event) {
  if (boxing_) {
    boxing_ = false;
    band_->hide();
    const QRect box = QRect(pressPos_, event->pos()).normalized();
    if (box.width() > 3 && box.height() > 3) zoomToBox(worldAt(box.topLeft()), worldAt(box.bottomRight()));
    armBoxZoom(false);
    return;
  }
  if (toolDragging_) {
    toolDragging_ = false;
    if (tool_) {
      tool_->setModifiers(event->modifiers());
      tool_->release(worldAt(event->position()));
    }
    return;
  }
  dragging_ = false;
  endMove();
  if ((event->pos() - pressPos_).manhattanLength() <= 3) {
    const Point2 at = worldAt(event->position());
    const Probe p = probe(at);
    picked_ = p.inCell ? std::optional<TriangleId>(p.slot) : std::nullopt;
    showPick();
    emit picked(describe(at));
    emit pickedAt(at);
  }
}

void MeshView::wheelEvent(QWheelEvent* event) {
  // Zoom about the cursor: the world point under it stays under it.
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0.0) return;
  const Point2 anchor = renderAt(event->position());
  vtkCamera* camera = renderer()->GetActiveCamera();
  const double factor = std::pow(1.15, -steps);
  double focal[3], position[3];
  camera->GetFocalPoint(focal);
  camera->GetPosition(position);
  const double fx = anchor.x + (focal[0] - anchor.x) * factor, fy = anchor.y + (focal[1] - anchor.y) * factor;
  camera->SetParallelScale(camera->GetParallelScale() * factor);
  camera->SetFocalPoint(fx, fy, focal[2]);
  camera->SetPosition(fx, fy, position[2]);
  moving_ = true;
  lodIdle_->start();
  cameraChanged();
  event->accept();
}

void MeshView::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_F) {
    fitToView();
    return;
  }
  if (event->key() == Qt::Key_Escape && (boxing_ || boxZoomArmed_)) {
    boxing_ = false;
    band_->hide();
    armBoxZoom(false);
    return;
  }
  if (event->key() == Qt::Key_Escape && tool_ && toolDragging_) {
    toolDragging_ = false;
    tool_->cancel();
    return;
  }
  VtkRenderWidget::keyPressEvent(event);
}

bool MeshView::event(QEvent* event) {
  // Esc is the window's Cancel shortcut (the running job); while a box zoom or a tool's drag is in
  // progress here it drops that instead (keyPressEvent).
  if (event->type() == QEvent::ShortcutOverride && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape &&
      (boxing_ || boxZoomArmed_ || toolDragging_)) {
    event->accept();
    return true;
  }
  return VtkRenderWidget::event(event);
}

MeshView::Probe MeshView::probe(const Point2& at) const {
  Probe probe;
  if (!snapshot_.mesh) return probe;
  const Mesh& m = *snapshot_.mesh;
  // The cell under the point, located by the engine's walk (the lowest slot on a shared edge or vertex).
  const TriangleId t = cellContaining(m, at);
  if (t == kNoId) return probe;
  const Triangle& T = m.triangle(t);
  const Point2 &a = m.point(T.v[0]), &b = m.point(T.v[1]), &c = m.point(T.v[2]);
  probe.inCell = true;
  probe.cellIndex = cellNumber(m, t);
  probe.slot = t;
  probe.corners = {T.v[0], T.v[1], T.v[2]};
  probe.weights = barycentric(a, b, c, at);
  double best = std::numeric_limits<double>::infinity();
  for (VertexId v : T.v) {
    const double d = std::hypot(m.point(v).x - at.x, m.point(v).y - at.y);
    if (d < best) {
      best = d;
      probe.nearest = v;
    }
  }
  const auto mix = [&](auto value) {
    return probe.weights[0] * value(T.v[0]) + probe.weights[1] * value(T.v[1]) +
           probe.weights[2] * value(T.v[2]);
  };
  if (snapshot_.solution && snapshot_.solution->values.size() == m.vertexCount()) {
    const std::vector<Conserved>& U = snapshot_.solution->values;
    probe.u = Conserved{mix([&](VertexId v) { return U[v].rho; }), mix([&](VertexId v) { return U[v].rhoU; }),
                        mix([&](VertexId v) { return U[v].rhoV; }), mix([&](VertexId v) { return U[v].E; })};
  }
  // (The field shown is of an older mesh while a newer scene is being built.)
  if (scenePending_) return probe;
  if (field_ && field_->location == MeshField::Location::Cell && t < field_->values.size())
    probe.fieldValue = field_->values[t];
  else if (field_ && field_->location == MeshField::Location::Point &&
           field_->values.size() == m.vertexCount())
    probe.fieldValue = mix([&](VertexId v) { return field_->values[v]; });
  return probe;
}

QString MeshView::describe(const Point2& at) const {
  if (!snapshot_.mesh) return {};
  const Probe p = probe(at);
  if (!p.inCell)
    return QStringLiteral("(%1, %2): outside the mesh").arg(at.x, 0, 'g', 8).arg(at.y, 0, 'g', 8);
  const Mesh& m = *snapshot_.mesh;
  const Point2 &a = m.point(p.corners[0]), &b = m.point(p.corners[1]), &c = m.point(p.corners[2]);
  const std::vector<std::size_t> ids = gridVertexIds(snapshot_);  // as the Properties panel numbers them
  QString text = QStringLiteral(
                     "Cell %1: vertices %2 %3 %4, min angle %5°, max angle %6°, aspect ratio %7 | "
                     "nearest vertex %8 at (%9, %10)")
                     .arg(p.cellIndex + 1)
                     .arg(ids[p.corners[0]])
                     .arg(ids[p.corners[1]])
                     .arg(ids[p.corners[2]])
                     .arg(minAngleDegrees(a, b, c), 0, 'f', 2)
                     .arg(maxAngleDegrees(a, b, c), 0, 'f', 2)
                     .arg(aspectRatio(a, b, c), 0, 'g', 6)
                     .arg(ids[p.nearest])
                     .arg(m.point(p.nearest).x, 0, 'g', 10)
                     .arg(m.point(p.nearest).y, 0, 'g', 10);
  if (p.u) {
    const double gamma = snapshot_.solution->gamma;
    text += QStringLiteral(" | at (%1, %2): rho %3, u %4, v %5, p %6, Mach %7, s %8, H %9")
                .arg(at.x, 0, 'g', 6)
                .arg(at.y, 0, 'g', 6)
                .arg(p.u->rho, 0, 'g', 6)
                .arg(p.u->rhoU / p.u->rho, 0, 'g', 6)
                .arg(p.u->rhoV / p.u->rho, 0, 'g', 6)
                .arg(pressure(*p.u, gamma), 0, 'g', 6)
                .arg(machNumber(*p.u, gamma), 0, 'g', 6)
                .arg(entropy(*p.u, gamma), 0, 'g', 6)
                .arg(stagnationEnthalpy(*p.u, gamma), 0, 'g', 6);
  }
  if (p.fieldValue && field_ && field_->location == MeshField::Location::Cell)
    text += QStringLiteral(" | %1 %2").arg(field_->title).arg(*p.fieldValue, 0, 'g', 6);
  return text;
}

}  // namespace harley::ui
