// The cut refinement's pieces on a real graph (the Walshaw archive's crack, tests/data/walshaw), each
// against the test's own count: one FM run on a weighted level (fmRefine) never raises the cut it is given,
// keeps the bound and moves no fixed vertex; the bisections grown on coarsened copies (grownBisections) keep
// the bound, report their cut and come best first; and refineBisection with grown starts never does worse
// than without them, from any start, within the same bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "io/MetisGraphFile.h"
#include "partition/Bisection.h"
#include "partition/FmRefinement.h"
#include "partition/InitialBisection.h"
#include "support/TestData.h"

namespace harley {
namespace {

DualGraph crack(std::vector<std::uint32_t>& weight) {
  MetisGraph file = readMetisGraph(test::testDataPath("walshaw/crack.graph"));
  DualGraph g;
  g.offsets = std::move(file.offsets);
  g.adjacency = std::move(file.adjacency);
  weight = std::move(file.weight);
  return g;
}

// The test's own count of the edges between the sides, and the sides' weights and sizes.
struct Count {
  std::size_t cut = 0;
  std::uint64_t weight[2] = {0, 0};
  std::uint32_t size[2] = {0, 0};
};
Count countOf(const DualGraph& g, std::span<const std::uint32_t> w, const std::vector<std::uint8_t>& side) {
  Count c;
  for (std::uint32_t v = 0; v + 1 < g.offsets.size(); ++v) {
    c.weight[side[v]] += w[v];
    ++c.size[side[v]];
    for (std::uint32_t k = g.offsets[v]; k < g.offsets[v + 1]; ++k)
      if (g.adjacency[k] > v && side[g.adjacency[k]] != side[v]) ++c.cut;
  }
  return c;
}

// A random bisection whose first side takes `share` of the vertices, by a seeded shuffle; `blocky` puts
// runs of 50 consecutive ids on one side (a cut through part of the graph) instead of single vertices.
std::vector<std::uint8_t> randomSides(std::uint32_t n, double share, bool blocky, unsigned seed) {
  std::vector<std::uint32_t> units((n + (blocky ? 49 : 0)) / (blocky ? 50 : 1));
  for (std::uint32_t i = 0; i < units.size(); ++i) units[i] = i;
  std::mt19937 random(seed);
  std::shuffle(units.begin(), units.end(), random);
  std::vector<std::uint8_t> side(n, 1);
  const auto first = static_cast<std::size_t>(share * units.size());
  for (std::size_t i = 0; i < first; ++i)
    for (std::uint32_t v = units[i] * (blocky ? 50 : 1); v < std::min(n, (units[i] + 1) * (blocky ? 50 : 1));
         ++v)
      side[v] = 0;
  return side;
}

TEST(PartitionGrownStarts, FmNeverRaisesTheCutKeepsTheBoundAndLeavesFixedVertices) {
  std::vector<std::uint32_t> w;
  const DualGraph g = crack(w);
  const std::uint32_t n = g.vertexCount();
  WeightedLevel level;
  level.offsets = g.offsets;
  level.adjacency = g.adjacency;
  level.edgeWeight.assign(g.adjacency.size(), 1);
  level.weight.assign(w.begin(), w.end());
  level.count.assign(n, 1);
  level.fixed.assign(n, 0);
  for (std::uint32_t v = 0; v < n; v += 7) level.fixed[v] = 1;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    std::vector<std::uint8_t> side = randomSides(n, seed % 2 ? 0.5 : 0.47, seed > 3, seed);
    const std::vector<std::uint8_t> before = side;
    const Count start = countOf(g, w, side);
    const std::uint64_t bound = std::max(start.weight[0], start.weight[1]) + n / 100;
    const std::uint64_t cut = fmRefine(level, side, bound, 100, 12);
    const Count after = countOf(g, w, side);
    EXPECT_EQ(cut, after.cut) << "seed " << seed;
    EXPECT_LT(after.cut, start.cut) << "seed " << seed;
    EXPECT_LE(std::max(after.weight[0], after.weight[1]), bound) << "seed " << seed;
    EXPECT_GE(std::min(after.size[0], after.size[1]), 100u) << "seed " << seed;
    for (std::uint32_t v = 0; v < n; v += 7) ASSERT_EQ(side[v], before[v]) << "fixed vertex " << v;
  }
}

TEST(PartitionGrownStarts, GrownBisectionsKeepTheBoundReportTheirCutAndComeBestFirst) {
  std::vector<std::uint32_t> w;
  const DualGraph g = crack(w);
  const std::uint64_t total = g.vertexCount();
  const std::uint64_t bound = static_cast<std::uint64_t>(0.515 * static_cast<double>(total));
  const std::vector<GrownBisection> grown = grownBisections(g, w, bound, 10, 24, 5, 12);
  ASSERT_EQ(grown.size(), 5u);
  for (std::size_t i = 0; i < grown.size(); ++i) {
    const Count c = countOf(g, w, grown[i].side);
    EXPECT_EQ(grown[i].cut, c.cut) << i;
    EXPECT_LE(std::max(c.weight[0], c.weight[1]), bound) << i;
    EXPECT_GE(std::min(c.size[0], c.size[1]), 10u) << i;
    if (i > 0) {
      EXPECT_LE(grown[i - 1].cut, grown[i].cut);
    }
  }
  // A grown start is a real bisection of this 10,240-vertex mesh graph, not a scatter: a straight cut
  // across it is about 100 edges, and the archive's best is 182.
  EXPECT_LT(grown[0].cut, 300u);
  // No room to grow within (half the total weight is over the bound): nothing.
  EXPECT_TRUE(grownBisections(g, w, total / 2 - 1, 10, 8, 1, 12).empty());
}

TEST(PartitionGrownStarts, RefinementWithGrownStartsIsNeverWorseAndKeepsTheBound) {
  std::vector<std::uint32_t> w;
  const DualGraph g = crack(w);
  const std::uint32_t n = g.vertexCount();
  std::size_t withStarts = 0, without = 0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const std::vector<std::uint8_t> start = randomSides(n, 0.5, seed > 2, seed);
    const Count c = countOf(g, w, start);
    const std::uint64_t bound = std::max(c.weight[0], c.weight[1]) + n / 50;
    std::vector<std::uint8_t> plain = start, grown = start;
    const std::size_t a = refineBisection(g, w, plain, bound, 10, 0);
    const std::size_t b = refineBisection(g, w, grown, bound, 10, 48);
    const Count ca = countOf(g, w, plain), cb = countOf(g, w, grown);
    EXPECT_EQ(a, ca.cut) << "seed " << seed;
    EXPECT_EQ(b, cb.cut) << "seed " << seed;
    EXPECT_LE(b, a) << "seed " << seed;
    EXPECT_LE(std::max(cb.weight[0], cb.weight[1]), bound) << "seed " << seed;
    EXPECT_GE(std::min(cb.size[0], cb.size[1]), 10u) << "seed " << seed;
    withStarts += b;
    without += a;
  }
  // From scattered starts the grown ones are what finds a good cut.
  EXPECT_LT(withStarts, without);
}

}  // namespace
}  // namespace harley

namespace harley {
namespace {

TEST(PartitionGrownStarts, EffortScalesDownWithTheSubGraphAndStopsOnLargeGraphs) {
  // A graph of up to 20,000 vertices (the Walshaw graphs, the held-out shapes): every start.
  EXPECT_EQ(grownStartsFor(10240, 10240, 48), 48);
  EXPECT_EQ(grownStartsFor(20000, 20000, 48), 48);
  EXPECT_EQ(grownStartsFor(20000, 5000, 48), 48);
  // A larger graph: its bisections proportionally fewer, a larger sub-graph fewer again, at least one.
  EXPECT_EQ(grownStartsFor(40000, 20000, 48), 24);
  EXPECT_EQ(grownStartsFor(100000, 10000, 48), 9);
  EXPECT_EQ(grownStartsFor(100000, 40000, 48), 4);
  EXPECT_EQ(grownStartsFor(200000, 100000, 48), 1);
  EXPECT_EQ(grownStartsFor(200000, 100001, 48), 0);
  // 10^6 cells: none at any sub-graph size, so the partition's time does not change.
  EXPECT_EQ(grownStartsFor(1000000, 1000, 48), 0);
  EXPECT_EQ(grownStartsFor(200001, 1000, 48), 0);
  EXPECT_EQ(grownStartsFor(1000, 1000, 0), 0);
}

}  // namespace
}  // namespace harley
