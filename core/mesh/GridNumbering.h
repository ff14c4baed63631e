#pragma once
/// \file GridNumbering.h
/// How a mesh is numbered as a HARLEY grid (shared/guides/formats.md section 2), without the grid's arrays:
/// its points (the curves' vertices first, curve by curve in boundary order, then the other vertices of
/// cells in mesh order), its cells (the mesh's cells in slot order), its boundary edges (first, curve by
/// curve in boundary order, the domain on their left) and its interior edges (each once, from its cell
/// with the smaller slot, the cell on its left first, in slot order). gridFromNumbering
/// (mesh/GridConversion.h) makes the Grid of it; writeGridFileOfMesh (mesh/MeshGridFile.h) writes the same
/// file from it straight, without the grid's points and edges in memory.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/Mesh.h"

namespace harley {

/// A boundary edge in grid ids: from -> to with the domain (cell `cell`) on its left, on curve `curve`
/// (1-based, the file's b_bc).
struct GridBoundaryEdge {
  std::uint32_t from, to, cell, curve;
};

struct GridNumbering {
  /// The grid point of each mesh vertex; kNoId for a vertex of no cell (a domain's box corners).
  std::vector<std::uint32_t> pointOfVertex;
  /// The mesh vertex of each grid point.
  std::vector<VertexId> vertexOfPoint;
  /// The grid cell of each triangle slot; kNoId for a ghost or a triangle outside the domain.
  std::vector<std::uint32_t> cellOfSlot;
  std::uint32_t cellCount = 0;
  /// As Grid::curveStart: the first point of each curve, then the number of boundary points.
  std::vector<std::uint32_t> curveStart;
  std::vector<GridBoundaryEdge> boundary;
  /// The slots cut into interiorBefore.size() - 1 even parts (util/Parallel.h, partBegin):
  /// interiorBefore[k] interior edges have their smaller slot before part k; the last entry is their count.
  std::vector<std::size_t> interiorBefore{0};

  std::size_t interiorEdgeCount() const { return interiorBefore.back(); }
  std::size_t edgeCount() const { return boundary.size() + interiorEdgeCount(); }
  std::size_t curveCount() const { return curveStart.empty() ? 0 : curveStart.size() - 1; }
};

/// A triangulated point cloud's numbering: the convex hull is the one boundary curve (its vertices first,
/// counter-clockwise from the lexicographically smallest, collinear hull points included).
GridNumbering numberPointCloudGrid(const Mesh& mesh);

/// A domain's numbering: `curves[k]` lists curve k's vertices in boundary order with the domain on the
/// left (outer curve counter-clockwise, inner ones clockwise), the outer one last. Throws GeometryError when
/// a curve is not an edge chain of the mesh with cells on its left.
GridNumbering numberDomainGrid(const Mesh& mesh, const std::vector<std::vector<VertexId>>& curves);

/// Calls edge(t, i, from, to, left, right) for each interior edge whose smaller slot lies in [firstSlot,
/// lastSlot), in the grid's order: the edge opposite corner i of triangle t, its points and the cells on
/// its left and right in grid ids (a caller that uses only some of them does not pay for the others' reads).
template <class Edge>
void forEachInteriorEdge(const Mesh& mesh, const GridNumbering& numbering, std::size_t firstSlot,
                         std::size_t lastSlot, const Edge& edge) {
  const std::vector<std::uint32_t>& cellOf = numbering.cellOfSlot;
  const std::vector<std::uint32_t>& pointOf = numbering.pointOfVertex;
  for (std::size_t s = firstSlot; s < lastSlot; ++s) {
    const auto t = static_cast<TriangleId>(s);
    if (cellOf[t] == kNoId) continue;
    const Triangle& T = mesh.triangle(t);
    for (int i = 0; i < 3; ++i) {
      // A neighbour is a cell exactly when it has a cell number: one read of cellOf, which the edge needs
      // anyway, rather than the neighbour's triangle and flags.
      const TriangleId u = T.n[i];
      if (u <= t || u == kNoId || cellOf[u] == kNoId) continue;
      edge(t, i, pointOf[T.v[next3(i)]], pointOf[T.v[prev3(i)]], cellOf[t], cellOf[u]);
    }
  }
}

}  // namespace harley
