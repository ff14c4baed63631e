// Fiduccia-Mattheyses passes over the boundary of a two-way split of one weighted level: the one FM of the
// partitioners (cut refinement's V-cycles, the grown starts of InitialBisection.cpp).
#include "partition/FmRefinement.h"

#include <algorithm>
#include <utility>

#include "util/Ids.h"

namespace harley {

namespace {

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

}  // namespace

// Each pass costs in proportion to the boundary, not to the level's size: the boundary list is kept up to
// date by the moves.
std::uint64_t fmRefine(const WeightedLevel& g, std::vector<std::uint8_t>& side, std::uint64_t maxWeight,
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

}  // namespace harley
