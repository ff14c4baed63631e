// Fiduccia-Mattheyses refinement of one bisection on the cells near its cut, done on a hierarchy of coarsened
// graphs so that it can move whole stretches of the cut and not only its cells one by one (the multilevel
// refinement of Hendrickson-Leland and Karypis-Kumar, applied to a given bisection):
//  - the band: the cells within kBand steps of the cut may move; the rest of each side is one fixed anchor
//    vertex carrying its weight and its edges into the band;
//  - the band graph is coarsened by heavy-edge matching within each half (so every coarse graph carries the
//    same bisection and the same cut), FM runs on the boundary vertices of the coarsest graph, and the result
//    is projected back level by level, FM running again at each; the last run is on the cells themselves;
//  - such V-cycles repeat (matching in another order) while one lowers the cut by at least 0.5%;
//  - a graph of at most kWholeGraphLimit vertices that the band does not cover is refined whole as well, from
//    the same start, and the smaller of the two cuts kept: a cheaper cut may lie beyond the band;
//  - on such a graph (of a graph of at most kGrownStartsGraphLimit vertices), other starts are grown on
//  coarsened copies of it (InitialBisection.cpp: Karypis and
//    Kumar's multiple initial partitions), the best few refined whole the same way, and the smallest cut of
//    all kept: on the Walshaw graphs the Fiedler split's neighbourhood alone stayed 3-13% above the records.
// Each FM pass keeps the boundary vertices in gain buckets, moves each vertex at most once and is rolled back
// to its best point, so no level ever raises the cut or breaks the weight bound.
#include <algorithm>
#include <limits>
#include <numeric>

#include "partition/Bisection.h"
#include "partition/FmRefinement.h"
#include "partition/GraphCoarsening.h"
#include "partition/InitialBisection.h"

namespace harley {

namespace {

// How far from the cut (in steps of the dual graph) cells may move.
constexpr std::uint32_t kBand = 64;
// Graphs of at most this many vertices are also refined whole (no band), and the better cut kept.
constexpr std::uint32_t kWholeGraphLimit = 100000;
// At most this many V-cycles.
constexpr int kMaxCycles = 6;
// Graphs and sub-graphs of at most this many vertices get all the grown starts asked for; larger ones (up to
// kWholeGraphLimit) proportionally fewer, so that the effort per bisection stays about the same.
constexpr std::uint32_t kFullStartsLimit = 20000;
// Graphs of more vertices than this get no grown starts at all: their partitions take as long as before.
constexpr std::uint32_t kGrownStartsGraphLimit = 200000;

std::size_t refineInBand(const DualGraph& graph, std::span<const std::uint32_t> weight,
                         std::vector<std::uint8_t>& side, std::uint64_t maxWeight, std::uint32_t minCount,
                         int maxPasses, std::uint32_t bandSteps, bool* wholeGraph = nullptr) {
  const std::uint32_t n = graph.vertexCount();
  // The band: the cells within bandSteps of the cut (a multi-source breadth-first search from the cells
  // with a neighbour across). Only they may move; the rest of each side is one fixed anchor vertex.
  std::vector<std::uint32_t> distance(n, kNoId), queue;
  for (std::uint32_t v = 0; v < n; ++v)
    for (const std::uint32_t u : graph.neighbours(v))
      if (side[u] != side[v]) {
        distance[v] = 0;
        queue.push_back(v);
        break;
      }
  for (std::size_t h = 0; h < queue.size(); ++h) {
    const std::uint32_t v = queue[h];
    if (distance[v] == bandSteps) continue;
    for (const std::uint32_t u : graph.neighbours(v))
      if (distance[u] == kNoId) {
        distance[u] = distance[v] + 1;
        queue.push_back(u);
      }
  }
  std::sort(queue.begin(), queue.end());
  const std::vector<std::uint32_t>& band = queue;
  const std::uint32_t nb = static_cast<std::uint32_t>(band.size());
  const bool anchored = nb < n;
  if (wholeGraph) *wholeGraph = !anchored;
  std::vector<std::uint32_t> bandId(n, kNoId);
  for (std::uint32_t i = 0; i < nb; ++i) bandId[band[i]] = i;

  WeightedLevel fine;
  const std::uint32_t size = nb + (anchored ? 2 : 0);
  fine.offsets.assign(size + 1, 0);
  fine.weight.assign(size, 0);
  fine.count.assign(size, 0);
  fine.fixed.assign(size, 0);
  std::vector<std::uint8_t> fineSide(size);
  std::vector<std::uint32_t> toAnchor[2];  // band vertices joined to each anchor, with the edge weight
  std::vector<std::uint32_t> toAnchorWeight[2];
  for (std::uint32_t i = 0; i < nb; ++i) {
    const std::uint32_t v = band[i];
    fine.weight[i] = weight[v];
    fine.count[i] = 1;
    fineSide[i] = side[v];
    std::uint32_t across[2] = {0, 0};
    for (const std::uint32_t u : graph.neighbours(v)) {
      if (bandId[u] != kNoId) {
        fine.adjacency.push_back(bandId[u]);
        fine.edgeWeight.push_back(1);
      } else {
        ++across[side[u]];
      }
    }
    for (int a = 0; a < 2; ++a)
      if (across[a] > 0) {
        fine.adjacency.push_back(nb + a);
        fine.edgeWeight.push_back(across[a]);
        toAnchor[a].push_back(i);
        toAnchorWeight[a].push_back(across[a]);
      }
    fine.offsets[i + 1] = static_cast<std::uint32_t>(fine.adjacency.size());
  }
  if (anchored) {
    for (std::uint32_t v = 0; v < n; ++v)
      if (bandId[v] == kNoId) {
        fine.weight[nb + side[v]] += weight[v];
        fine.count[nb + side[v]] += 1;
      }
    for (int a = 0; a < 2; ++a) {
      fine.fixed[nb + a] = 1;
      fineSide[nb + a] = static_cast<std::uint8_t>(a);
      for (std::size_t k = 0; k < toAnchor[a].size(); ++k) {
        fine.adjacency.push_back(toAnchor[a][k]);
        fine.edgeWeight.push_back(toAnchorWeight[a][k]);
      }
      fine.offsets[nb + a + 1] = static_cast<std::uint32_t>(fine.adjacency.size());
    }
  }

  // The coarse vertices may weigh up to half the slack the bound leaves, so that they can still move.
  std::uint64_t sideWeight[2] = {0, 0}, heaviestCell = 0;
  for (std::uint32_t v = 0; v < n; ++v) {
    sideWeight[side[v]] += weight[v];
    heaviestCell = std::max<std::uint64_t>(heaviestCell, weight[v]);
  }
  const std::uint64_t heavier = std::max(sideWeight[0], sideWeight[1]);
  const std::uint64_t slack = maxWeight > heavier ? maxWeight - heavier : 0;
  const std::uint64_t cap = std::max(heaviestCell, slack / 2);

  // V-cycles: coarsen (each cycle matching in another scrambled order, about the current bisection), refine
  // back up; again while a cycle lowers the cut by at least 0.5%, at most kMaxCycles times.
  std::vector<WeightedLevel> levels;
  levels.push_back(std::move(fine));
  std::uint64_t cut = 0;
  for (int cycle = 0; cycle < kMaxCycles; ++cycle) {
    levels.resize(1);
    std::vector<std::vector<std::uint32_t>> coarseOf;
    std::vector<std::vector<std::uint8_t>> sides{fineSide};
    // Coarsen while it pays (at least 10% fewer vertices), down to about 100 vertices.
    while (levels.back().size() > 100) {
      std::vector<std::uint32_t> map;
      WeightedLevel next = coarsenByMatching(levels.back(), sides.back(), cap, map,
                                             std::uint64_t(cycle) * 0x9E3779B97F4A7C15ull);
      if (next.size() > 0.9 * levels.back().size()) break;
      std::vector<std::uint8_t> nextSide(next.size());
      for (std::uint32_t v = 0; v < levels.back().size(); ++v) nextSide[map[v]] = sides.back()[v];
      levels.push_back(std::move(next));
      coarseOf.push_back(std::move(map));
      sides.push_back(std::move(nextSide));
    }
    // Refine from the coarsest level up, projecting each result onto the level below.
    std::uint64_t after = 0;
    for (std::size_t l = levels.size(); l-- > 0;) {
      after = fmRefine(levels[l], sides[l], maxWeight, minCount, maxPasses);
      if (l > 0)
        for (std::uint32_t v = 0; v < levels[l - 1].size(); ++v)
          sides[l - 1][v] = sides[l][coarseOf[l - 1][v]];
    }
    const std::uint64_t before = cycle == 0 ? std::numeric_limits<std::uint64_t>::max() : cut;
    fineSide = std::move(sides[0]);
    cut = after;
    if (cycle > 0 && 200 * (before - after) < before) break;
  }
  for (std::uint32_t i = 0; i < nb; ++i) side[band[i]] = fineSide[i];
  return static_cast<std::size_t>(cut);
}

}  // namespace

int grownStartsFor(std::uint32_t graphVertices, std::uint32_t subGraphVertices, int starts) {
  if (starts <= 0 || graphVertices > kGrownStartsGraphLimit || subGraphVertices > kWholeGraphLimit) return 0;
  // A graph above kFullStartsLimit vertices gives each of its bisections proportionally fewer starts, so
  // that the starts cost a level of its recursion about what they cost a graph of that size; a sub-graph
  // above it fewer again.
  std::int64_t n = starts;
  if (graphVertices > kFullStartsLimit) n = n * kFullStartsLimit / graphVertices;
  if (subGraphVertices > kFullStartsLimit) n = n * kFullStartsLimit / subGraphVertices;
  return static_cast<int>(std::max<std::int64_t>(1, n));
}

std::size_t refineBisection(const DualGraph& graph, std::span<const std::uint32_t> weight,
                            std::vector<std::uint8_t>& side, std::uint64_t maxWeight, std::uint32_t minCount,
                            int grownStarts, int maxPasses) {
  // The band alone misses a cheaper cut farther away, such as a narrow neck beyond the band on a shape of
  // long spikes (PartitionHeldOutTest: 16 edges where the whole graph gives 8 and METIS 5). A small graph is
  // refined whole as well, from the same start, and the smaller cut kept.
  std::vector<std::uint8_t> whole;
  if (graph.vertexCount() <= kWholeGraphLimit) whole = side;
  bool bandIsWhole = false;
  const std::size_t inBand =
      refineInBand(graph, weight, side, maxWeight, minCount, maxPasses, kBand, &bandIsWhole);
  std::size_t best = inBand;
  if (!whole.empty() && !bandIsWhole) {
    const std::size_t wholeCut =
        refineInBand(graph, weight, whole, maxWeight, minCount, maxPasses, kNoId - 1);
    if (wholeCut < best) {
      side = std::move(whole);
      best = wholeCut;
    }
  }
  // Other starts grown on coarsened copies of the graph (InitialBisection.h); the best few of them go
  // through the same refinement, and the smallest cut of all is kept (the given start's on a tie).
  if (grownStarts > 0) {
    const int keep = (grownStarts + 7) / 8;
    for (GrownBisection& g :
         grownBisections(graph, weight, maxWeight, minCount, grownStarts, keep, maxPasses)) {
      const std::size_t cut = refineInBand(graph, weight, g.side, maxWeight, minCount, maxPasses, kNoId - 1);
      if (cut < best) {
        side = std::move(g.side);
        best = cut;
      }
    }
  }
  return best;
}

}  // namespace harley
