#include "model/GridSnapshot.h"

#include <QString>
#include <filesystem>

#include "domain/DomainFromGrid.h"
#include "io/GridFile.h"
#include "io/MarkerFile.h"
#include "model/Fields.h"
#include "pipeline/SolutionFormats.h"
#include "pipeline/SolverMeshInput.h"
#include "solution/SolutionCheck.h"
#include "vtk/VtkSolutionFormats.h"

namespace harley::ui {

namespace {

DocumentCopy snapshotOf(const Grid& grid, std::vector<Marker> markers, ProgressObserver* observer) {
  if (observer) {
    observer->progress("Building the mesh", 0, 0);
    if (observer->cancelRequested()) throw OperationCancelled();
  }
  DocumentCopy snapshot;
  snapshot.domain = domainFromGrid(grid);
  snapshot.domain.markers = std::move(markers);
  snapshot.state.gridPointCount = grid.points.size();
  return snapshot;
}

// The solution formats open-solution chooses from by the file's extension, as harley -is does.
const pipeline::SolutionFormat& solutionFormatOf(const std::string& path) {
  static const pipeline::SolutionFormatRegistry formats = vtkio::allSolutionFormats();
  return formats.forReading(path);
}

}  // namespace

std::vector<Marker> withSidecarMarkers(const std::string& path, std::size_t curves,
                                       std::vector<Marker> markers) {
  markers = markersForCurves(std::move(markers), curves);
  const std::string sidecar = markerSidecarPath(path);
  if (std::filesystem::exists(sidecar)) applyMarkers(markers, readMarkerFile(sidecar), sidecar);
  return markers;
}

DocumentCopy readGridSnapshot(const std::string& path, ProgressObserver* observer) {
  const Grid grid = readGridFile(path, observer);
  return snapshotOf(grid, withSidecarMarkers(path, grid.curveCount()), observer);
}

DocumentCopy readSolverMeshSnapshot(const std::string& path, ProgressObserver* observer) {
  pipeline::GridRead read = pipeline::readSolverMeshGrid(path);
  const std::size_t curves = read.grid.curveCount();
  return snapshotOf(read.grid, withSidecarMarkers(path, curves, std::move(read.markers)), observer);
}

std::vector<Point2> pointsToMatch(const DocumentView& mesh, const std::string& path) {
  std::vector<Point2> points;  // mesh vertex i is grid point i
  if (!solutionFormatOf(path).atItsOwnPoints() || !mesh.mesh) return points;
  points.reserve(mesh.gridPointCount);
  for (std::size_t i = 0; i < mesh.gridPointCount; ++i) points.push_back(mesh.mesh->point(VertexId(i)));
  return points;
}

std::shared_ptr<SolutionState> readSolutionFor(const DocumentView& mesh, const std::string& path) {
  return readSolutionFor(pointsToMatch(mesh, path), mesh.gridPointCount, mesh.mesh->vertexCount(), path,
                         nullptr);
}

std::shared_ptr<SolutionState> readSolutionFor(std::span<const Point2> gridPointCoordinates,
                                               std::size_t gridPoints, std::size_t meshVertices,
                                               const std::string& path, ProgressObserver* observer) {
  auto state = std::make_shared<SolutionState>();
  Solution solution =
      solutionFormatOf(path)
          .read(path, {gridPointCoordinates.begin(), gridPointCoordinates.end()}, state->gamma, observer)
          .solution;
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
