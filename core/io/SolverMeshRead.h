#pragma once
/// \file SolverMeshRead.h
/// A mesh made elsewhere as its reader returns it (SU2, Gmsh): the SolverMesh and where each of its parts
/// stands in the file, so the checks made after reading (pipeline/SolverMeshInput.h: orientation, closed
/// boundary chains) can name the file and line.

#include <cstddef>
#include <string>
#include <vector>

#include "io/SolverMesh.h"

namespace harley {

/// A mesh as a file holds it, with the line of each triangle and boundary edge for messages about them.
struct SolverMeshRead {
  SolverMesh mesh;
  std::vector<std::size_t> triangleLines;
  std::vector<std::size_t> boundaryLines;
  /// The line of each marker's name (MARKER_TAG=, $PhysicalNames), for messages about a whole marker.
  std::vector<std::size_t> markerLines;
  std::string fileName;
};

}  // namespace harley
