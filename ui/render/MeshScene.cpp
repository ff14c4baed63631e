#include "render/MeshScene.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "render/ContourLines.h"
#include "vtk/MeshToVtk.h"

namespace harley::ui {

double meanEdgeOf(const Mesh& mesh) {
  double area = 0.0;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    const Triangle& T = mesh.triangle(t);
    const Point2 &a = mesh.point(T.v[0]), &b = mesh.point(T.v[1]), &c = mesh.point(T.v[2]);
    area += 0.5 * std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  }
  return mesh.cellCount() > 0 ? 1.52 * std::sqrt(area / double(mesh.cellCount())) : 0.0;
}

std::vector<TriangleId> slotsShown(const Mesh& mesh, const std::optional<CellThreshold>& threshold) {
  if (!threshold) return shownSlots(mesh);
  // Per cell in cell order (the slots' order): kept when below the value.
  const std::vector<double> perCell = cellMeasure(mesh, threshold->measure);
  std::vector<char> keep(mesh.triangleSlotCount(), 0);
  std::size_t k = 0;
  for (TriangleId t = 0; t < mesh.triangleSlotCount() && k < perCell.size(); ++t)
    if (mesh.isCell(t)) keep[t] = perCell[k++] < threshold->below;
  return shownSlots(mesh, [&](TriangleId t) { return keep[t] != 0; });
}

void attachField(vtkPolyData* data, const std::optional<MeshField>& field,
                 const std::vector<TriangleId>& shown) {
  // Only the field shown is kept on the mesh's data set.
  data->GetCellData()->Initialize();
  data->GetPointData()->Initialize();
  if (!field) return;
  if (field->location == MeshField::Location::Cell)
    data->GetCellData()->AddArray(valuesOfSlots(field->values, shown, field->name.c_str()));
  else
    data->GetPointData()->AddArray(vtkio::scalarArray(field->values, field->name.c_str()));
}

SceneContours contourScene(vtkPoints* points, vtkCellArray* triangles, const MeshField& scalar, int levels,
                           double size) {
  SceneContours c;
  for (const double level : contourLevels(scalar.min, scalar.max, levels))
    (scalar.dashBelow && level < *scalar.dashBelow ? c.dashedLevels : c.solidLevels).push_back(level);
  // The mesh's points and cells cut at each level; the dashed levels' lines cut into dashes.
  const auto draw = [&](const std::vector<double>& at, bool dashed, long long& segments) {
    if (at.empty()) return vtkSmartPointer<vtkPolyData>();
    vtkSmartPointer<vtkPolyData> lines = contourLines(points, triangles, scalar.values, at);
    segments = lines->GetNumberOfPoints() > 0
                   ? lines->GetLines()->GetNumberOfConnectivityIds() - lines->GetLines()->GetNumberOfCells()
                   : 0;
    if (dashed) lines = dashedLines(lines, 0.012 * size, 0.008 * size);
    return lines;
  };
  c.solid = draw(c.solidLevels, false, c.solidSegments);
  c.dashed = draw(c.dashedLevels, true, c.dashedSegments);
  return c;
}

bool readScene(const DocumentView& view, const SceneRequest& request, MeshScene& scene,
               const std::function<bool()>& stopped) {
  const Mesh& mesh = *view.mesh;
  if (stopped()) return false;
  scene.mesh = vtkSmartPointer<vtkPolyData>::New();
  scene.mesh->SetPoints(renderPoints(mesh));
  if (stopped()) return false;
  scene.cellSlots = slotsShown(mesh, request.threshold);
  scene.mesh->SetPolys(triangleCells(mesh, scene.cellSlots));
  if (stopped()) return false;
  // Every cell in slot order is the incremental update's layout (vtk/IncrementalUpdate).
  scene.incrementalValid = !request.threshold;
  if (scene.incrementalValid) scene.incremental.reset(mesh);
  if (stopped()) return false;
  scene.bounds = cellBounds(mesh);
  scene.meanEdge = meanEdgeOf(mesh);
  scene.curves.clear();
  for (const DomainCurve& c : view.curves) {
    scene.curves.emplace_back();
    scene.curves.back().reserve(c.vertices.size());
    for (VertexId v : c.vertices) scene.curves.back().push_back(mesh.point(v));
  }
  if (stopped()) return false;
  scene.field = evaluateField(view, request.colourBy);
  attachField(scene.mesh, scene.field, scene.cellSlots);
  if (stopped()) return false;
  if (request.contours) scene.contourField = contourFieldFor(view, request.colourBy);
  return !stopped();
}

bool finishScene(MeshScene& scene, const SceneRequest& request, const std::function<bool()>& stopped) {
  if (!scene.mesh) return true;
  if (scene.contourField) {
    const double* b = scene.mesh->GetBounds();
    const double size = std::max({b[1] - b[0], b[3] - b[2], 1e-30});
    scene.contours = contourScene(scene.mesh->GetPoints(), scene.mesh->GetPolys(), *scene.contourField,
                                  request.contourLevels, size);
  }
  if (stopped()) return false;
  if (scene.mesh->GetNumberOfPolys() > request.lodMinCells) {
    const auto start = std::chrono::steady_clock::now();
    scene.lod = clusterToTarget(scene.mesh, request.lodTargetCells, &scene.lodGrid);
    scene.lodSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return !stopped();
}

bool SceneGate::enter() {
  const std::lock_guard lock(mutex_);
  if (state_ != State::NotStarted) return false;
  state_ = State::Reading;
  return true;
}

void SceneGate::leave() {
  {
    const std::lock_guard lock(mutex_);
    if (state_ == State::Reading) state_ = State::Left;
  }
  left_.notify_all();
}

bool SceneGate::abandoned() const {
  const std::lock_guard lock(mutex_);
  return abandonRequested_;
}

void SceneGate::cancel() {
  const std::lock_guard lock(mutex_);
  abandonRequested_ = true;
  if (state_ == State::NotStarted) state_ = State::Abandoned;
}

bool SceneGate::abandon() {
  std::unique_lock lock(mutex_);
  switch (state_) {
    case State::NotStarted:
      state_ = State::Abandoned;
      return true;
    case State::Reading:
      abandonRequested_ = true;
      left_.wait(lock, [this] { return state_ != State::Reading; });
      return true;
    case State::Left:
      return false;
    case State::Abandoned:
      return true;
  }
  return true;
}

}  // namespace harley::ui
