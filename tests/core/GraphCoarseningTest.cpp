// Heavy-edge coarsening (partition/GraphCoarsening.h), checked against its definition apart from the
// mechanism: every coarse vertex is one fine vertex or two adjacent ones on the same side, none fixed, within
// the weight cap; the matching is maximal; the coarse level is the quotient graph (edge weights summed from
// the fine edges by a map of our own, no self-loops, weights, counts and fixed flags added up); large levels
// are numbered in the fine order (issue 20: the coarse level keeps the fine one's locality); the result is
// the same on every run and another seed gives another matching.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "partition/GraphCoarsening.h"
#include "util/Ids.h"

namespace harley {
namespace {

// A k x k lattice (4 neighbours, rows ascending) with weights 1-3, unit edges, a few fixed vertices.
WeightedLevel lattice(std::uint32_t k, bool withFixed) {
  WeightedLevel g;
  const std::uint32_t n = k * k;
  for (std::uint32_t v = 0; v < n; ++v) {
    const std::uint32_t i = v % k, j = v / k;
    if (j > 0) g.adjacency.push_back(v - k);
    if (i > 0) g.adjacency.push_back(v - 1);
    if (i + 1 < k) g.adjacency.push_back(v + 1);
    if (j + 1 < k) g.adjacency.push_back(v + k);
    g.offsets.push_back(static_cast<std::uint32_t>(g.adjacency.size()));
    g.weight.push_back(1 + (v * 7919u) % 3);
    g.count.push_back(1);
    g.fixed.push_back(withFixed && v % 97 == 0 ? 1 : 0);
  }
  g.edgeWeight.assign(g.adjacency.size(), 1);
  return g;
}

// Checks one coarsening of g against the definition; returns the members of each coarse vertex.
std::vector<std::vector<std::uint32_t>> checkCoarsening(const WeightedLevel& g,
                                                        const std::vector<std::uint8_t>& side,
                                                        std::uint64_t cap, const WeightedLevel& c,
                                                        const std::vector<std::uint32_t>& coarseOf) {
  const std::uint32_t n = g.size();
  EXPECT_EQ(coarseOf.size(), n);
  std::vector<std::vector<std::uint32_t>> members(c.size());
  for (std::uint32_t v = 0; v < n; ++v) {
    EXPECT_LT(coarseOf[v], c.size()) << "fine vertex " << v;
    if (coarseOf[v] < c.size()) members[coarseOf[v]].push_back(v);
  }
  const auto adjacent = [&](std::uint32_t a, std::uint32_t b) {
    for (std::uint32_t k = g.offsets[a]; k < g.offsets[a + 1]; ++k)
      if (g.adjacency[k] == b) return true;
    return false;
  };
  const auto canPair = [&](std::uint32_t a, std::uint32_t b) {
    return !g.fixed[a] && !g.fixed[b] && side[a] == side[b] && g.weight[a] + g.weight[b] <= cap;
  };
  for (std::uint32_t cv = 0; cv < c.size(); ++cv) {
    const auto& m = members[cv];
    EXPECT_TRUE(m.size() == 1 || m.size() == 2)
        << "coarse vertex " << cv << " has " << m.size() << " members";
    if (m.size() == 2) {
      EXPECT_TRUE(adjacent(m[0], m[1])) << m[0] << " and " << m[1];
      EXPECT_TRUE(canPair(m[0], m[1])) << m[0] << " and " << m[1];
    }
    std::uint64_t weight = 0;
    std::uint32_t count = 0;
    std::uint8_t fixed = 0;
    for (const std::uint32_t v : m) weight += g.weight[v], count += g.count[v], fixed |= g.fixed[v];
    EXPECT_EQ(c.weight[cv], weight);
    EXPECT_EQ(c.count[cv], count);
    EXPECT_EQ(c.fixed[cv], fixed);
  }
  // Maximal: no two single vertices that could have been paired are neighbours.
  for (std::uint32_t v = 0; v < n; ++v) {
    if (members[coarseOf[v]].size() != 1) continue;
    for (std::uint32_t k = g.offsets[v]; k < g.offsets[v + 1]; ++k) {
      const std::uint32_t u = g.adjacency[k];
      EXPECT_FALSE(members[coarseOf[u]].size() == 1 && canPair(u, v)) << u << " and " << v << " both single";
    }
  }
  // The quotient graph's edges, summed from the fine edges.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint64_t> expected, got;
  for (std::uint32_t v = 0; v < n; ++v)
    for (std::uint32_t k = g.offsets[v]; k < g.offsets[v + 1]; ++k)
      if (coarseOf[v] != coarseOf[g.adjacency[k]])
        expected[{coarseOf[v], coarseOf[g.adjacency[k]]}] += g.edgeWeight[k];
  EXPECT_EQ(c.offsets.size(), c.size() + 1u);
  for (std::uint32_t cv = 0; cv < c.size(); ++cv)
    for (std::uint32_t k = c.offsets[cv]; k < c.offsets[cv + 1]; ++k) {
      EXPECT_NE(c.adjacency[k], cv) << "a self-loop at " << cv;
      EXPECT_TRUE(got.emplace(std::make_pair(cv, c.adjacency[k]), c.edgeWeight[k]).second)
          << "edge " << cv << "-" << c.adjacency[k] << " twice";
    }
  EXPECT_EQ(got, expected);
  return members;
}

TEST(GraphCoarsening, CoarseLevelIsTheQuotientOfAMaximalMatchingWithinSidesAndCap) {
  // 60 x 60 is visited in one scrambled order, 150 x 150 in blocks of the fine order.
  for (const std::uint32_t k : {60u, 150u}) {
    SCOPED_TRACE(k);
    const WeightedLevel g = lattice(k, true);
    std::vector<std::uint8_t> side(g.size());
    for (std::uint32_t v = 0; v < g.size(); ++v) side[v] = (v % k) * 3 < k ? 0 : 1;
    std::vector<std::uint32_t> coarseOf;
    const WeightedLevel c = coarsenByMatching(g, side, 4, coarseOf, 7);
    checkCoarsening(g, side, 4, c, coarseOf);
    EXPECT_LT(c.size(), 0.7 * g.size());  // a matching, not a few pairs

    // And again from the coarse level (weighted edges, counts above one).
    std::vector<std::uint8_t> coarseSide(c.size());
    for (std::uint32_t v = 0; v < g.size(); ++v) coarseSide[coarseOf[v]] = side[v];
    std::vector<std::uint32_t> again;
    const WeightedLevel cc = coarsenByMatching(c, coarseSide, 12, again, 8);
    checkCoarsening(c, coarseSide, 12, cc, again);
  }
}

TEST(GraphCoarsening, LargeLevelsAreNumberedInTheFineOrder) {
  // Above 2^14 vertices coarse vertex c's first member comes before coarse vertex c + 1's.
  const WeightedLevel g = lattice(150, false);
  const std::vector<std::uint8_t> oneSide(g.size(), 0);
  std::vector<std::uint32_t> coarseOf;
  const WeightedLevel c = coarsenByMatching(g, oneSide, UINT64_MAX, coarseOf, 3);
  const auto members = checkCoarsening(g, oneSide, UINT64_MAX, c, coarseOf);
  for (std::uint32_t cv = 1; cv < c.size(); ++cv)
    ASSERT_LT(members[cv - 1].front(), members[cv].front()) << "coarse vertex " << cv;
}

TEST(GraphCoarsening, IsReproducibleAndTheSeedChangesTheMatching) {
  for (const std::uint32_t k : {60u, 150u}) {
    SCOPED_TRACE(k);
    const WeightedLevel g = lattice(k, false);
    const std::vector<std::uint8_t> oneSide(g.size(), 0);
    std::vector<std::uint32_t> a, b, other;
    coarsenByMatching(g, oneSide, UINT64_MAX, a, 1);
    coarsenByMatching(g, oneSide, UINT64_MAX, b, 1);
    coarsenByMatching(g, oneSide, UINT64_MAX, other, 2);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, other);
  }
}

}  // namespace
}  // namespace harley
