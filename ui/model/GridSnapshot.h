#pragma once
/// \file GridSnapshot.h
/// A grid file and its solution file read into the document's form, the one way File > Open grid, File >
/// Open solution and the autosave recovery read them.

#include <memory>
#include <string>

#include "model/Document.h"
#include "util/Progress.h"

namespace harley::ui {

/// Reads a grid file as a domain (domainFromGrid): its curves, and mesh vertex i is grid point i
/// (gridPointCount is the grid's point count, so a solution for the grid can be opened on it). Throws
/// InputError for a malformed file and GeometryError for cells that do not make a triangulation. An
/// observer follows the reading and may cancel it (OperationCancelled).
DocumentCopy readGridSnapshot(const std::string& path, ProgressObserver* observer = nullptr);

/// Reads and checks a solution file for the grid `mesh` was read from (readGridSnapshot): as many points
/// as the grid, positive density and pressure; the values per mesh vertex. Throws InputError naming the
/// file and the record or point.
std::shared_ptr<SolutionState> readSolutionFor(const DocumentView& mesh, const std::string& path);
/// The same for a grid of `gridPoints` points read as a mesh of `meshVertices` vertices (all a worker needs
/// of the document); `observer` (may be null) follows the reading and may cancel it (OperationCancelled).
std::shared_ptr<SolutionState> readSolutionFor(std::size_t gridPoints, std::size_t meshVertices,
                                               const std::string& path, ProgressObserver* observer);

}  // namespace harley::ui
