#pragma once
/// \file DualGraph.h
/// The dual graph of a grid's cells (manual 2.2: the graph the partitioners 2-colour): one vertex per cell
/// in grid cell order, two cells joined when they share an interior edge. Compressed rows (CSR), built once;
/// the recursive bisection works on sub-graphs of the same form with local ids.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "geometry/Point.h"
#include "io/Grid.h"
#include "mesh/Mesh.h"

namespace harley {

/// An undirected graph in compressed rows: the neighbours of vertex v are
/// adjacency[offsets[v] .. offsets[v+1]), ascending, no self-loops, no repeats; every edge is stored from
/// both ends.
struct DualGraph {
  std::vector<std::uint32_t> offsets{0};
  std::vector<std::uint32_t> adjacency;

  std::uint32_t vertexCount() const { return static_cast<std::uint32_t>(offsets.size() - 1); }
  std::size_t edgeCount() const { return adjacency.size() / 2; }
  std::uint32_t degree(std::uint32_t v) const { return offsets[v + 1] - offsets[v]; }
  std::span<const std::uint32_t> neighbours(std::uint32_t v) const {
    return {adjacency.data() + offsets[v], adjacency.data() + offsets[v + 1]};
  }
};

/// The cells' dual graph in grid cell order (cell c of the grid is vertex c). Throws GeometryError for an
/// edge that names a cell out of range or the same cell on both sides.
DualGraph dualGraph(const Grid& grid);

/// Builds a graph from an edge list (pairs of vertices < vertexCount; repeats and self-loops are dropped).
DualGraph graphFromEdges(std::uint32_t vertexCount, std::span<const std::array<std::uint32_t, 2>> edges);

/// What a part's load is measured in.
enum class PartitionBalance {
  /// Every cell weighs 1 (the manual's cell-wise balance; the default).
  Cells,
  /// Every mesh edge weighs 1, shared evenly by the cells beside it: a cell weighs 2 per boundary edge and 1
  /// per interior edge (in half edges, so weights stay integers and the total is twice the edge count).
  /// This is the load of an edge-based solver (manual 2.2: "edgewise balancing is more appropriate").
  Edges,
};

/// The weight of every cell under `balance` (see PartitionBalance).
std::vector<std::uint32_t> cellWeights(const Grid& grid, PartitionBalance balance);

/// The centroid of every cell, from the cells' corners (gridCellCorners).
std::vector<Point2> cellCentroids(const Grid& grid, std::span<const std::array<VertexId, 3>> corners);

/// The number of graph edges whose ends lie in different parts.
std::size_t cutEdges(const DualGraph& graph, std::span<const std::uint32_t> part);

/// The connected components of `graph`: component[v] in 0..count-1, numbered in the order of their
/// smallest vertex. Returns the count.
std::uint32_t connectedComponents(const DualGraph& graph, std::vector<std::uint32_t>& component);

}  // namespace harley
