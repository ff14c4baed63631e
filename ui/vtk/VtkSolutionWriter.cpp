#include "vtk/VtkSolutionWriter.h"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <stdexcept>

#include "mesh/GridConversion.h"
#include "solution/FlowState.h"
#include "vtk/VtuWriter.h"

namespace harley::vtkio {

namespace {

// A point-data array of `components` values per point, filled by `value(point, component)`.
template <class F>
void addArray(vtkPointData* data, const char* name, int components, std::size_t count, F value) {
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(count));
  for (std::size_t k = 0; k < count; ++k)
    for (int c = 0; c < components; ++c) array->SetComponent(static_cast<vtkIdType>(k), c, value(k, c));
  data->AddArray(array);
}

}  // namespace

void writeVtkSolution(const std::string& path, const Grid& grid, std::span<const Conserved> values,
                      PointForm form, double gamma) {
  if (values.size() != grid.points.size())
    throw std::invalid_argument("writeVtkSolution: one value per grid point is needed");
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(grid.points.size()));
  for (std::size_t k = 0; k < grid.points.size(); ++k)
    points->SetPoint(static_cast<vtkIdType>(k), grid.points[k].x, grid.points[k].y, 0.0);
  ug->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  for (const auto& c : gridCellCorners(grid)) {
    const vtkIdType ids[3] = {c[0], c[1], c[2]};
    cells->InsertNextCell(3, ids);
  }
  ug->SetCells(VTK_TRIANGLE, cells);
  vtkPointData* data = ug->GetPointData();
  const std::size_t n = values.size();
  if (form == PointForm::Conservative) {
    addArray(data, "Density", 1, n, [&](std::size_t k, int) { return values[k].rho; });
    addArray(data, "Momentum", 3, n, [&](std::size_t k, int c) {
      return c == 0 ? values[k].rhoU : c == 1 ? values[k].rhoV : 0.0;
    });
    addArray(data, "Energy", 1, n, [&](std::size_t k, int) { return values[k].E; });
  } else {
    addArray(data, "rho", 1, n, [&](std::size_t k, int) { return values[k].rho; });
    addArray(data, "U", 3, n, [&](std::size_t k, int c) {
      return c == 0 ? values[k].rhoU / values[k].rho : c == 1 ? values[k].rhoV / values[k].rho : 0.0;
    });
    addArray(data, "p", 1, n, [&](std::size_t k, int) { return pressure(values[k], gamma); });
  }
  writeUnstructuredGrid(path, ug);
}

}  // namespace harley::vtkio
