// Multiple initial bisections grown on a coarsened graph (Karypis and Kumar): one hierarchy of heavy-edge
// matchings of the whole graph, several greedy growths at its coarsest level, FM on the way back up.
#include "partition/InitialBisection.h"

#include <algorithm>
#include <queue>
#include <utility>

#include "partition/FmRefinement.h"
#include "partition/GraphCoarsening.h"
#include "util/Ids.h"

namespace harley {

namespace {

// Coarsen down to about this many vertices.
constexpr std::uint32_t kCoarsest = 100;
// A coarsest level larger than this (the weights leave no room to merge) grows nothing.
constexpr std::uint32_t kLargestCoarsest = 4000;
// Bisections grown on each hierarchy.
constexpr int kStartsPerHierarchy = 8;

// The next value of a fixed pseudo-random sequence (a 64-bit LCG's high bits).
std::uint32_t nextRandom(std::uint64_t& state) {
  state = state * 6364136223846793005ull + 1442695040888963407ull;
  return static_cast<std::uint32_t>(state >> 33);
}

// Greedy graph growing from `seed`: side 0 takes the frontier vertex whose move adds the least cut weight
// (the largest gain) while it is lighter than half the total and the vertex fits under maxWeight; a frontier
// that runs dry starts again from the lowest vertex still on side 1. Returns false if the result misses the
// bound or the minimum count.
bool grow(const WeightedLevel& g, std::uint32_t seed, std::uint64_t maxWeight, std::uint32_t minCount,
          std::vector<std::uint8_t>& side) {
  const std::uint32_t n = g.size();
  side.assign(n, 1);
  std::uint64_t total = 0, grown = 0, grownCount = 0, totalCount = 0;
  for (std::uint32_t v = 0; v < n; ++v) total += g.weight[v], totalCount += g.count[v];
  // gain[v] for v on side 1: (edge weight to side 0) - (edge weight to side 1).
  std::vector<std::int64_t> gain(n, 0);
  for (std::uint32_t v = 0; v < n; ++v)
    for (std::uint32_t k = g.offsets[v]; k < g.offsets[v + 1]; ++k) gain[v] -= g.edgeWeight[k];
  // Lazy max-heap of (gain, -id); stale entries are skipped.
  std::priority_queue<std::pair<std::int64_t, std::int64_t>> frontier;
  std::uint32_t lowest = 0;
  frontier.push({gain[seed], -std::int64_t(seed)});
  while (2 * grown < total) {
    std::uint32_t v = kNoId;
    while (!frontier.empty()) {
      const auto [gv, negId] = frontier.top();
      frontier.pop();
      const auto u = static_cast<std::uint32_t>(-negId);
      if (side[u] == 1 && gain[u] == gv && grown + g.weight[u] <= maxWeight) {
        v = u;
        break;
      }
    }
    if (v == kNoId) {
      while (lowest < n && (side[lowest] == 0 || grown + g.weight[lowest] > maxWeight)) ++lowest;
      if (lowest == n) break;
      v = lowest;
    }
    side[v] = 0;
    grown += g.weight[v];
    grownCount += g.count[v];
    for (std::uint32_t k = g.offsets[v]; k < g.offsets[v + 1]; ++k) {
      const std::uint32_t u = g.adjacency[k];
      if (side[u] == 0) continue;
      gain[u] += 2 * std::int64_t(g.edgeWeight[k]);
      frontier.push({gain[u], -std::int64_t(u)});
    }
  }
  return grown <= maxWeight && total - grown <= maxWeight && grownCount >= minCount &&
         totalCount - grownCount >= minCount;
}

}  // namespace

std::vector<GrownBisection> grownBisections(const DualGraph& graph, std::span<const std::uint32_t> weight,
                                            std::uint64_t maxWeight, std::uint32_t minCount, int starts,
                                            int keep, int maxPasses) {
  const std::uint32_t n = graph.vertexCount();
  std::vector<GrownBisection> result;
  if (n < 2 || starts <= 0 || keep <= 0) return result;
  std::uint64_t total = 0, heaviest = 0;
  for (const std::uint32_t w : weight) total += w, heaviest = std::max<std::uint64_t>(heaviest, w);
  const std::uint64_t half = (total + 1) / 2;
  if (maxWeight < half) return result;
  const std::uint64_t cap = std::max(heaviest, (maxWeight - half) / 2);

  std::vector<WeightedLevel> levels(1);
  levels[0].offsets.assign(graph.offsets.begin(), graph.offsets.end());
  levels[0].adjacency.assign(graph.adjacency.begin(), graph.adjacency.end());
  levels[0].edgeWeight.assign(graph.adjacency.size(), 1);
  levels[0].weight.assign(weight.begin(), weight.end());
  levels[0].count.assign(n, 1);
  levels[0].fixed.assign(n, 0);
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  // Each hierarchy (a matching in its own visiting order) grows kStartsPerHierarchy bisections.
  for (int first = 0; first < starts; first += kStartsPerHierarchy) {
    levels.resize(1);
    std::vector<std::vector<std::uint32_t>> coarseOf;
    while (levels.back().size() > kCoarsest) {
      std::vector<std::uint32_t> map;
      const std::vector<std::uint8_t> oneSide(levels.back().size(), 0);
      WeightedLevel next = coarsenByMatching(levels.back(), oneSide, cap, map, nextRandom(state));
      if (next.size() > 0.9 * levels.back().size()) break;
      levels.push_back(std::move(next));
      coarseOf.push_back(std::move(map));
    }
    const WeightedLevel& coarsest = levels.back();
    if (coarsest.size() > kLargestCoarsest) break;  // the next hierarchy would be no coarser
    for (int s = first; s < std::min(starts, first + kStartsPerHierarchy); ++s) {
      std::vector<std::uint8_t> side;
      if (!grow(coarsest, nextRandom(state) % coarsest.size(), maxWeight, minCount, side)) continue;
      std::uint64_t cut = 0;
      for (std::size_t l = levels.size(); l-- > 0;) {
        cut = fmRefine(levels[l], side, maxWeight, minCount, maxPasses);
        if (l > 0) {
          std::vector<std::uint8_t> below(levels[l - 1].size());
          for (std::uint32_t v = 0; v < below.size(); ++v) below[v] = side[coarseOf[l - 1][v]];
          side = std::move(below);
        }
      }
      result.push_back({std::move(side), cut});
    }
  }
  std::stable_sort(result.begin(), result.end(),
                   [](const GrownBisection& a, const GrownBisection& b) { return a.cut < b.cut; });
  if (result.size() > static_cast<std::size_t>(keep)) result.resize(keep);
  return result;
}

}  // namespace harley
