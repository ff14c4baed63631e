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
//    the same start, and the smaller of the two cuts kept: a cheaper cut may lie beyond the band.
// Each FM pass keeps the boundary vertices in gain buckets, moves each vertex at most once and is rolled back
// to its best point, so no level ever raises the cut or breaks the weight bound.
#include <algorithm>
#include <limits>
#include <numeric>

#include "partition/Bisection.h"
#include "partition/GraphCoarsening.h"

namespace harley {

namespace {

// How far from the cut (in steps of the dual graph) cells may move.
constexpr std::uint32_t kBand = 64;
// Graphs of at most this many vertices are also refined whole (no band), and the better cut kept.
constexpr std::uint32_t kWholeGraphLimit = 100000;
// At most this many V-cycles.
constexpr int kMaxCycles = 6;

// Vertices of one side by gain, each bucket a doubly linked list (last in, first out). The per-vertex arrays
// are shared by both sides and live as long as the level; only the buckets are reset between passes.
class GainBuckets {
 public:
  GainBuckets(std::int64_t maxGain, std::vector<std::uint32_t>& next, std::vector<std::uint32_t>& prev,
              std::vector<std::int64_t>& gainOf)
      : maxGain_(maxGain),
        heads_(static_cast<std::size_t>(2 * maxGain + 1), kNoId),
        next_(next),
        prev_(prev),
        gainOf_(gainOf) {}

  void insert(std::uint32_t v, std::int64_t gain) {
    const std::int64_t b = gain + maxGain_;
    gainOf_[v] = gain;
    prev_[v] = kNoId;
    next_[v] = heads_[b];
    if (heads_[b] != kNoId) prev_[heads_[b]] = v;
    heads_[b] = v;
    top_ = std::max(top_, b);
  }
  void erase(std::uint32_t v) {
    const std::int64_t b = gainOf_[v] + maxGain_;
    if (prev_[v] != kNoId)
      next_[prev_[v]] = next_[v];
    else
      heads_[b] = next_[v];
    if (next_[v] != kNoId) prev_[next_[v]] = prev_[v];
  }
  /// The first vertex, best gain first, for which ok(v) holds; kNoId if none. Looks at a few vertices of
  /// each bucket from the best one down.
  template <class Ok>
  std::uint32_t best(Ok&& ok) {
    while (top_ >= 0 && heads_[top_] == kNoId) --top_;
    for (std::int64_t b = top_; b >= 0; --b) {
      int tries = 0;
      for (std::uint32_t v = heads_[b]; v != kNoId && tries < 8; v = next_[v], ++tries)
        if (ok(v)) return v;
    }
    return kNoId;
  }
  std::int64_t gain(std::uint32_t v) const { return gainOf_[v]; }

 private:
  std::int64_t maxGain_;
  std::int64_t top_ = -1;
  std::vector<std::uint32_t> heads_;
  std::vector<std::uint32_t>& next_;
  std::vector<std::uint32_t>& prev_;
  std::vector<std::int64_t>& gainOf_;
};

// FM passes on one level; returns the cut (sum of the weights of edges between the sides). Each pass costs
// in proportion to the boundary, not to the level's size: the boundary list is kept up to date by the moves.
std::uint64_t fm(const WeightedLevel& g, std::vector<std::uint8_t>& side, std::uint64_t maxWeight,
                 std::uint32_t minCount, int maxPasses) {
  const std::uint32_t n = g.size();
  std::int64_t maxGain = 0;
  std::uint64_t sideWeight[2] = {0, 0}, sideCount[2] = {0, 0};
  std::uint64_t cut = 0;
  // listed[v]: v is in `boundary` (a superset of the vertices with a neighbour across).
  std::vector<std::uint8_t> listed(n, 0);
  std::vector<std::uint32_t> boundary;
  for (std::uint32_t v = 0; v < n; ++v) {
    std::int64_t d = 0;
    bool across = false;
    for (std::uint32_t k = g.offsets[v]; k < g.offsets[v + 1]; ++k) {
      d += g.edgeWeight[k];
      if (side[g.adjacency[k]] != side[v]) {
        across = true;
        if (g.adjacency[k] > v) cut += g.edgeWeight[k];
      }
    }
    maxGain = std::max(maxGain, d);
    sideWeight[side[v]] += g.weight[v];
    sideCount[side[v]] += g.count[v];
    if (across && !g.fixed[v]) {
      listed[v] = 1;
      boundary.push_back(v);
    }
  }
  if (n < 2 || maxGain == 0 || boundary.empty()) return cut;

  std::vector<std::uint32_t> next(n), prev(n);
  std::vector<std::int64_t> gain(n, 0);
  std::vector<std::uint8_t> locked(n, 0), queued(n, 0);
  std::vector<std::uint32_t> moves;
  const auto external = [&](std::uint32_t v) {
    std::int64_t ext = 0, in = 0;
    for (std::uint32_t k = g.offsets[v]; k < g.offsets[v + 1]; ++k)
      (side[g.adjacency[k]] != side[v] ? ext : in) += g.edgeWeight[k];
    return std::pair{ext, in};
  };
  const auto spread = [&] {
    return sideWeight[0] > sideWeight[1] ? sideWeight[0] - sideWeight[1] : sideWeight[1] - sideWeight[0];
  };
  const auto move = [&](std::uint32_t v) {
    const int from = side[v], to = 1 - from;
    side[v] = static_cast<std::uint8_t>(to);
    sideWeight[from] -= g.weight[v];
    sideWeight[to] += g.weight[v];
    sideCount[from] -= g.count[v];
    sideCount[to] += g.count[v];
  };

  for (int pass = 0; pass < maxPasses; ++pass) {
    GainBuckets buckets[2] = {GainBuckets(maxGain, next, prev, gain), GainBuckets(maxGain, next, prev, gain)};
    // The boundary as it stands: drop the vertices no longer on it, queue the others by gain.
    std::size_t keep = 0;
    for (const std::uint32_t v : boundary) {
      const auto [ext, in] = external(v);
      if (ext == 0) {
        listed[v] = 0;
        continue;
      }
      boundary[keep++] = v;
      gain[v] = ext - in;
      buckets[side[v]].insert(v, gain[v]);
      queued[v] = 1;
    }
    boundary.resize(keep);
    moves.clear();
    const std::uint64_t startCut = cut;
    std::uint64_t bestCut = cut, bestSpread = spread();
    std::size_t bestMoves = 0;
    // A pass ends when no move is allowed or after this many moves in a row without a better cut.
    const std::size_t patience = 50 + boundary.size() / 8;
    while (moves.size() - bestMoves <= patience) {
      std::uint32_t pick[2];
      for (int s = 0; s < 2; ++s)
        pick[s] = buckets[s].best([&](std::uint32_t v) {
          return sideCount[s] >= minCount + g.count[v] && sideWeight[1 - s] + g.weight[v] <= maxWeight;
        });
      if (pick[0] == kNoId && pick[1] == kNoId) break;
      std::uint32_t v;
      if (pick[0] == kNoId || pick[1] == kNoId) {
        v = pick[0] == kNoId ? pick[1] : pick[0];
      } else {
        const std::int64_t g0 = buckets[0].gain(pick[0]), g1 = buckets[1].gain(pick[1]);
        // The better gain; on a tie, the move out of the heavier side.
        v = g0 > g1 ? pick[0] : g1 > g0 ? pick[1] : (sideWeight[0] >= sideWeight[1] ? pick[0] : pick[1]);
      }
      const int from = side[v];
      buckets[from].erase(v);
      queued[v] = 0;
      locked[v] = 1;
      cut = static_cast<std::uint64_t>(static_cast<std::int64_t>(cut) - gain[v]);
      move(v);
      gain[v] = -gain[v];
      moves.push_back(v);
      for (std::uint32_t k = g.offsets[v]; k < g.offsets[v + 1]; ++k) {
        const std::uint32_t u = g.adjacency[k];
        if (locked[u] || g.fixed[u]) continue;
        if (queued[u]) {
          buckets[side[u]].erase(u);
          queued[u] = 0;
        }
        // Its gain from scratch (a vertex first seen now has none kept).
        const auto [ext, in] = external(u);
        gain[u] = ext - in;
        if (ext > 0) {
          buckets[side[u]].insert(u, gain[u]);
          queued[u] = 1;
          if (!listed[u]) {
            listed[u] = 1;
            boundary.push_back(u);
          }
        }
      }
      const std::uint64_t sp = spread();
      if (cut < bestCut || (cut == bestCut && sp < bestSpread)) {
        bestCut = cut;
        bestSpread = sp;
        bestMoves = moves.size();
      }
    }
    for (const std::uint32_t v : boundary) queued[v] = 0;
    for (const std::uint32_t v : moves) locked[v] = 0;
    while (moves.size() > bestMoves) {
      move(moves.back());
      moves.pop_back();
    }
    cut = bestCut;
    if (bestCut >= startCut) break;
  }
  return cut;
}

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
      after = fm(levels[l], sides[l], maxWeight, minCount, maxPasses);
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

std::size_t refineBisection(const DualGraph& graph, std::span<const std::uint32_t> weight,
                            std::vector<std::uint8_t>& side, std::uint64_t maxWeight, std::uint32_t minCount,
                            int maxPasses) {
  // The band alone misses a cheaper cut farther away, such as a narrow neck beyond the band on a shape of
  // long spikes (PartitionHeldOutTest: 16 edges where the whole graph gives 8 and METIS 5). A small graph is
  // refined whole as well, from the same start, and the smaller cut kept.
  std::vector<std::uint8_t> whole;
  if (graph.vertexCount() <= kWholeGraphLimit) whole = side;
  bool bandIsWhole = false;
  const std::size_t inBand =
      refineInBand(graph, weight, side, maxWeight, minCount, maxPasses, kBand, &bandIsWhole);
  if (whole.empty() || bandIsWhole) return inBand;
  const std::size_t wholeCut = refineInBand(graph, weight, whole, maxWeight, minCount, maxPasses, kNoId - 1);
  if (wholeCut < inBand) {
    side = std::move(whole);
    return wholeCut;
  }
  return inBand;
}

}  // namespace harley
