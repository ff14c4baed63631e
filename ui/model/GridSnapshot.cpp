#include "model/GridSnapshot.h"

#include "domain/DomainFromGrid.h"
#include "io/GridFile.h"
#include "io/SolutionFile.h"
#include "model/Fields.h"
#include "solution/SolutionCheck.h"

namespace harley::ui {

DocumentCopy readGridSnapshot(const std::string& path, ProgressObserver* observer) {
  const Grid grid = readGridFile(path, observer);
  if (observer) {
    observer->progress("Building the mesh", 0, 0);
    if (observer->cancelRequested()) throw OperationCancelled();
  }
  DocumentCopy snapshot;
  snapshot.domain = domainFromGrid(grid);
  snapshot.state.gridPointCount = grid.points.size();
  return snapshot;
}

std::shared_ptr<SolutionState> readSolutionFor(const DocumentView& mesh, const std::string& path) {
  return readSolutionFor(mesh.gridPointCount, mesh.mesh->vertexCount(), path, nullptr);
}

std::shared_ptr<SolutionState> readSolutionFor(std::size_t gridPoints, std::size_t meshVertices,
                                               const std::string& path, ProgressObserver* observer) {
  auto state = std::make_shared<SolutionState>();
  Solution solution = readSolutionFile(path, observer);
  if (observer) {
    observer->progress("Checking the solution", 0, 0);
    if (observer->cancelRequested()) throw OperationCancelled();
  }
  checkSolution(solution, gridPoints, state->gamma, path);
  state->values = valuesPerMeshVertex(solution.values, meshVertices);
  solution.values.clear();
  state->header = std::move(solution);
  state->path = QString::fromStdString(path);
  return state;
}

}  // namespace harley::ui
