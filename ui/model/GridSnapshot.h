#pragma once
/// \file GridSnapshot.h
/// A grid file and its solution file read into the document's form, the one way File > Open grid, File >
/// Open solution and the autosave recovery read them.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "model/Document.h"
#include "util/Progress.h"

namespace harley::ui {

/// Reads a grid file as a domain (domainFromGrid): its curves, and mesh vertex i is grid point i
/// (gridPointCount is the grid's point count, so a solution for the grid can be opened on it). Throws
/// InputError for a malformed file and GeometryError for cells that do not make a triangulation. An
/// observer follows the reading and may cancel it (OperationCancelled).
/// The markers are the sidecar's (`path.markers`, io/MarkerFile.h) when there is one, else the defaults.
DocumentCopy readGridSnapshot(const std::string& path, ProgressObserver* observer = nullptr);
/// The same for a mesh made elsewhere (.su2, .msh: pipeline/SolverMeshInput.h), its markers becoming the
/// curves' (a sidecar beside it renames them, as for `harley -i`).
DocumentCopy readSolverMeshSnapshot(const std::string& path, ProgressObserver* observer = nullptr);
/// `markers` (one per curve, defaults added) with the sidecar of `path` applied when there is one. Throws
/// InputError naming the sidecar's line for a bad line or a curve the input does not have.
std::vector<Marker> withSidecarMarkers(const std::string& path, std::size_t curves,
                                       std::vector<Marker> markers = {});

/// Reads and checks a solution file for the grid `mesh` was read from (readGridSnapshot): as many points
/// as the grid, positive density and pressure; the values per mesh vertex. Throws InputError naming the
/// file and the record or point. By extension, as `harley -is` reads one: `.csv` SU2's restart_flow.csv,
/// `.vtu` / `.vtk` point data (io/PointSolution.h, vtk/VtkSolutionReader.h), matched to the grid's points
/// by coordinates (InputError with the first grid point that has none); any other name a HARLEY solution.
std::shared_ptr<SolutionState> readSolutionFor(const DocumentView& mesh, const std::string& path);
/// The grid's points (mesh vertex i is grid point i) when `path` names a solution matched to them by
/// coordinates (.csv, .vtu, .vtk); empty for a HARLEY solution, which needs none.
std::vector<Point2> pointsToMatch(const DocumentView& mesh, const std::string& path);
/// The same for a grid of `gridPoints` points read as a mesh of `meshVertices` vertices, with the points
/// pointsToMatch gave (all a worker needs of the document); `observer` (may be null) follows the reading
/// and may cancel it (OperationCancelled).
std::shared_ptr<SolutionState> readSolutionFor(std::span<const Point2> gridPointCoordinates,
                                               std::size_t gridPoints, std::size_t meshVertices,
                                               const std::string& path, ProgressObserver* observer);

}  // namespace harley::ui
