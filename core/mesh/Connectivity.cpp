#include "mesh/Connectivity.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <vector>

#include "util/Parallel.h"

namespace harley {

EdgeRef findEdge(const Mesh& mesh, VertexId u, VertexId w) {
  EdgeRef found;
  forEachTriangleAround(mesh, u, [&](TriangleId t, int k) {
    if (mesh.triangle(t).v[next3(k)] == w) found = {t, prev3(k)};
  });
  return found;
}

namespace {

// Below this many triangle slots the flood fill runs on one thread.
constexpr std::size_t kParallelFloodSlots = std::size_t{1} << 17;
// Owner labels are bytes: at most this many fills at once.
constexpr std::size_t kMaxFloods = 8;

// The flood fill on `floods` threads at once: fill k starts from the first cell at or after an even share
// of the slots (fill 0 from the first cell) and claims cells with its label; a cell claimed by another
// fill is not entered but records that the two met. Every fill enters every neighbour of every cell it
// claims unless another fill holds it, so the cells claimed by fills that meet, directly or through
// others, are exactly the components of their starts: the reached cells are those of the fills that meet
// fill 0's.
std::size_t reachedInParallel(const Mesh& mesh, std::size_t floods) {
  const std::size_t slots = mesh.triangleSlotCount();
  std::vector<std::atomic<std::uint8_t>> owner(slots);
  std::vector<std::size_t> claimed(floods, 0);
  std::vector<std::vector<char>> met(floods, std::vector<char>(floods, 0));
  runParts(floods, [&](std::size_t k) {
    const auto label = static_cast<std::uint8_t>(k + 1);
    std::vector<TriangleId> stack;
    // Claims t for fill k, or records the fill that holds it.
    const auto claim = [&](TriangleId t) {
      std::uint8_t expected = owner[t].load(std::memory_order_relaxed);
      if (expected == 0 && owner[t].compare_exchange_strong(expected, label, std::memory_order_relaxed)) {
        ++claimed[k];
        stack.push_back(t);
      } else if (expected != label) {
        met[k][expected - 1] = 1;
      }
    };
    TriangleId start = static_cast<TriangleId>(partBegin(slots, floods, k));
    while (start < slots && !mesh.isCell(start)) ++start;
    if (start == slots) return;
    claim(start);
    while (!stack.empty()) {
      const TriangleId t = stack.back();
      stack.pop_back();
      for (TriangleId u : mesh.triangle(t).n)
        if (mesh.isCell(u)) claim(u);
    }
  });
  // The fills joined to fill 0 through meetings (met is symmetric in effect: either side may record it).
  std::vector<char> joined(floods, 0);
  joined[0] = 1;
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t a = 0; a < floods; ++a)
      for (std::size_t b = 0; b < floods; ++b)
        if ((met[a][b] || met[b][a]) && joined[a] != joined[b]) {
          joined[a] = joined[b] = 1;
          grew = true;
        }
  }
  std::size_t reached = 0;
  for (std::size_t k = 0; k < floods; ++k) reached += joined[k] ? claimed[k] : 0;
  return reached;
}

// The cells in the component of `start` (a cell) on one thread: the components joined in one pass in slot
// order (union-find with path halving, the smaller slot the root), each cell's triangle read once and in
// order, where a walk from cell to cell reads each one three times in the walk's scattered order (about 30%
// faster on a 10^6-point cloud). A slot that is not a cell has no parent (kNoId); a neighbour across an
// edge is joined from the later of the two slots, when both are known.
std::size_t reachedFrom(const Mesh& mesh, TriangleId start) {
  const std::size_t slots = mesh.triangleSlotCount();
  std::vector<TriangleId> parent(slots);
  const auto root = [&](TriangleId x) {
    while (parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  };
  for (TriangleId t = 0; t < slots; ++t) {
    if (!mesh.isCell(t)) {
      parent[t] = kNoId;
      continue;
    }
    parent[t] = t;
    for (TriangleId u : mesh.triangle(t).n) {
      if (u >= t || parent[u] == kNoId) continue;  // a later slot (or none) joins from its own side
      const TriangleId a = root(t), b = root(u);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  const TriangleId component = root(start);
  std::size_t reached = 0;
  for (TriangleId t = 0; t < slots; ++t) reached += parent[t] != kNoId && root(t) == component ? 1 : 0;
  return reached;
}

// Whether some triangle is outside the domain. When none is, the cells are all the real triangles, which
// triangulate the convex hull of the vertices (the mesh's invariant, Mesh::isValid): a disc, whose
// triangles are all joined across edges, so every cell is reachable and no fill is needed (a point cloud's
// mesh, 38 ms of fill on 10^6 points).
bool anyOutside(const Mesh& mesh) {
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
    if (mesh.isOutside(t)) return true;
  return false;
}

}  // namespace

std::size_t unreachableCellCount(const Mesh& mesh) { return unreachableCellCount(mesh, threadCount()); }

std::size_t unreachableCellCount(const Mesh& mesh, unsigned threads) {
  const std::size_t slots = mesh.triangleSlotCount();
  if (!anyOutside(mesh)) return 0;
  TriangleId start = 0;
  while (start < slots && !mesh.isCell(start)) ++start;
  if (start == slots) return 0;
  const std::size_t floods = std::min<std::size_t>(threads, kMaxFloods);
  if (floods > 1 && slots >= kParallelFloodSlots) return mesh.cellCount() - reachedInParallel(mesh, floods);
  return mesh.cellCount() - reachedFrom(mesh, start);
}

std::vector<bool> cellVertexFlags(const Mesh& mesh) {
  std::vector<bool> used(mesh.vertexCount(), false);
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
    if (mesh.isCell(t))
      for (const VertexId v : mesh.triangle(t).v) used[v] = true;
  return used;
}

}  // namespace harley
