#include "render/MeshView.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLookupTable.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>
#include <cmath>
#include <limits>

#include "geometry/Predicates.h"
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

// The colour bar's title: short, since the bar is narrow.
const char* shortName(CellMeasure m) {
  switch (m) {
    case CellMeasure::MinAngle:
      return "Min angle";
    case CellMeasure::MaxAngle:
      return "Max angle";
    case CellMeasure::AspectRatio:
      return "Aspect ratio";
    case CellMeasure::Area:
      return "Area";
  }
  return "";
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
  setMouseTracking(false);
}

MeshView::~MeshView() = default;

void MeshView::showDocument(const Document& document) {
  for (vtkActor* a : {meshActor_.Get(), pointsActor_.Get(), curvesActor_.Get(), highlightActor_.Get()})
    if (a) renderer()->RemoveActor(a);
  meshActor_ = pointsActor_ = curvesActor_ = highlightActor_ = nullptr;
  meshMapper_ = nullptr;
  mesh_ = document.mesh().mesh;

  if (mesh_) {
    meshActor_ = actorFor(vtkio::meshToPolyData(*mesh_), &meshMapper_);
    makeFlat(meshActor_, kMeshColour);
    meshActor_->GetProperty()->EdgeVisibilityOn();
    meshActor_->GetProperty()->SetEdgeColor(0.10, 0.12, 0.22);
    renderer()->AddActor(meshActor_);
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
  applyColouring();
  fitToView();
}

void MeshView::highlightCurve(int k) {
  if (k == highlighted_ && (k >= 0) == bool(highlightActor_)) return;  // nothing changes: no costly re-render
  if (highlightActor_) renderer()->RemoveActor(highlightActor_);
  highlightActor_ = nullptr;
  highlighted_ = k >= 0 && k < int(curves_.size()) ? k : -1;
  if (highlighted_ >= 0) {
    highlightActor_ = actorFor(vtkio::curvesToPolyData(std::span(&curves_[std::size_t(k)], 1)));
    const double red[3] = {0.95, 0.1, 0.1};
    makeFlat(highlightActor_, red);
    highlightActor_->GetProperty()->SetLineWidth(4);
    renderer()->AddActor(highlightActor_);
  }
  requestRender();
}

void MeshView::setColouring(std::optional<CellMeasure> measure) {
  colouring_ = measure;
  applyColouring();
  requestRender();
}

void MeshView::applyColouring() {
  if (!meshMapper_ || !colouring_) {
    if (meshMapper_) meshMapper_->ScalarVisibilityOff();
    scalarBar_->VisibilityOff();
    return;
  }
  vtkPolyData* data = vtkPolyData::SafeDownCast(meshMapper_->GetInput());
  const char* name = vtkio::measureArrayName(*colouring_);
  double range[2] = {0.0, 1.0};
  if (vtkDataArray* array = data->GetCellData()->GetArray(name)) {
    array->GetRange(range);
    // Aspect ratios of slivers run to millions; clip the colour range at 10 so ordinary cells differ.
    if (*colouring_ == CellMeasure::AspectRatio) range[1] = std::min(range[1], 10.0);
    if (!(range[1] > range[0])) range[1] = range[0] + 1.0;
  }
  meshMapper_->SetScalarModeToUseCellFieldData();
  meshMapper_->SelectColorArray(name);
  meshMapper_->SetLookupTable(lookupTable_);
  meshMapper_->SetScalarRange(range);
  meshMapper_->UseLookupTableScalarRangeOff();
  meshMapper_->ScalarVisibilityOn();
  lookupTable_->SetRange(range);
  scalarBar_->SetTitle(shortName(*colouring_));
  scalarBar_->VisibilityOn();
}

void MeshView::fitToView() {
  renderer()->ResetCamera();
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
  pressPos_ = lastPos_ = event->pos();
  dragging_ = true;
  event->accept();
}

void MeshView::mouseMoveEvent(QMouseEvent* event) {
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
  dragging_ = false;
  if ((event->pos() - pressPos_).manhattanLength() <= 3) emit picked(describe(worldAt(event->position())));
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
  VtkRenderWidget::keyPressEvent(event);
}

QString MeshView::describe(const Point2& at) const {
  if (!mesh_) return {};
  const Mesh& m = *mesh_;
  // A click is rare and a linear scan of the cells is exact and simple; it takes milliseconds even on
  // a million cells.
  std::size_t cellIndex = 0;
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    const Triangle& T = m.triangle(t);
    const Point2 &a = m.point(T.v[0]), &b = m.point(T.v[1]), &c = m.point(T.v[2]);
    if (orient2d(a, b, at) >= 0 && orient2d(b, c, at) >= 0 && orient2d(c, a, at) >= 0) {
      VertexId nearest = T.v[0];
      double best = std::numeric_limits<double>::infinity();
      for (VertexId v : T.v) {
        const double d = std::hypot(m.point(v).x - at.x, m.point(v).y - at.y);
        if (d < best) {
          best = d;
          nearest = v;
        }
      }
      return QStringLiteral(
                 "Cell %1: vertices %2 %3 %4, min angle %5°, max angle %6°, aspect ratio %7 | "
                 "nearest vertex %8 at (%9, %10)")
          .arg(cellIndex + 1)
          .arg(T.v[0] + 1)
          .arg(T.v[1] + 1)
          .arg(T.v[2] + 1)
          .arg(minAngleDegrees(a, b, c), 0, 'f', 2)
          .arg(maxAngleDegrees(a, b, c), 0, 'f', 2)
          .arg(aspectRatio(a, b, c), 0, 'g', 6)
          .arg(nearest + 1)
          .arg(m.point(nearest).x, 0, 'g', 10)
          .arg(m.point(nearest).y, 0, 'g', 10);
    }
    ++cellIndex;
  }
  return QStringLiteral("(%1, %2): outside the mesh").arg(at.x, 0, 'g', 8).arg(at.y, 0, 'g', 8);
}

}  // namespace harley::ui
