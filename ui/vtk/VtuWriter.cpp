#include "vtk/VtuWriter.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "util/Errors.h"
#include "util/Progress.h"
#include "vtk/MeshToVtk.h"

namespace harley::vtkio {

namespace {

// Forwards the VTK writer's progress to the observer; a cancellation asks the writer to abort and is
// remembered, so the temporary file is dropped whatever the writer made of the request.
struct WriteProgress {
  ProgressObserver* observer = nullptr;
  vtkAlgorithm* writer = nullptr;
  bool cancelled = false;

  static void onProgress(vtkObject*, unsigned long, void* self, void* callData) {
    auto* p = static_cast<WriteProgress*>(self);
    const double fraction = callData ? *static_cast<double*>(callData) : 0.0;
    p->observer->progress("Writing the .vtu", static_cast<std::size_t>(1000.0 * fraction), 1000);
    if (!p->cancelled && p->observer->cancelRequested()) {
      p->cancelled = true;
      p->writer->AbortExecuteOn();
    }
  }
};

}  // namespace

void writeUnstructuredGrid(const std::string& path, vtkUnstructuredGrid* grid, ProgressObserver* observer) {
  // VTK's writer wants a file name; reserve a unique temporary one beside the target so the final rename is
  // atomic (same file system), and let the writer overwrite it.
  std::string temp = path + ".tmpXXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) throw OutputError("cannot write " + path + ": " + std::strerror(errno));
  ::close(fd);

  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(temp.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  WriteProgress progress{observer, writer, false};
  vtkNew<vtkCallbackCommand> onProgress;
  if (observer) {
    onProgress->SetCallback(&WriteProgress::onProgress);
    onProgress->SetClientData(&progress);
    writer->AddObserver(vtkCommand::ProgressEvent, onProgress);
    if (observer->cancelRequested()) progress.cancelled = true;
  }
  const int ok = progress.cancelled ? 0 : writer->Write();
  if (progress.cancelled || (observer && observer->cancelRequested())) {
    std::remove(temp.c_str());
    throw OperationCancelled();
  }
  if (ok != 1 || writer->GetErrorCode() != 0) {
    std::remove(temp.c_str());
    throw OutputError("cannot write " + path + ": the VTK writer failed");
  }
  ::chmod(temp.c_str(), 0644);
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp.c_str());
    throw OutputError("cannot write " + path + ": " + reason);
  }
}

void writeVtu(const std::string& path, const Mesh& mesh, ProgressObserver* observer) {
  writeUnstructuredGrid(path, vtuGrid(mesh, nullptr), observer);
}

void writeVtu(const std::string& path, const Mesh& mesh, const VtuSolution& solution,
              ProgressObserver* observer) {
  writeUnstructuredGrid(path, vtuGrid(mesh, &solution), observer);
}

vtkSmartPointer<vtkUnstructuredGrid> vtuGrid(const Mesh& mesh, const VtuSolution* given) {
  if (!given) return meshToUnstructuredGrid(mesh);
  const VtuSolution& solution = *given;
  if (solution.values.size() != mesh.vertexCount())
    throw std::invalid_argument("writeVtu: the solution has " + std::to_string(solution.values.size()) +
                                " values for " + std::to_string(mesh.vertexCount()) + " mesh vertices");
  if (!solution.cellMeasure.empty() && solution.cellMeasure.size() != mesh.triangleSlotCount())
    throw std::invalid_argument("writeVtu: the measure has " + std::to_string(solution.cellMeasure.size()) +
                                " values for " + std::to_string(mesh.triangleSlotCount()) +
                                " triangle slots");
  const vtkSmartPointer<vtkUnstructuredGrid> grid = meshToUnstructuredGrid(mesh);
  // The grid's points are the vertices of cells only: their values, in the same order.
  const std::vector<VertexId> vertices = cellVertices(mesh);
  std::vector<Conserved> values(vertices.size());
  for (std::size_t k = 0; k < vertices.size(); ++k) values[k] = solution.values[vertices[k]];
  addSolutionPointData(grid->GetPointData(), values, solution.gamma);
  if (!solution.cellMeasure.empty()) {
    const std::string name = solution.measureName.empty() ? "measure" : solution.measureName;
    grid->GetCellData()->AddArray(cellArrayFromSlots(mesh, solution.cellMeasure, name.c_str()));
  }
  return grid;
}

}  // namespace harley::vtkio
