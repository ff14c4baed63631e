#pragma once
/// \file Grid.h
/// The HARLEY grid (the `-o` output and `-ig` input) as it stands in a file, held in memory with 0-based ids.
/// The rules it obeys are those of shared/guides/formats.md section 2; GridConversion.h builds it from a Mesh
/// and back.

#include <array>
#include <cstdint>
#include <vector>

#include "geometry/Point.h"
#include "util/Ids.h"

namespace harley {

struct Grid {
  /// Number of cells; cells are identified 0..cellCount-1 (1..n in the file).
  std::uint32_t cellCount = 0;
  /// Vertex coordinates. Boundary vertices come first, curve by curve (see curveStart), then interior ones.
  std::vector<Point2> points;
  /// Edge e runs from edgeVertices[e][0] to edgeVertices[e][1] (0-based vertex ids).
  std::vector<std::array<std::uint32_t, 2>> edgeVertices;
  /// edgeCells[e][0] is the cell on the LEFT of the edge, [1] the one on its RIGHT; kNoId when none.
  std::vector<std::array<std::uint32_t, 2>> edgeCells;
  /// The boundary edges (0-based edge ids), curve by curve, each curve's edges in boundary order.
  std::vector<std::uint32_t> boundaryEdges;
  /// For each entry of boundaryEdges, its boundary curve number 1..ncurves (the file's b_bc).
  std::vector<std::uint32_t> boundaryCurve;
  /// curveStart[k] = first (0-based) vertex of curve k; it has ncurves+1 entries and the last one is the
  /// number of boundary vertices. Curve k owns vertices curveStart[k] .. curveStart[k+1]-1.
  std::vector<std::uint32_t> curveStart;

  std::size_t curveCount() const { return curveStart.empty() ? 0 : curveStart.size() - 1; }
};

}  // namespace harley
