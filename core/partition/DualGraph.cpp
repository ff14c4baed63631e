#include "partition/DualGraph.h"

#include <algorithm>
#include <string>

#include "util/Errors.h"

namespace harley {

DualGraph graphFromEdges(std::uint32_t vertexCount, std::span<const std::array<std::uint32_t, 2>> edges) {
  DualGraph g;
  g.offsets.assign(std::size_t(vertexCount) + 1, 0);
  for (const auto& [a, b] : edges) {
    if (a == b) continue;
    ++g.offsets[a + 1];
    ++g.offsets[b + 1];
  }
  for (std::uint32_t v = 0; v < vertexCount; ++v) g.offsets[v + 1] += g.offsets[v];
  g.adjacency.resize(g.offsets.back());
  std::vector<std::uint32_t> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (const auto& [a, b] : edges) {
    if (a == b) continue;
    g.adjacency[fill[a]++] = b;
    g.adjacency[fill[b]++] = a;
  }
  // Sort each row and drop repeats, compacting in place.
  std::size_t write = 0;
  std::uint32_t rowStart = 0;
  for (std::uint32_t v = 0; v < vertexCount; ++v) {
    const auto first = g.adjacency.begin() + rowStart, last = g.adjacency.begin() + g.offsets[v + 1];
    std::sort(first, last);
    const auto end = std::unique(first, last);
    rowStart = g.offsets[v + 1];
    g.offsets[v] = static_cast<std::uint32_t>(write);
    for (auto it = first; it != end; ++it) g.adjacency[write++] = *it;
  }
  g.offsets[vertexCount] = static_cast<std::uint32_t>(write);
  g.adjacency.resize(write);
  g.adjacency.shrink_to_fit();
  return g;
}

DualGraph dualGraph(const Grid& grid) {
  std::vector<std::array<std::uint32_t, 2>> pairs;
  pairs.reserve(grid.edgeCells.size());
  for (std::size_t e = 0; e < grid.edgeCells.size(); ++e) {
    const auto [left, right] = grid.edgeCells[e];
    if (left == kNoId || right == kNoId) continue;
    if (left >= grid.cellCount || right >= grid.cellCount)
      throw GeometryError("edge " + std::to_string(e + 1) + " names a cell beyond the grid's " +
                          std::to_string(grid.cellCount));
    if (left == right)
      throw GeometryError("edge " + std::to_string(e + 1) + " has cell " + std::to_string(left + 1) +
                          " on both sides");
    pairs.push_back({left, right});
  }
  return graphFromEdges(grid.cellCount, pairs);
}

std::vector<std::uint32_t> cellWeights(const Grid& grid, PartitionBalance balance) {
  if (balance == PartitionBalance::Cells) return std::vector<std::uint32_t>(grid.cellCount, 1);
  std::vector<std::uint32_t> w(grid.cellCount, 0);
  for (const auto& [left, right] : grid.edgeCells) {
    const bool interior = left != kNoId && right != kNoId;
    for (const std::uint32_t c : {left, right})
      if (c != kNoId && c < grid.cellCount) w[c] += interior ? 1 : 2;
  }
  return w;
}

std::vector<Point2> cellCentroids(const Grid& grid, std::span<const std::array<VertexId, 3>> corners) {
  std::vector<Point2> c(corners.size());
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Point2 &a = grid.points[corners[k][0]], &b = grid.points[corners[k][1]],
                 &d = grid.points[corners[k][2]];
    c[k] = {(a.x + b.x + d.x) / 3.0, (a.y + b.y + d.y) / 3.0};
  }
  return c;
}

std::size_t cutEdges(const DualGraph& graph, std::span<const std::uint32_t> part) {
  std::size_t cut = 0;
  for (std::uint32_t v = 0; v < graph.vertexCount(); ++v)
    for (const std::uint32_t u : graph.neighbours(v))
      if (u > v && part[u] != part[v]) ++cut;
  return cut;
}

std::uint32_t connectedComponents(const DualGraph& graph, std::vector<std::uint32_t>& component) {
  const std::uint32_t n = graph.vertexCount();
  component.assign(n, kNoId);
  std::vector<std::uint32_t> stack;
  std::uint32_t count = 0;
  for (std::uint32_t s = 0; s < n; ++s) {
    if (component[s] != kNoId) continue;
    component[s] = count;
    stack.push_back(s);
    while (!stack.empty()) {
      const std::uint32_t v = stack.back();
      stack.pop_back();
      for (const std::uint32_t u : graph.neighbours(v))
        if (component[u] == kNoId) {
          component[u] = count;
          stack.push_back(u);
        }
    }
    ++count;
  }
  return count;
}

}  // namespace harley
