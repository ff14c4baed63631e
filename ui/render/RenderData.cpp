#include "render/RenderData.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>

namespace harley::ui {

void ModelBounds::add(const Point2& p) {
  if (empty()) {
    xmin = xmax = p.x;
    ymin = ymax = p.y;
    return;
  }
  xmin = std::min(xmin, p.x);
  xmax = std::max(xmax, p.x);
  ymin = std::min(ymin, p.y);
  ymax = std::max(ymax, p.y);
}

ViewFrame ViewFrame::around(const ModelBounds& b) {
  if (b.empty()) return {};
  ViewFrame f;
  f.ox = 0.5 * (b.xmin + b.xmax);
  f.oy = 0.5 * (b.ymin + b.ymax);
  f.scale = 0.5 * std::max(b.width(), b.height());
  if (!(f.scale > 0.0) || !std::isfinite(f.scale)) {
    // A single point: any unit near its size.
    const double m = std::max(std::abs(f.ox), std::abs(f.oy));
    f.scale = m > 0.0 && std::isfinite(m) ? m : 1.0;
  }
  return f;
}

bool ViewFrame::suits(const ModelBounds& b) const {
  if (b.empty()) return true;
  const double extent = 0.5 * std::max(b.width(), b.height()) / scale;
  const double cx = (0.5 * (b.xmin + b.xmax) - ox) / scale, cy = (0.5 * (b.ymin + b.ymax) - oy) / scale;
  const bool extentOk = extent == 0.0 || (extent > 1e-3 && extent < 1e3);
  return extentOk && std::abs(cx) < 1e3 && std::abs(cy) < 1e3;
}

std::array<double, 16> ViewFrame::matrix() const {
  const double s = 1.0 / scale;
  return {s, 0, 0, -ox * s, 0, s, 0, -oy * s, 0, 0, s, 0, 0, 0, 0, 1};
}

ModelBounds cellBounds(const Mesh& mesh) {
  ModelBounds b;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    for (VertexId v : mesh.triangle(t).v) b.add(mesh.point(v));
  }
  return b;
}

namespace {

template <class At>
vtkSmartPointer<vtkPoints> pointsFrom(std::size_t n, At at) {
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(static_cast<vtkIdType>(n));
  double* out = xyz->GetPointer(0);
  for (std::size_t k = 0; k < n; ++k) {
    const Point2& p = at(k);
    out[3 * k] = p.x;
    out[3 * k + 1] = p.y;
    out[3 * k + 2] = 0.0;
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(xyz);
  return points;
}

// A cell array of `count` cells of `size` ids each, filled by fill(connectivity pointer).
template <class Fill>
vtkSmartPointer<vtkCellArray> uniformCells(std::size_t count, int size, Fill fill) {
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(count + 1));
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(count * std::size_t(size)));
  vtkIdType* o = offsets->GetPointer(0);
  for (std::size_t k = 0; k <= count; ++k) o[k] = static_cast<vtkIdType>(k * std::size_t(size));
  fill(connectivity->GetPointer(0));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  return cells;
}

}  // namespace

vtkSmartPointer<vtkPoints> renderPoints(const Mesh& mesh) {
  return pointsFrom(mesh.vertexCount(),
                    [&](std::size_t k) -> const Point2& { return mesh.point(static_cast<VertexId>(k)); });
}

vtkSmartPointer<vtkPoints> renderPoints(std::span<const Point2> points) {
  return pointsFrom(points.size(), [&](std::size_t k) -> const Point2& { return points[k]; });
}

std::vector<TriangleId> shownSlots(const Mesh& mesh, const std::function<bool(TriangleId)>& keep) {
  std::vector<TriangleId> slots;
  slots.reserve(mesh.cellCount());
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
    if (mesh.isCell(t) && (!keep || keep(t))) slots.push_back(t);
  return slots;
}

vtkSmartPointer<vtkCellArray> triangleCells(const Mesh& mesh, std::span<const TriangleId> slots) {
  return uniformCells(slots.size(), 3, [&](vtkIdType* c) {
    for (TriangleId t : slots) {
      const Triangle& T = mesh.triangle(t);
      *c++ = T.v[0];
      *c++ = T.v[1];
      *c++ = T.v[2];
    }
  });
}

vtkSmartPointer<vtkCellArray> vertexCells(const Mesh& mesh, std::span<const TriangleId> slots) {
  std::vector<char> used(mesh.vertexCount(), 0);
  for (TriangleId t : slots)
    for (VertexId v : mesh.triangle(t).v) used[v] = 1;
  const auto count = static_cast<std::size_t>(std::count(used.begin(), used.end(), char(1)));
  return uniformCells(count, 1, [&](vtkIdType* c) {
    for (std::size_t v = 0; v < used.size(); ++v)
      if (used[v]) *c++ = static_cast<vtkIdType>(v);
  });
}

vtkSmartPointer<vtkDoubleArray> valuesOfSlots(std::span<const double> perSlot,
                                              std::span<const TriangleId> slots, const char* name) {
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(slots.size()));
  double* out = array->GetPointer(0);
  for (std::size_t k = 0; k < slots.size(); ++k) out[k] = slots[k] < perSlot.size() ? perSlot[slots[k]] : 0.0;
  return array;
}

vtkSmartPointer<vtkPolyData> polylines(std::span<const std::vector<Point2>> lines, bool closed) {
  std::vector<Point2> all;
  for (const auto& l : lines) all.insert(all.end(), l.begin(), l.end());
  vtkNew<vtkCellArray> cells;
  vtkIdType first = 0;
  for (const auto& l : lines) {
    std::vector<vtkIdType> ids;
    for (std::size_t k = 0; k < l.size(); ++k) ids.push_back(first + static_cast<vtkIdType>(k));
    if (closed && !ids.empty()) ids.push_back(first);
    if (!ids.empty()) cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    first += static_cast<vtkIdType>(l.size());
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(renderPoints(all));
  poly->SetLines(cells);
  return poly;
}

}  // namespace harley::ui
