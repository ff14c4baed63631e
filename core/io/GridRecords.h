#pragma once
/// \file GridRecords.h
/// The records of a HARLEY grid file (shared/guides/formats.md section 2) as writers put them, for the
/// writers that make a grid's records as they write them: writeGridFile from a Grid (io/GridFile.h), and
/// the grid written straight from a mesh and its numbering (mesh/MeshGridFile.h). Ids are 0-based here;
/// the file's are 1-based, with 0 for "no cell".

#include <cstddef>
#include <cstdint>
#include <span>

#include "geometry/Point.h"
#include "io/AtomicFile.h"

namespace harley {

struct GridCounts {
  std::size_t cells = 0, edges = 0, boundaryEdges = 0, points = 0;
};

/// "n_cells n_edges n_b_edges n_points".
void writeGridHeader(TextWriter& out, const GridCounts& counts);

/// "x y", 17 significant digits.
inline void writeGridPoint(TextWriter& out, const Point2& p) {
  out.writeReal(p.x);
  out.write(' ');
  out.writeReal(p.y);
  out.write('\n');
}

/// "a b" (an edge's cells, c1 c2, or its vertices, v1 v2), both 0-based; kNoId is written 0.
inline void writeGridIdPair(TextWriter& out, std::uint32_t a, std::uint32_t b) {
  // kNoId + 1 wraps to 0, the file's "no cell".
  out.writeInt(static_cast<std::uint32_t>(a + 1));
  out.write(' ');
  out.writeInt(static_cast<std::uint32_t>(b + 1));
  out.write('\n');
}

/// What follows the edges: b_e (the boundary edges' ids), b_bc (their curves, "bc 0 0"), ncurves and the
/// ncpts list (curveStart, 0-based first vertex of each curve and the boundary vertex count; empty: "1").
void writeGridBoundary(TextWriter& out, std::span<const std::uint32_t> boundaryEdges,
                       std::span<const std::uint32_t> boundaryCurve,
                       std::span<const std::uint32_t> curveStart);

}  // namespace harley
