#include "partition/GraphCoarsening.h"

#include <algorithm>
#include <numeric>
#include <utility>

#include "util/Ids.h"

namespace harley {

namespace {

// Levels of more vertices than kScrambledWhole are visited block by block in their numbering (which follows
// the cells' Hilbert order, and the coarse levels keep it), in a scrambled order within each block of
// kVisitBlock, and their coarse vertices are numbered in the fine order: a scrambled order over the whole of
// a 10^6-vertex level cost a cache miss per vertex, and numbering the coarse level in it scattered every
// level below (issue 20). Smaller levels keep the scrambled order over the whole level and the coarse
// vertices numbered as they are visited: in the fine order at every level, matchings stalled at a few
// thousand vertices (removing 10% of the vertices where the scrambled order removes 45%). Measured on the
// square's dual graph into 16 parts (docs/performance.md, "Multilevel spectral, third round"): a threshold
// of 2^16 instead of 2^14 cost 0.45 s of 3.5 at 10^6 cells; blocks of 64, 512 and 1024 cut 8168, 8165 and
// 8068 edges summed over 3 x 10^5, 6 x 10^5 and 10^6 cells (the old scrambled order 8087), differences
// within the 1-2% that another seed of the same order makes.
constexpr std::uint32_t kScrambledWhole = 1u << 14;
constexpr std::uint32_t kVisitBlock = 1024;

// The visiting order: a fixed scramble (the same on every run) within blocks of `block` vertices.
std::vector<std::uint32_t> visitingOrder(std::uint32_t n, std::uint32_t block, std::uint64_t seed) {
  std::vector<std::uint32_t> visit(n);
  std::iota(visit.begin(), visit.end(), 0u);
  std::uint64_t state = 0x2545F4914F6CDD1Dull + seed;
  for (std::uint32_t start = 0; start < n; start += block) {
    const std::uint32_t size = std::min(block, n - start);
    for (std::uint32_t i = size; i > 1; --i) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      std::swap(visit[start + i - 1], visit[start + (state >> 33) % i]);
    }
  }
  return visit;
}

// Heavy-edge matching in the visiting order: mate[v] is v's partner, v itself when it stays single.
std::vector<std::uint32_t> heavyEdgeMatching(const WeightedLevel& g, const std::vector<std::uint8_t>& side,
                                             std::uint64_t cap, const std::vector<std::uint32_t>& visit) {
  std::vector<std::uint32_t> mate(g.size(), kNoId);
  for (const std::uint32_t v : visit) {
    if (mate[v] != kNoId) continue;
    std::uint32_t best = v, bestWeight = 0;
    for (std::uint32_t k = g.offsets[v]; k < g.offsets[v + 1] && !g.fixed[v]; ++k) {
      const std::uint32_t u = g.adjacency[k];
      if (mate[u] != kNoId || g.fixed[u] || side[u] != side[v] || g.weight[u] + g.weight[v] > cap) continue;
      if (best == v || g.edgeWeight[k] > bestWeight ||
          (g.edgeWeight[k] == bestWeight && g.weight[u] < g.weight[best])) {
        best = u;
        bestWeight = g.edgeWeight[k];
      }
    }
    mate[v] = best;
    mate[best] = v;
  }
  return mate;
}

}  // namespace

WeightedLevel coarsenByMatching(const WeightedLevel& g, const std::vector<std::uint8_t>& side,
                                std::uint64_t cap, std::vector<std::uint32_t>& coarseOf, std::uint64_t seed) {
  const std::uint32_t n = g.size();
  const bool local = n > kScrambledWhole;
  std::vector<std::uint32_t> visit = visitingOrder(n, local ? kVisitBlock : n, seed);
  const std::vector<std::uint32_t> mate = heavyEdgeMatching(g, side, cap, visit);
  // Coarse vertex c stands for fine vertices low[c] and mate[low[c]] (low[c] itself when single), low[c]
  // the smaller; numbered in the fine order on large levels, in the visiting order on small ones.
  if (local) std::iota(visit.begin(), visit.end(), 0u);
  coarseOf.assign(n, kNoId);
  std::vector<std::uint32_t> low;
  low.reserve(n / 2 + 1);
  for (const std::uint32_t v : visit) {
    if (coarseOf[v] != kNoId) continue;
    coarseOf[v] = coarseOf[mate[v]] = static_cast<std::uint32_t>(low.size());
    low.push_back(std::min(v, mate[v]));
  }
  visit = {};
  const std::uint32_t coarse = static_cast<std::uint32_t>(low.size());
  // Each coarse vertex's merged adjacency, its members taken in ascending order.
  WeightedLevel c;
  c.offsets.assign(coarse + 1, 0);
  c.weight.assign(coarse, 0);
  c.count.assign(coarse, 0);
  c.fixed.assign(coarse, 0);
  // A coarse level keeps 0.58-0.69 of the fine level's entries on the dual graphs of triangulations (half
  // of them was too few: the rows were copied on the way).
  c.adjacency.reserve(g.adjacency.size() / 4 * 3);
  c.edgeWeight.reserve(g.adjacency.size() / 4 * 3);
  std::vector<std::uint32_t> slot(coarse, kNoId);
  for (std::uint32_t cv = 0; cv < coarse; ++cv) {
    const std::size_t rowStart = c.adjacency.size();
    const std::uint32_t members[2] = {low[cv], mate[low[cv]]};
    for (int i = 0; i < (members[1] == members[0] ? 1 : 2); ++i) {
      const std::uint32_t v = members[i];
      c.weight[cv] += g.weight[v];
      c.count[cv] += g.count[v];
      c.fixed[cv] |= g.fixed[v];
      for (std::uint32_t k = g.offsets[v]; k < g.offsets[v + 1]; ++k) {
        const std::uint32_t cu = coarseOf[g.adjacency[k]];
        if (cu == cv) continue;
        if (slot[cu] == kNoId) {
          slot[cu] = static_cast<std::uint32_t>(c.adjacency.size());
          c.adjacency.push_back(cu);
          c.edgeWeight.push_back(0);
        }
        c.edgeWeight[slot[cu]] += g.edgeWeight[k];
      }
    }
    for (std::size_t k = rowStart; k < c.adjacency.size(); ++k) slot[c.adjacency[k]] = kNoId;
    c.offsets[cv + 1] = static_cast<std::uint32_t>(c.adjacency.size());
  }
  return c;
}

}  // namespace harley
