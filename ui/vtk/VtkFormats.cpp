#include "vtk/VtkFormats.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIntArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "pipeline/SolverMeshOutput.h"
#include "util/Errors.h"
#include "vtk/MeshToVtk.h"
#include "vtk/VtuWriter.h"

namespace harley::vtkio {

namespace {

// The grid's boundary edges after the triangles, as VTK_LINE cells, so ParaView shows the markers: the
// cell array "marker" is the curve number of a line (0 for a triangle; the names are the sidecar's and the
// solver files': a string array would keep meshio from reading the file), and the triangles' cell arrays
// are NaN on the lines.
void appendBoundaryEdges(vtkUnstructuredGrid* ug, const pipeline::MeshOutput& output) {
  const Mesh& mesh = *output.mesh;
  const SolverMesh solver = pipeline::solverMeshOf(*output.grid, output.markers);
  const std::vector<VertexId> meshVertex =
      pipeline::meshVertexOfGridPoints(mesh, *output.grid, output.meshVertexOfGridPoint);
  const std::vector<VertexId> written = cellVertices(mesh);  // increasing ids: the .vtu's points
  const auto pointOf = [&](std::uint32_t gridPoint) {
    const auto it = std::lower_bound(written.begin(), written.end(), meshVertex[gridPoint]);
    return static_cast<vtkIdType>(it - written.begin());
  };
  const vtkIdType triangles = ug->GetNumberOfCells();
  vtkCellData* data = ug->GetCellData();
  for (int a = 0; a < data->GetNumberOfArrays(); ++a) {
    vtkDataArray* array = data->GetArray(a);
    if (!array) continue;
    std::vector<double> nan(static_cast<std::size_t>(array->GetNumberOfComponents()),
                            std::numeric_limits<double>::quiet_NaN());
    for (std::size_t e = 0; e < solver.boundary.size(); ++e) array->InsertNextTuple(nan.data());
  }
  auto marker = vtkSmartPointer<vtkIntArray>::New();
  marker->SetName("marker");
  marker->SetNumberOfValues(triangles + static_cast<vtkIdType>(solver.boundary.size()));
  for (vtkIdType c = 0; c < triangles; ++c) marker->SetValue(c, 0);
  for (const BoundaryEdge& e : solver.boundary) {
    const vtkIdType ids[2] = {pointOf(e.a), pointOf(e.b)};
    marker->SetValue(ug->InsertNextCell(VTK_LINE, 2, ids), static_cast<int>(e.marker + 1));
  }
  data->AddArray(marker);
}

class VtuFormat : public pipeline::MeshFormat {
 public:
  std::string name() const override { return "VTK unstructured grid"; }
  std::vector<std::string> extensions() const override { return {".vtu"}; }
  bool opensAsDocument() const override { return false; }
  /// The grid gives the boundary edges and their curves; without one only the cells are written.
  bool needsGrid() const override { return true; }
  void write(const std::string& path, const pipeline::MeshOutput& output) const override {
    if (!output.mesh) throw OutputError("cannot write " + path + ": there is no mesh");
    VtuSolution s;
    if (output.solution) {
      s.values = output.solution->values;
      s.gamma = output.solution->gamma;
      s.cellMeasure = output.solution->cellMeasure;
      s.measureName = output.solution->measureName;
    }
    const vtkSmartPointer<vtkUnstructuredGrid> ug = vtuGrid(*output.mesh, output.solution ? &s : nullptr);
    if (output.grid && !output.grid->points.empty()) appendBoundaryEdges(ug, output);
    writeUnstructuredGrid(path, ug, output.observer);
  }
};

}  // namespace

void addVtkMeshFormats(pipeline::MeshFormatRegistry& registry) {
  registry.add(std::make_shared<VtuFormat>());
}

}  // namespace harley::vtkio
