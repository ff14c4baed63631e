// Fiduccia-Mattheyses refinement of one bisection: boundary vertices in gain buckets, one move per vertex
// a pass, each pass rolled back to its best point.
#include <algorithm>
#include <cstdlib>

#include "partition/Bisection.h"

namespace harley {

namespace {

// Vertices of one side by gain, each bucket a doubly linked list (last in, first out).
class GainBuckets {
 public:
  GainBuckets(std::uint32_t n, int maxGain)
      : maxGain_(maxGain),
        heads_(2 * maxGain + 1, kNoId),
        next_(n, kNoId),
        prev_(n, kNoId),
        gainOf_(n, 0),
        in_(n, 0) {}

  bool contains(std::uint32_t v) const { return in_[v] != 0; }
  void insert(std::uint32_t v, int gain) {
    const int b = gain + maxGain_;
    gainOf_[v] = gain;
    in_[v] = 1;
    prev_[v] = kNoId;
    next_[v] = heads_[b];
    if (heads_[b] != kNoId) prev_[heads_[b]] = v;
    heads_[b] = v;
    top_ = std::max(top_, b);
  }
  void erase(std::uint32_t v) {
    const int b = gainOf_[v] + maxGain_;
    if (prev_[v] != kNoId)
      next_[prev_[v]] = next_[v];
    else
      heads_[b] = next_[v];
    if (next_[v] != kNoId) prev_[next_[v]] = prev_[v];
    in_[v] = 0;
  }
  /// The first vertex, best gain first, for which ok(v) holds; kNoId if none. Looks at the head of each
  /// bucket and, in the best non-empty bucket, a few more.
  template <class Ok>
  std::uint32_t best(Ok&& ok) {
    while (top_ >= 0 && heads_[top_] == kNoId) --top_;
    for (int b = top_; b >= 0; --b) {
      int tries = 0;
      for (std::uint32_t v = heads_[b]; v != kNoId && tries < 8; v = next_[v], ++tries)
        if (ok(v)) return v;
    }
    return kNoId;
  }
  int gain(std::uint32_t v) const { return gainOf_[v]; }

 private:
  int maxGain_;
  int top_ = -1;
  std::vector<std::uint32_t> heads_, next_, prev_;
  std::vector<int> gainOf_;
  std::vector<std::uint8_t> in_;
};

}  // namespace

std::size_t refineBisection(const DualGraph& g, std::span<const std::uint32_t> weight,
                            std::vector<std::uint8_t>& side, std::uint64_t maxWeight, std::uint32_t minCount,
                            int maxPasses) {
  const std::uint32_t n = g.vertexCount();
  int maxDegree = 0;
  for (std::uint32_t v = 0; v < n; ++v) maxDegree = std::max<int>(maxDegree, g.degree(v));
  std::uint64_t sideWeight[2] = {0, 0};
  std::uint32_t sideCount[2] = {0, 0};
  std::size_t cut = 0;
  for (std::uint32_t v = 0; v < n; ++v) {
    sideWeight[side[v]] += weight[v];
    ++sideCount[side[v]];
    for (const std::uint32_t u : g.neighbours(v))
      if (u > v && side[u] != side[v]) ++cut;
  }
  if (n < 2 || maxDegree == 0) return cut;

  std::vector<int> gain(n);
  std::vector<std::uint8_t> locked(n, 0);
  std::vector<std::uint32_t> moves;
  const auto external = [&](std::uint32_t v) {
    int ext = 0;
    for (const std::uint32_t u : g.neighbours(v)) ext += side[u] != side[v];
    return ext;
  };

  for (int pass = 0; pass < maxPasses; ++pass) {
    GainBuckets buckets[2] = {GainBuckets(n, maxDegree), GainBuckets(n, maxDegree)};
    std::fill(locked.begin(), locked.end(), 0);
    for (std::uint32_t v = 0; v < n; ++v) {
      const int ext = external(v);
      gain[v] = 2 * ext - static_cast<int>(g.degree(v));
      if (ext > 0) buckets[side[v]].insert(v, gain[v]);
    }
    moves.clear();
    const std::size_t startCut = cut;
    std::size_t bestCut = cut, bestMoves = 0;
    const auto spread = [&] {
      return sideWeight[0] > sideWeight[1] ? sideWeight[0] - sideWeight[1] : sideWeight[1] - sideWeight[0];
    };
    std::uint64_t bestSpread = spread();
    // A pass ends when no move is possible or when this many moves in a row have not found a better cut.
    const std::size_t patience = 64 + cut / 4;
    while (moves.size() - bestMoves <= patience) {
      std::uint32_t pick[2];
      for (int s = 0; s < 2; ++s)
        pick[s] = buckets[s].best([&](std::uint32_t v) {
          return sideCount[s] > minCount && sideWeight[1 - s] + weight[v] <= maxWeight;
        });
      std::uint32_t v;
      if (pick[0] == kNoId && pick[1] == kNoId) break;
      if (pick[0] == kNoId || pick[1] == kNoId) {
        v = pick[0] == kNoId ? pick[1] : pick[0];
      } else {
        const int g0 = buckets[0].gain(pick[0]), g1 = buckets[1].gain(pick[1]);
        // The better gain; on a tie, the move out of the heavier side.
        v = g0 > g1 ? pick[0] : g1 > g0 ? pick[1] : (sideWeight[0] >= sideWeight[1] ? pick[0] : pick[1]);
      }
      const int from = side[v], to = 1 - from;
      buckets[from].erase(v);
      locked[v] = 1;
      cut -= gain[v];
      side[v] = static_cast<std::uint8_t>(to);
      sideWeight[from] -= weight[v];
      sideWeight[to] += weight[v];
      --sideCount[from];
      ++sideCount[to];
      gain[v] = -gain[v];
      moves.push_back(v);
      for (const std::uint32_t u : g.neighbours(v)) {
        // u on v's old side gains an external neighbour, on the new side it loses one.
        gain[u] += side[u] == from ? 2 : -2;
        if (locked[u]) continue;
        GainBuckets& b = buckets[side[u]];
        if (b.contains(u)) b.erase(u);
        if (external(u) > 0) b.insert(u, gain[u]);
      }
      const std::uint64_t sp = spread();
      if (cut < bestCut || (cut == bestCut && sp < bestSpread)) {
        bestCut = cut;
        bestSpread = sp;
        bestMoves = moves.size();
      }
    }
    // Roll back to the best point.
    while (moves.size() > bestMoves) {
      const std::uint32_t v = moves.back();
      moves.pop_back();
      const int from = side[v], to = 1 - from;
      side[v] = static_cast<std::uint8_t>(to);
      sideWeight[from] -= weight[v];
      sideWeight[to] += weight[v];
      --sideCount[from];
      ++sideCount[to];
    }
    cut = bestCut;
    if (bestCut >= startCut) break;
  }
  return cut;
}

}  // namespace harley
