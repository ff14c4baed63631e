#include "render/PartitionOverlay.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>

#include "model/PartitionState.h"

namespace harley::ui {

namespace {

vtkSmartPointer<vtkActor> flatActor(vtkPolyData* data, const double rgb[3], bool directColours) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  if (directColours) {
    mapper->SetColorModeToDirectScalars();
    mapper->SetScalarModeToUseCellData();
    mapper->ScalarVisibilityOn();
  } else {
    mapper->ScalarVisibilityOff();
  }
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* p = actor->GetProperty();
  p->SetColor(rgb[0], rgb[1], rgb[2]);
  p->SetAmbient(1.0);
  p->SetDiffuse(0.0);
  p->SetSpecular(0.0);
  return actor;
}

}  // namespace

PartitionOverlay::PartitionOverlay(vtkRenderer* renderer) : renderer_(renderer) {}

PartitionOverlay::~PartitionOverlay() {
  for (vtkActor* a : {boundaries_.Get(), communication_.Get(), centroids_.Get()})
    if (a) renderer_->RemoveActor(a);
}

std::array<double, 3> PartitionOverlay::cycleColour(std::uint32_t cycle) {
  const std::array<double, 3> c = categoricalPalette(cycle + 1)[cycle];
  return {0.55 * c[0], 0.55 * c[1], 0.55 * c[2]};
}

void PartitionOverlay::show(const DocumentView& snapshot) {
  for (vtkActor* a : {boundaries_.Get(), communication_.Get(), centroids_.Get()})
    if (a) renderer_->RemoveActor(a);
  boundaries_ = communication_ = centroids_ = nullptr;
  exchangeColours_.clear();
  boundarySegments_ = exchanges_ = 0;
  if (!snapshot.mesh || !snapshot.partition) return;
  const Mesh& mesh = *snapshot.mesh;
  const PartitionState& state = *snapshot.partition;
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (const TriangleId t : state.slotOfCell)
    for (const VertexId v : mesh.triangle(t).v) {
      lo[0] = std::min(lo[0], mesh.point(v).x);
      lo[1] = std::min(lo[1], mesh.point(v).y);
      hi[0] = std::max(hi[0], mesh.point(v).x);
      hi[1] = std::max(hi[1], mesh.point(v).y);
    }
  const double size = std::max({hi[0] - lo[0], hi[1] - lo[1], 1e-30});

  // Part boundaries: every edge between cells of two parts, once (from the cell with the smaller slot).
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> edges;
  for (const TriangleId t : state.slotOfCell) {
    const Triangle& T = mesh.triangle(t);
    for (int i = 0; i < 3; ++i) {
      const TriangleId u = T.n[i];
      if (u == kNoId || u < t || u >= state.partOfSlot.size()) continue;
      if (state.partOfSlot[u] == kNoId || state.partOfSlot[u] == state.partOfSlot[t]) continue;
      const Point2& a = mesh.point(T.v[(i + 1) % 3]);
      const Point2& b = mesh.point(T.v[(i + 2) % 3]);
      const vtkIdType ids[2] = {points->InsertNextPoint(a.x, a.y, 0.0),
                                points->InsertNextPoint(b.x, b.y, 0.0)};
      edges->InsertNextCell(2, ids);
      ++boundarySegments_;
    }
  }
  vtkNew<vtkPolyData> boundaryData;
  boundaryData->SetPoints(points);
  boundaryData->SetLines(edges);
  boundaries_ = flatActor(boundaryData, kBoundaryColour, false);
  boundaries_->GetProperty()->SetLineWidth(3.5);
  boundaries_->SetPosition(0.0, 0.0, 2e-3 * size);  // over the cells, their edges and the contours

  // The communication graph: part centroids (the mean of their cells' centroids), exchanges joining them.
  std::vector<Point2> centroid(state.result.partCount, Point2{0, 0});
  std::vector<std::uint32_t> count(state.result.partCount, 0);
  for (std::size_t c = 0; c < state.slotOfCell.size(); ++c) {
    const Triangle& T = mesh.triangle(state.slotOfCell[c]);
    const std::uint32_t p = state.result.part[c];
    for (const VertexId v : T.v) {
      centroid[p].x += mesh.point(v).x / 3.0;
      centroid[p].y += mesh.point(v).y / 3.0;
    }
    ++count[p];
  }
  vtkNew<vtkPoints> nodes;
  vtkNew<vtkCellArray> markers;
  for (std::uint32_t p = 0; p < centroid.size(); ++p) {
    if (count[p]) centroid[p] = {centroid[p].x / count[p], centroid[p].y / count[p]};
    const vtkIdType id = nodes->InsertNextPoint(centroid[p].x, centroid[p].y, 0.0);
    if (count[p]) markers->InsertNextCell(1, &id);
  }
  vtkNew<vtkCellArray> links;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetName("cycle");
  for (const Exchange& e : state.communication.exchanges) {
    const vtkIdType ids[2] = {vtkIdType(e.a), vtkIdType(e.b)};
    links->InsertNextCell(2, ids);
    const std::array<double, 3> rgb = cycleColour(e.cycle);
    exchangeColours_.push_back(rgb);
    colours->InsertNextTuple3(rgb[0] * 255, rgb[1] * 255, rgb[2] * 255);
    ++exchanges_;
  }
  vtkNew<vtkPolyData> graph;
  graph->SetPoints(nodes);
  graph->SetLines(links);
  graph->GetCellData()->SetScalars(colours);
  communication_ = flatActor(graph, kBoundaryColour, true);
  communication_->GetProperty()->SetLineWidth(4.0);
  communication_->SetPosition(0.0, 0.0, 3e-3 * size);
  vtkNew<vtkPolyData> nodeData;
  nodeData->SetPoints(nodes);
  nodeData->SetVerts(markers);
  centroids_ = flatActor(nodeData, kCentroidColour, false);
  centroids_->GetProperty()->SetPointSize(9);
  centroids_->GetProperty()->RenderPointsAsSpheresOn();
  centroids_->SetPosition(0.0, 0.0, 4e-3 * size);
  renderer_->AddActor(boundaries_);
  renderer_->AddActor(communication_);
  renderer_->AddActor(centroids_);
  applyVisibility();
}

void PartitionOverlay::setBoundariesVisible(bool on) {
  boundariesOn_ = on;
  applyVisibility();
}

void PartitionOverlay::setCommunicationVisible(bool on) {
  communicationOn_ = on;
  applyVisibility();
}

void PartitionOverlay::applyVisibility() {
  if (boundaries_) boundaries_->SetVisibility(boundariesOn_);
  if (communication_) communication_->SetVisibility(communicationOn_);
  if (centroids_) centroids_->SetVisibility(communicationOn_);
}

long long PartitionOverlay::boundarySegmentCount() const {
  return boundaries_ && boundariesOn_ ? boundarySegments_ : 0;
}

long long PartitionOverlay::communicationEdgeCount() const {
  return communication_ && communicationOn_ ? exchanges_ : 0;
}

}  // namespace harley::ui
