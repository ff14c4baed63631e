#include "vtk/MeshToVtk.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <vector>

#include "mesh/Connectivity.h"

namespace harley::vtkio {

namespace {

constexpr CellMeasure kMeasures[] = {CellMeasure::MinAngle, CellMeasure::MaxAngle, CellMeasure::AspectRatio,
                                     CellMeasure::Area};

vtkSmartPointer<vtkPoints> meshPoints(const Mesh& mesh) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.vertexCount()));
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    points->SetPoint(v, mesh.point(v).x, mesh.point(v).y, 0.0);
  return points;
}

// The given mesh vertices as points, point k being vertices[k].
vtkSmartPointer<vtkPoints> pointsOf(const Mesh& mesh, const std::vector<VertexId>& vertices) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(vertices.size()));
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    const Point2 p = mesh.point(vertices[k]);
    points->SetPoint(static_cast<vtkIdType>(k), p.x, p.y, 0.0);
  }
  return points;
}

// The cells with their corners renumbered: mesh vertex v is point pointOf[v].
vtkSmartPointer<vtkCellArray> renumberedTriangles(const Mesh& mesh, const std::vector<vtkIdType>& pointOf) {
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->AllocateExact(static_cast<vtkIdType>(mesh.cellCount()),
                       3 * static_cast<vtkIdType>(mesh.cellCount()));
  for (TriangleId id = 0; id < mesh.triangleSlotCount(); ++id) {
    if (!mesh.isCell(id)) continue;
    const Triangle& t = mesh.triangle(id);
    const vtkIdType ids[3] = {pointOf[t.v[0]], pointOf[t.v[1]], pointOf[t.v[2]]};
    cells->InsertNextCell(3, ids);
  }
  return cells;
}

vtkSmartPointer<vtkCellArray> meshTriangles(const Mesh& mesh) {
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->AllocateExact(static_cast<vtkIdType>(mesh.triangleSlotCount()),
                       3 * static_cast<vtkIdType>(mesh.triangleSlotCount()));
  for (TriangleId id = 0; id < mesh.triangleSlotCount(); ++id) {
    if (!mesh.isCell(id)) continue;
    const Triangle& t = mesh.triangle(id);
    const vtkIdType ids[3] = {t.v[0], t.v[1], t.v[2]};
    cells->InsertNextCell(3, ids);
  }
  return cells;
}

void addMeasures(const Mesh& mesh, vtkCellData* data) {
  for (CellMeasure m : kMeasures) {
    const std::vector<double> values = cellMeasure(mesh, m);
    vtkNew<vtkDoubleArray> array;
    array->SetName(measureArrayName(m));
    array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
    for (std::size_t k = 0; k < values.size(); ++k) array->SetValue(static_cast<vtkIdType>(k), values[k]);
    data->AddArray(array);
  }
}

}  // namespace

const char* measureArrayName(CellMeasure measure) {
  switch (measure) {
    case CellMeasure::MinAngle:
      return "MinAngle";
    case CellMeasure::MaxAngle:
      return "MaxAngle";
    case CellMeasure::AspectRatio:
      return "AspectRatio";
    case CellMeasure::Area:
      return "Area";
  }
  return "";
}

std::vector<VertexId> cellVertices(const Mesh& mesh) {
  const std::vector<bool> used = cellVertexFlags(mesh);
  std::vector<VertexId> vertices;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (used[v]) vertices.push_back(v);
  return vertices;
}

vtkSmartPointer<vtkUnstructuredGrid> meshToUnstructuredGrid(const Mesh& mesh, bool withMeasures) {
  const std::vector<VertexId> vertices = cellVertices(mesh);
  std::vector<vtkIdType> pointOf(mesh.vertexCount(), -1);
  for (std::size_t k = 0; k < vertices.size(); ++k) pointOf[vertices[k]] = static_cast<vtkIdType>(k);
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(pointsOf(mesh, vertices));
  grid->SetCells(VTK_TRIANGLE, renumberedTriangles(mesh, pointOf));
  if (withMeasures) addMeasures(mesh, grid->GetCellData());
  return grid;
}

vtkSmartPointer<vtkPolyData> meshToPolyData(const Mesh& mesh, bool withMeasures) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(meshPoints(mesh));
  poly->SetPolys(meshTriangles(mesh));
  if (withMeasures) addMeasures(mesh, poly->GetCellData());
  return poly;
}

vtkSmartPointer<vtkDoubleArray> cellArrayFromSlots(const Mesh& mesh, std::span<const double> perSlot,
                                                   const char* name) {
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(mesh.cellCount()));
  vtkIdType k = 0;
  for (TriangleId t = 0; t < mesh.triangleSlotCount() && t < perSlot.size(); ++t)
    if (mesh.isCell(t)) array->SetValue(k++, perSlot[t]);
  return array;
}

vtkSmartPointer<vtkDoubleArray> scalarArray(std::span<const double> values, const char* name) {
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k) array->SetValue(static_cast<vtkIdType>(k), values[k]);
  return array;
}

void addSolutionPointData(vtkPointData* data, std::span<const Conserved> values, double gamma) {
  const auto n = static_cast<vtkIdType>(values.size());
  const auto scalar = [&](const char* name, auto f) {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->SetNumberOfValues(n);
    for (vtkIdType k = 0; k < n; ++k) array->SetValue(k, f(values[std::size_t(k)]));
    data->AddArray(array);
  };
  scalar("rho", [](const Conserved& u) { return u.rho; });
  vtkNew<vtkDoubleArray> momentum;
  momentum->SetName("momentum");
  momentum->SetNumberOfComponents(3);
  momentum->SetNumberOfTuples(n);
  for (vtkIdType k = 0; k < n; ++k) {
    const Conserved& u = values[std::size_t(k)];
    const double m[3] = {u.rhoU, u.rhoV, 0.0};
    momentum->SetTypedTuple(k, m);
  }
  data->AddArray(momentum);
  data->SetActiveVectors("momentum");
  scalar("E", [](const Conserved& u) { return u.E; });
  scalar("p", [gamma](const Conserved& u) { return pressure(u, gamma); });
  scalar("Mach", [gamma](const Conserved& u) { return machNumber(u, gamma); });
  scalar("s", [gamma](const Conserved& u) { return entropy(u, gamma); });
  scalar("H", [gamma](const Conserved& u) { return stagnationEnthalpy(u, gamma); });
  data->SetActiveScalars("rho");
}

vtkSmartPointer<vtkPolyData> pointsToPolyData(std::span<const Point2> input) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(input.size()));
  vtkNew<vtkCellArray> vertices;
  vertices->AllocateExact(static_cast<vtkIdType>(input.size()), static_cast<vtkIdType>(input.size()));
  for (std::size_t k = 0; k < input.size(); ++k) {
    points->SetPoint(static_cast<vtkIdType>(k), input[k].x, input[k].y, 0.0);
    const vtkIdType id = static_cast<vtkIdType>(k);
    vertices->InsertNextCell(1, &id);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(vertices);
  return poly;
}

vtkSmartPointer<vtkPolyData> curvesToPolyData(std::span<const std::vector<Point2>> curves) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  for (const std::vector<Point2>& curve : curves) {
    std::vector<vtkIdType> ids;
    for (const Point2& p : curve) ids.push_back(points->InsertNextPoint(p.x, p.y, 0.0));
    if (!ids.empty()) ids.push_back(ids.front());  // closed
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  return poly;
}

}  // namespace harley::vtkio
