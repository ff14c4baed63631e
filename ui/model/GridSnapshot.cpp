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
  auto state = std::make_shared<SolutionState>();
  Solution solution = readSolutionFile(path);
  checkSolution(solution, mesh.gridPointCount, state->gamma, path);
  state->values = valuesPerMeshVertex(solution.values, mesh.mesh->vertexCount());
  solution.values.clear();
  state->header = std::move(solution);
  state->path = QString::fromStdString(path);
  return state;
}

}  // namespace harley::ui
