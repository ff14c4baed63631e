#pragma once
/// \file SolverMesh.h
/// A triangle mesh as the solver formats hold it (issue 18): points, counter-clockwise triangles and the
/// boundary edges, each with its marker. Plain data of the file layer, 0-based, every point used by a
/// triangle (the writers write exactly these numbers). The SU2, Gmsh, CGNS, OpenFOAM, Medit and Triangle
/// writers take it; the readers of meshes made elsewhere return it. The pipeline makes it from a domain's
/// grid (pipeline/SolverMeshOutput.h), in the grid's numbering.

#include <array>
#include <cstdint>
#include <vector>

#include "geometry/Point.h"
#include "io/Markers.h"

namespace harley {

struct BoundaryEdge {
  /// From a to b with the domain on the left (the grid file's boundary order).
  std::uint32_t a = 0, b = 0;
  /// Index into SolverMesh::markers (= the curve, 0-based).
  std::uint32_t marker = 0;

  bool operator==(const BoundaryEdge&) const = default;
};

struct SolverMesh {
  std::vector<Point2> points;
  /// Corners counter-clockwise.
  std::vector<std::array<std::uint32_t, 3>> triangles;
  /// Every boundary edge once, grouped by marker in marker order, each group in boundary order.
  std::vector<BoundaryEdge> boundary;
  /// One per curve; boundary edges name them by index.
  std::vector<Marker> markers;
};

}  // namespace harley
