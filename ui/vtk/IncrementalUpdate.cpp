#include "vtk/IncrementalUpdate.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>

namespace harley::vtkio {

void IncrementalMeshData::reset(const Mesh& mesh) {
  cellOfSlot_.assign(mesh.triangleSlotCount(), -1);
  cells_ = 0;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
    if (mesh.isCell(t)) cellOfSlot_[t] = cells_++;
}

bool IncrementalMeshData::apply(vtkPolyData* data, const Mesh& mesh, const EditChanges& changes) {
  if (changes.wholeDomain || !data || !data->GetPoints() || !data->GetPolys()) return false;
  if (changes.triangleSlotsBefore != cellOfSlot_.size() ||
      mesh.triangleSlotCount() != changes.triangleSlotsAfter ||
      std::size_t(data->GetNumberOfPoints()) != changes.verticesBefore ||
      data->GetPolys()->GetNumberOfCells() != cells_)
    return false;
  // Slots below `tail` keep their place; those from it on are rewritten whole.
  const std::size_t tail = std::min(changes.triangleSlotsBefore, changes.triangleSlotsAfter);
  for (TriangleId t : changes.trianglesChanged)
    if (t < tail && (cellOfSlot_[t] >= 0) != mesh.isCell(t)) return false;

  // Points: the array grows or shrinks at its end; the others are written where they changed.
  vtkPoints* points = data->GetPoints();
  // New points by InsertPoint (which keeps the others; SetNumberOfPoints may not when it grows the array).
  if (mesh.vertexCount() < changes.verticesBefore)
    points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.vertexCount()));
  for (VertexId v = VertexId(changes.verticesBefore); v < mesh.vertexCount(); ++v)
    points->InsertPoint(v, mesh.point(v).x, mesh.point(v).y, 0.0);
  const auto setPoint = [&](VertexId v) {
    if (v < mesh.vertexCount()) points->SetPoint(v, mesh.point(v).x, mesh.point(v).y, 0.0);
  };
  for (VertexId v : changes.verticesAdded) setPoint(v);
  for (VertexId v : changes.verticesMoved) setPoint(v);
  for (const VertexRenumbering& r : changes.verticesRenumbered) setPoint(r.to);
  points->Modified();

  // Cells: those of slots below the tail are rewritten in place, the tail's are cut off and appended again.
  vtkCellArray* polys = data->GetPolys();
  std::int64_t kept = cells_;
  for (std::size_t t = tail; t < cellOfSlot_.size(); ++t)
    if (cellOfSlot_[t] >= 0) kept = std::min(kept, cellOfSlot_[t]);
  cellOfSlot_.resize(tail);
  std::int64_t total = kept;
  for (std::size_t t = tail; t < mesh.triangleSlotCount(); ++t) total += mesh.isCell(TriangleId(t)) ? 1 : 0;
  if (total != cells_) {
    polys->ResizeExact(total, 3 * total);
    vtkDataArray* offsets = polys->GetOffsetsArray();
    for (std::int64_t c = kept; c <= total; ++c) offsets->SetTuple1(c, double(3 * c));
    polys->GetConnectivityArray()->Modified();
  }
  const auto writeCell = [&](TriangleId t, std::int64_t c) {
    const Triangle& tri = mesh.triangle(t);
    const vtkIdType ids[3] = {tri.v[0], tri.v[1], tri.v[2]};
    polys->ReplaceCellAtId(c, 3, ids);
  };
  for (TriangleId t : changes.trianglesChanged)
    if (t < tail && cellOfSlot_[t] >= 0) writeCell(t, cellOfSlot_[t]);
  std::int64_t next = kept;
  for (std::size_t t = tail; t < mesh.triangleSlotCount(); ++t) {
    if (mesh.isCell(TriangleId(t))) {
      writeCell(TriangleId(t), next);
      cellOfSlot_.push_back(next++);
    } else {
      cellOfSlot_.push_back(-1);
    }
  }
  cells_ = total;
  polys->Modified();
  data->Modified();
  return true;
}

}  // namespace harley::vtkio
