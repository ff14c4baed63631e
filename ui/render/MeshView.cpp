#include "render/MeshView.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLookupTable.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/Predicates.h"
#include "render/ContourLines.h"
#include "solution/FlowState.h"
#include "tools/EditTool.h"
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

}  // namespace

MeshView::MeshView(QWidget* parent) : VtkRenderWidget(parent) {
  renderer()->GetActiveCamera()->ParallelProjectionOn();
  lookupTable_ = vtkSmartPointer<vtkLookupTable>::New();
  lookupTable_->SetHueRange(0.667, 0.0);  // blue (low) to red (high)
  lookupTable_->Build();
  scalarBar_ = vtkSmartPointer<vtkScalarBarActor>::New();
  scalarBar_->SetLookupTable(lookupTable_);
  scalarBar_->SetNumberOfLabels(5);
  scalarBar_->SetWidth(0.08);
  scalarBar_->SetHeight(0.6);
  scalarBar_->SetPosition(0.87, 0.2);
  scalarBar_->SetLabelFormat("%.4g");
  scalarBar_->UnconstrainedFontSizeOn();
  scalarBar_->GetTitleTextProperty()->SetFontSize(14);
  scalarBar_->GetLabelTextProperty()->SetFontSize(12);
  scalarBar_->VisibilityOff();
  renderer()->AddActor2D(scalarBar_);
  lookupTable_->SetNanColor(0.82, 0.82, 0.82, 1.0);  // where a field is not defined (a Fiedler vector's)
  setMouseTracking(false);
}

MeshView::~MeshView() = default;

void MeshView::showDocument(const Document& document) {
  for (vtkActor* a :
       {meshActor_.Get(), pointsActor_.Get(), curvesActor_.Get(), highlightActor_.Get(), contourActor_.Get()})
    if (a) renderer()->RemoveActor(a);
  if (dashedContourActor_) renderer()->RemoveActor(dashedContourActor_);
  meshActor_ = pointsActor_ = curvesActor_ = highlightActor_ = contourActor_ = dashedContourActor_ = nullptr;
  meshMapper_ = nullptr;
  meshData_ = nullptr;
  snapshot_ = document.mesh();

  if (snapshot_.mesh) {
    buildMeshActor();
  } else if (!document.input().interior.empty()) {
    pointsActor_ = actorFor(vtkio::pointsToPolyData(document.input().interior));
    const double yellow[3] = {1.0, 0.85, 0.2};
    makeFlat(pointsActor_, yellow);
    pointsActor_->GetProperty()->SetPointSize(4);
    renderer()->AddActor(pointsActor_);
  }
  curves_.clear();
  for (const InputCurve& c : document.input().curves) curves_.push_back(c.points);
  highlighted_ = -1;
  if (!curves_.empty()) {
    curvesActor_ = actorFor(vtkio::curvesToPolyData(curves_));
    const double orange[3] = {1.0, 0.55, 0.1};
    makeFlat(curvesActor_, orange);
    curvesActor_->GetProperty()->SetLineWidth(2);
    renderer()->AddActor(curvesActor_);
  }
  applyField();
  applyContours();
  renderer()->ResetCameraClippingRange();
  requestRender();
}

void MeshView::buildMeshActor() {
  // The field's own array only: the quality measures are computed when one is shown.
  meshData_ = vtkio::meshToPolyData(*snapshot_.mesh, false);
  incremental_.reset(*snapshot_.mesh);
  meshActor_ = actorFor(meshData_, &meshMapper_);
  makeFlat(meshActor_, kMeshColour);
  meshActor_->GetProperty()->EdgeVisibilityOn();
  meshActor_->GetProperty()->SetEdgeColor(0.10, 0.12, 0.22);
  renderer()->AddActor(meshActor_);
}

void MeshView::applyEdit(const MeshSnapshot& snapshot, const EditChanges& changes) {
  snapshot_ = snapshot;
  if (!snapshot_.mesh) return;
  if (meshData_ && incremental_.apply(meshData_, *snapshot_.mesh, changes)) {
    ++incrementalUpdates_;
  } else {
    ++rebuildUpdates_;
    if (meshActor_) renderer()->RemoveActor(meshActor_);
    buildMeshActor();
  }
  applyField();
  applyContours();
  renderer()->ResetCameraClippingRange();
  requestRender();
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
    // Over the cells and their edges, as the contours.
    double scale = renderer()->GetActiveCamera()->GetParallelScale();
    overlayActor_->SetPosition(0.0, 0.0, 2e-3 * std::max(scale, 1e-30));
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
  const double dx = (world.x - focal[0]) / wpp + 0.5 * size[0];
  const double dy = (world.y - focal[1]) / wpp + 0.5 * size[1];
  // VTK display (device pixels, origin bottom-left) back to widget (logical) pixels: toVtkDisplay inverted.
  const double ratio = devicePixelRatioF();
  const double deviceHeight = (this->size() * ratio).height();
  return {dx / ratio, (deviceHeight - 1.0 - dy) / ratio};
}

void MeshView::highlightCurve(int k, int point) {
  if (k == highlighted_ && k < 0 && !highlightActor_) return;  // nothing changes: no costly re-render
  if (highlightActor_) renderer()->RemoveActor(highlightActor_);
  highlightActor_ = nullptr;
  highlighted_ = k >= 0 && k < int(curves_.size()) ? k : -1;
  if (highlighted_ >= 0) {
    const std::vector<Point2>& curve = curves_[std::size_t(k)];
    vtkSmartPointer<vtkPolyData> data = vtkio::curvesToPolyData(std::span(&curve, 1));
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
    renderer()->AddActor(highlightActor_);
  }
  requestRender();
}

void MeshView::setColourBy(const ColourBy& choice) {
  colourBy_ = choice;
  applyField();
  applyContours();
  requestRender();
}

void MeshView::setColouring(std::optional<CellMeasure> measure) {
  setColourBy(measure ? ColourBy::byQuality(*measure) : ColourBy::uniform());
}

void MeshView::setContours(bool on, int levels) {
  contoursOn_ = on;
  contourLevels_ = std::max(1, levels);
  applyContours();
  requestRender();
}

void MeshView::applyField() {
  field_ = evaluateField(snapshot_, colourBy_);
  if (!meshMapper_ || !field_) {
    if (meshMapper_) meshMapper_->ScalarVisibilityOff();
    scalarBar_->VisibilityOff();
    return;
  }
  const MeshField& f = *field_;
  // Only the field shown is kept on the mesh's data set.
  meshData_->GetCellData()->Initialize();
  meshData_->GetPointData()->Initialize();
  const bool perCell = f.location == MeshField::Location::Cell;
  vtkSmartPointer<vtkDoubleArray> array =
      perCell ? vtkio::cellArrayFromSlots(*snapshot_.mesh, f.values, f.name.c_str())
              : vtkio::scalarArray(f.values, f.name.c_str());
  if (perCell) {
    meshData_->GetCellData()->AddArray(array);
    meshMapper_->SetScalarModeToUseCellFieldData();
  } else {
    meshData_->GetPointData()->AddArray(array);
    meshMapper_->SetScalarModeToUsePointFieldData();
    // Colours interpolated across each cell from its corners' values (not the corners' colours).
    meshMapper_->InterpolateScalarsBeforeMappingOn();
  }
  double range[2] = {f.colourMin, f.colourMax};
  if (f.categorical) {
    // The field's own colour per label, or distinct ones spread round the hue circle.
    const int labels =
        f.categoryColours.empty() ? std::max(1, int(std::lround(f.max)) + 1) : int(f.categoryColours.size());
    lookupTable_->SetNumberOfTableValues(labels);
    for (int k = 0; k < labels; ++k) {
      double rgb[3];
      if (f.categoryColours.empty())
        vtkMath::HSVToRGB(std::fmod(k * 0.618033988749895, 1.0), 0.65, 0.95, rgb, rgb + 1, rgb + 2);
      else
        std::copy_n(f.categoryColours[std::size_t(k)].begin(), 3, rgb);
      lookupTable_->SetTableValue(k, rgb[0], rgb[1], rgb[2], 1.0);
    }
    range[0] = -0.5;
    range[1] = labels - 0.5;
  } else {
    lookupTable_->SetNumberOfTableValues(256);
    lookupTable_->SetHueRange(0.667, 0.0);  // blue (low) to red (high)
    lookupTable_->SetRange(range);
    lookupTable_->ForceBuild();
  }
  lookupTable_->SetRange(range);
  meshMapper_->SelectColorArray(f.name.c_str());
  meshMapper_->SetLookupTable(lookupTable_);
  meshMapper_->SetScalarRange(range);
  meshMapper_->UseLookupTableScalarRangeOff();
  meshMapper_->ScalarVisibilityOn();
  scalarBar_->SetTitle(colourBarTitle().toUtf8().constData());
  scalarBar_->VisibilityOn();
}

QString MeshView::colourBarTitle() const {
  if (!field_) return {};
  return QStringLiteral("%1\n%2 .. %3")
      .arg(field_->title)
      .arg(field_->min, 0, 'g', 4)
      .arg(field_->max, 0, 'g', 4);
}

QString MeshView::colourArrayName() const {
  if (!meshMapper_ || !meshMapper_->GetScalarVisibility()) return {};
  return QString::fromUtf8(meshMapper_->GetArrayName());
}

void MeshView::applyContours() {
  for (vtkActor* a : {contourActor_.Get(), dashedContourActor_.Get()})
    if (a) renderer()->RemoveActor(a);
  contourActor_ = dashedContourActor_ = nullptr;
  contourSegments_ = dashedContourSegments_ = 0;
  solidLevels_.clear();
  dashedLevels_.clear();
  if (!contoursOn_ || !meshData_) return;
  const std::optional<MeshField> scalar = contourFieldFor(snapshot_, colourBy_);
  if (!scalar) return;
  for (const double level : ui::contourLevels(scalar->min, scalar->max, contourLevels_))
    (scalar->dashBelow && level < *scalar->dashBelow ? dashedLevels_ : solidLevels_).push_back(level);
  const double* b = meshData_->GetBounds();
  const double size = std::max({b[1] - b[0], b[3] - b[2], 1e-30});
  // The mesh's points and cells cut at each level; the dashed levels' lines cut into dashes.
  const auto draw = [&](const std::vector<double>& levels, bool dashed, long long& segments) {
    if (levels.empty()) return vtkSmartPointer<vtkActor>();
    vtkSmartPointer<vtkPolyData> lines =
        contourLines(meshData_->GetPoints(), meshData_->GetPolys(), scalar->values, levels);
    segments = lines->GetNumberOfPoints() > 0
                   ? lines->GetLines()->GetNumberOfConnectivityIds() - lines->GetLines()->GetNumberOfCells()
                   : 0;
    if (dashed) lines = dashedLines(lines, 0.012 * size, 0.008 * size);
    vtkSmartPointer<vtkActor> actor = actorFor(lines);
    makeFlat(actor, kContourColour);
    actor->GetProperty()->SetLineWidth(1.5);
    // Over the cells and their edges: lift the lines a little towards the camera (which looks down -z).
    actor->SetPosition(0.0, 0.0, 1e-3 * size);
    renderer()->AddActor(actor);
    return actor;
  };
  contourActor_ = draw(solidLevels_, false, contourSegments_);
  dashedContourActor_ = draw(dashedLevels_, true, dashedContourSegments_);
}

long long MeshView::contourDashCount() const {
  if (!dashedContourActor_) return 0;
  return vtkPolyData::SafeDownCast(dashedContourActor_->GetMapper()->GetInput())->GetNumberOfLines();
}

void MeshView::fitToView() {
  renderer()->ResetCamera();
  renderer()->ResetCameraClippingRange();
  requestRender();
}

double MeshView::worldPerDevicePixel() const {
  const int* size = renderWindow()->GetSize();
  const double height = size[1] > 0 ? size[1] : 1;
  return 2.0 * renderer()->GetActiveCamera()->GetParallelScale() / height;
}

Point2 MeshView::worldAt(const QPointF& widgetPos) const {
  const QPointF d = toVtkDisplay(widgetPos);
  const int* size = renderWindow()->GetSize();
  double focal[3];
  renderer()->GetActiveCamera()->GetFocalPoint(focal);
  const double wpp = worldPerDevicePixel();
  return {focal[0] + (d.x() - 0.5 * size[0]) * wpp, focal[1] + (d.y() - 0.5 * size[1]) * wpp};
}

void MeshView::mousePressEvent(QMouseEvent* event) {
  if (tool_ && event->button() == Qt::LeftButton && tool_->press(worldAt(event->position()))) {
    toolDragging_ = true;
    event->accept();
    return;
  }
  pressPos_ = lastPos_ = event->pos();
  dragging_ = true;
  event->accept();
}

void MeshView::mouseMoveEvent(QMouseEvent* event) {
  if (toolDragging_ && tool_) {
    tool_->drag(worldAt(event->position()));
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
  requestRender();
}

void MeshView::mouseReleaseEvent(QMouseEvent* event) {
  if (toolDragging_) {
    toolDragging_ = false;
    if (tool_) tool_->release(worldAt(event->position()));
    return;
  }
  dragging_ = false;
  if ((event->pos() - pressPos_).manhattanLength() <= 3) {
    const Point2 at = worldAt(event->position());
    emit picked(describe(at));
    emit pickedAt(at);
  }
}

void MeshView::wheelEvent(QWheelEvent* event) {
  // Zoom about the cursor: the world point under it stays under it.
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0.0) return;
  const Point2 anchor = worldAt(event->position());
  vtkCamera* camera = renderer()->GetActiveCamera();
  const double factor = std::pow(1.15, -steps);
  double focal[3], position[3];
  camera->GetFocalPoint(focal);
  camera->GetPosition(position);
  const double fx = anchor.x + (focal[0] - anchor.x) * factor, fy = anchor.y + (focal[1] - anchor.y) * factor;
  camera->SetParallelScale(camera->GetParallelScale() * factor);
  camera->SetFocalPoint(fx, fy, focal[2]);
  camera->SetPosition(fx, fy, position[2]);
  requestRender();
  event->accept();
}

void MeshView::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_F) {
    fitToView();
    return;
  }
  if (event->key() == Qt::Key_Escape && tool_ && toolDragging_) {
    toolDragging_ = false;
    tool_->cancel();
    return;
  }
  VtkRenderWidget::keyPressEvent(event);
}

MeshView::Probe MeshView::probe(const Point2& at) const {
  Probe probe;
  if (!snapshot_.mesh) return probe;
  const Mesh& m = *snapshot_.mesh;
  // A click is rare and a linear scan of the cells is exact and simple; it takes milliseconds even on
  // a million cells.
  std::size_t cellIndex = 0;
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    const Triangle& T = m.triangle(t);
    const Point2 &a = m.point(T.v[0]), &b = m.point(T.v[1]), &c = m.point(T.v[2]);
    if (orient2d(a, b, at) >= 0 && orient2d(b, c, at) >= 0 && orient2d(c, a, at) >= 0) {
      probe.inCell = true;
      probe.cellIndex = cellIndex;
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
        probe.u =
            Conserved{mix([&](VertexId v) { return U[v].rho; }), mix([&](VertexId v) { return U[v].rhoU; }),
                      mix([&](VertexId v) { return U[v].rhoV; }), mix([&](VertexId v) { return U[v].E; })};
      }
      if (field_ && field_->location == MeshField::Location::Cell && t < field_->values.size())
        probe.fieldValue = field_->values[t];
      else if (field_ && field_->location == MeshField::Location::Point)
        probe.fieldValue = mix([&](VertexId v) { return field_->values[v]; });
      return probe;
    }
    ++cellIndex;
  }
  return probe;
}

QString MeshView::describe(const Point2& at) const {
  if (!snapshot_.mesh) return {};
  const Probe p = probe(at);
  if (!p.inCell)
    return QStringLiteral("(%1, %2): outside the mesh").arg(at.x, 0, 'g', 8).arg(at.y, 0, 'g', 8);
  const Mesh& m = *snapshot_.mesh;
  const Point2 &a = m.point(p.corners[0]), &b = m.point(p.corners[1]), &c = m.point(p.corners[2]);
  QString text = QStringLiteral(
                     "Cell %1: vertices %2 %3 %4, min angle %5°, max angle %6°, aspect ratio %7 | "
                     "nearest vertex %8 at (%9, %10)")
                     .arg(p.cellIndex + 1)
                     .arg(p.corners[0] + 1)
                     .arg(p.corners[1] + 1)
                     .arg(p.corners[2] + 1)
                     .arg(minAngleDegrees(a, b, c), 0, 'f', 2)
                     .arg(maxAngleDegrees(a, b, c), 0, 'f', 2)
                     .arg(aspectRatio(a, b, c), 0, 'g', 6)
                     .arg(p.nearest + 1)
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
