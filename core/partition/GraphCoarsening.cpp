#include "partition/GraphCoarsening.h"

#include <numeric>
#include <utility>

#include "util/Ids.h"

namespace harley {

// One round of heavy-edge matching within each side; vertices whose merged weight would pass `cap` stay
// single. Fills `coarseOf` and returns the coarse level (edge weights summed, no self-loops).
WeightedLevel coarsenByMatching(const WeightedLevel& g, const std::vector<std::uint8_t>& side,
                                std::uint64_t cap, std::vector<std::uint32_t>& coarseOf, std::uint64_t seed) {
  const std::uint32_t n = g.size();
  // A fixed scrambled visiting order (the same on every run) matches better than the id order.
  std::vector<std::uint32_t> visit(n);
  std::iota(visit.begin(), visit.end(), 0u);
  std::uint64_t state = 0x2545F4914F6CDD1Dull + seed;
  for (std::uint32_t i = n; i > 1; --i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    std::swap(visit[i - 1], visit[(state >> 33) % i]);
  }
  coarseOf.assign(n, kNoId);
  std::uint32_t coarse = 0;
  for (const std::uint32_t v : visit) {
    if (coarseOf[v] != kNoId) continue;
    std::uint32_t mate = kNoId, mateWeight = 0;
    for (std::uint32_t k = g.offsets[v]; k < g.offsets[v + 1] && !g.fixed[v]; ++k) {
      const std::uint32_t u = g.adjacency[k];
      if (coarseOf[u] != kNoId || g.fixed[u] || side[u] != side[v] || g.weight[u] + g.weight[v] > cap)
        continue;
      if (mate == kNoId || g.edgeWeight[k] > mateWeight ||
          (g.edgeWeight[k] == mateWeight && g.weight[u] < g.weight[mate])) {
        mate = u;
        mateWeight = g.edgeWeight[k];
      }
    }
    coarseOf[v] = coarse;
    if (mate != kNoId) coarseOf[mate] = coarse;
    ++coarse;
  }
  // Members of each coarse vertex, then its merged adjacency.
  std::vector<std::uint32_t> first(coarse + 1, 0), members(n);
  for (std::uint32_t v = 0; v < n; ++v) ++first[coarseOf[v] + 1];
  for (std::uint32_t c = 0; c < coarse; ++c) first[c + 1] += first[c];
  {
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (std::uint32_t v = 0; v < n; ++v) members[fill[coarseOf[v]]++] = v;
  }
  WeightedLevel c;
  c.offsets.assign(coarse + 1, 0);
  c.weight.assign(coarse, 0);
  c.count.assign(coarse, 0);
  c.fixed.assign(coarse, 0);
  c.adjacency.reserve(g.adjacency.size() / 2);
  c.edgeWeight.reserve(g.adjacency.size() / 2);
  std::vector<std::uint32_t> slot(coarse, kNoId);
  for (std::uint32_t cv = 0; cv < coarse; ++cv) {
    const std::size_t rowStart = c.adjacency.size();
    for (std::uint32_t i = first[cv]; i < first[cv + 1]; ++i) {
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
