// The communication graph and its schedule, checked apart from the mechanism: the pairs of parts and the
// vertices they share counted by brute force, the colouring checked proper with at most max degree + 1
// colours (on partitions and on hard graphs: odd complete graphs need max degree + 1), the cost model, and
// the part and schedule files read back.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "domain/DomainTriangulation.h"
#include "mesh/GridConversion.h"
#include "partition/CommunicationGraph.h"
#include "partition/Partition.h"
#include "refine/Refinement.h"
#include "support/TestData.h"

namespace harley {
namespace {

Grid channel(std::size_t cells) {
  Domain d =
      triangulateDomain({{{1.5, 0.3}, {1.5, 0.7}, {2.5, 0.7}, {2.5, 0.3}}, {{0, 0}, {4, 0}, {4, 1}, {0, 1}}},
                        {false, true}, {}, {});
  RefinementOptions r;
  r.maxCells = cells;
  refineDomain(d, r);
  return gridFromDomain(d.mesh, {d.curves[0].vertices, d.curves[1].vertices});
}

// The test's own colouring check: every exchange coloured below the count, no part twice in a cycle.
void expectProperSchedule(const CommunicationGraph& g) {
  std::map<std::uint32_t, std::set<std::uint32_t>> cyclesOf;
  std::uint32_t degreeMax = 0;
  std::map<std::uint32_t, std::uint32_t> degree;
  for (const Exchange& e : g.exchanges) {
    EXPECT_LT(e.cycle, g.cycleCount);
    EXPECT_TRUE(cyclesOf[e.a].insert(e.cycle).second) << "part " << e.a << " twice in cycle " << e.cycle;
    EXPECT_TRUE(cyclesOf[e.b].insert(e.cycle).second) << "part " << e.b << " twice in cycle " << e.cycle;
    degreeMax = std::max({degreeMax, ++degree[e.a], ++degree[e.b]});
  }
  EXPECT_EQ(g.maxDegree, degreeMax);
  EXPECT_LE(g.cycleCount, degreeMax + 1);
  EXPECT_GE(g.cycleCount, degreeMax);
  EXPECT_EQ(checkSchedule(g), "");
}

TEST(PartitionCommunication, PairsAndMessageLengthsAreTheSharedVertices) {
  const Grid grid = channel(3000);
  const auto corners = gridCellCorners(grid);
  for (const PartitionMethod m : {PartitionMethod::CoordinateBisection, PartitionMethod::CuthillMcKee,
                                  PartitionMethod::Spectral, PartitionMethod::Metis}) {
    PartitionOptions o;
    o.method = m;
    o.dimension = 4;
    const PartitionResult r = partitionGrid(grid, o);
    const CommunicationGraph g = communicationGraph(corners, grid.points.size(), r.part, r.partCount);
    // Brute force: the set of parts of every vertex, then every pair of parts with the vertices they share.
    std::vector<std::set<std::uint32_t>> partsAt(grid.points.size());
    for (std::size_t c = 0; c < corners.size(); ++c)
      for (const VertexId v : corners[c]) partsAt[v].insert(r.part[c]);
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> shared;
    for (const auto& parts : partsAt)
      for (const std::uint32_t a : parts)
        for (const std::uint32_t b : parts)
          if (a < b) ++shared[{a, b}];
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> reported;
    for (const Exchange& e : g.exchanges) {
      EXPECT_LT(e.a, e.b);
      reported[{e.a, e.b}] = e.sharedVertices;
    }
    EXPECT_EQ(reported, shared) << "method " << int(m);
    expectProperSchedule(g);
    // Sorted by cycle, then parts.
    EXPECT_TRUE(
        std::is_sorted(g.exchanges.begin(), g.exchanges.end(), [](const Exchange& p, const Exchange& q) {
          return std::tie(p.cycle, p.a, p.b) < std::tie(q.cycle, q.a, q.b);
        }));
  }
}

// Builds a communication graph with the given exchanges (uncoloured) and colours it.
CommunicationGraph coloured(std::uint32_t n,
                            const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs) {
  CommunicationGraph g;
  g.partCount = n;
  g.degree.assign(n, 0);
  for (const auto& [a, b] : pairs) {
    g.exchanges.push_back({std::min(a, b), std::max(a, b), 1, 0});
    g.maxDegree = std::max({g.maxDegree, ++g.degree[a], ++g.degree[b]});
  }
  colourExchanges(g);
  return g;
}

TEST(PartitionCommunication, MisraGriesColoursHardGraphsWithinVizingsBound) {
  // Complete graphs: K_n for odd n needs n = max degree + 1 colours, for even n max degree.
  for (std::uint32_t n = 2; n <= 12; ++n) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for (std::uint32_t a = 0; a < n; ++a)
      for (std::uint32_t b = a + 1; b < n; ++b) pairs.push_back({a, b});
    const CommunicationGraph g = coloured(n, pairs);
    SCOPED_TRACE(testing::Message() << "K_" << n);
    expectProperSchedule(g);
    if (n % 2 == 1) {
      EXPECT_EQ(g.cycleCount, n);
    }
  }
  // Even cycles and grid graphs are bipartite: max degree colours suffice (Konig), and the schedule finds
  // them (Misra-Gries alone may use one more).
  for (std::uint32_t n = 4; n <= 16; n += 2) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> ring;
    for (std::uint32_t a = 0; a < n; ++a) ring.push_back({a, (a + 1) % n});
    const CommunicationGraph g = coloured(n, ring);
    expectProperSchedule(g);
    EXPECT_EQ(g.cycleCount, 2u) << "C_" << n;
  }
  for (std::uint32_t k = 2; k <= 6; ++k) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> lattice;
    for (std::uint32_t j = 0; j < k; ++j)
      for (std::uint32_t i = 0; i < k; ++i) {
        if (i + 1 < k) lattice.push_back({j * k + i, j * k + i + 1});
        if (j + 1 < k) lattice.push_back({j * k + i, (j + 1) * k + i});
      }
    const CommunicationGraph g = coloured(k * k, lattice);
    expectProperSchedule(g);
    EXPECT_EQ(g.cycleCount, g.maxDegree) << k << " x " << k << " grid";
  }
  // The Petersen graph (class 2: max degree 3, needs 4) and random graphs.
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> petersen{{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 0},
                                                                      {0, 5}, {1, 6}, {2, 7}, {3, 8}, {4, 9},
                                                                      {5, 7}, {7, 9}, {9, 6}, {6, 8}, {8, 5}};
  const CommunicationGraph p = coloured(10, petersen);
  expectProperSchedule(p);
  EXPECT_EQ(p.cycleCount, 4u);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const std::uint32_t n = 5 + rng() % 60;
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    const std::uint32_t m = rng() % (3 * n);
    while (edges.size() < std::min<std::size_t>(m, n * (n - 1) / 2)) {
      const std::uint32_t a = rng() % n, b = rng() % n;
      if (a != b) edges.insert({std::min(a, b), std::max(a, b)});
    }
    expectProperSchedule(coloured(n, {edges.begin(), edges.end()}));
  }
}

TEST(PartitionCommunication, CostIsAlphaPlusBetaTimesEachCyclesLongestMessage) {
  CommunicationGraph g;
  g.partCount = 4;
  g.exchanges = {{0, 1, 10, 0}, {2, 3, 30, 0}, {0, 2, 7, 1}, {1, 3, 5, 1}, {0, 3, 2, 2}};
  g.cycleCount = 3;
  g.maxDegree = 3;
  const CommunicationCost c = communicationCost(g, 2.0, 0.5);
  ASSERT_EQ(c.perCycle.size(), 3u);
  EXPECT_DOUBLE_EQ(c.perCycle[0], 2.0 + 0.5 * 30);
  EXPECT_DOUBLE_EQ(c.perCycle[1], 2.0 + 0.5 * 7);
  EXPECT_DOUBLE_EQ(c.perCycle[2], 2.0 + 0.5 * 2);
  EXPECT_DOUBLE_EQ(c.total, 17.0 + 5.5 + 3.0);
  EXPECT_EQ(checkSchedule(g), "");
  g.exchanges.push_back({1, 2, 4, 2});
  g.exchanges.push_back({0, 1, 4, 2});  // part 0 twice in cycle 2
  EXPECT_NE(checkSchedule(g), "");
}

TEST(PartitionCommunication, PartAndScheduleFilesReadBack) {
  const std::string dir = test::scratchDirectory("PartitionCommunication.Files");
  const Grid grid = channel(800);
  PartitionOptions o;
  o.method = PartitionMethod::Spectral;
  o.dimension = 3;
  const PartitionResult r = partitionGrid(grid, o);
  const CommunicationGraph g =
      communicationGraph(gridCellCorners(grid), grid.points.size(), r.part, r.partCount);
  const std::string base = dir + "/grid.dat";
  EXPECT_EQ(partFileName(base, 8), dir + "/grid.dat.part.8");
  EXPECT_EQ(scheduleFileName(base, 8), dir + "/grid.dat.comm.8");
  writePartFile(partFileName(base, 8), r.part);
  writeScheduleFile(scheduleFileName(base, 8), g);

  // The part file: one integer per line, 0..7, in grid cell order.
  std::ifstream parts(partFileName(base, 8));
  std::vector<std::uint32_t> read;
  std::string line;
  while (std::getline(parts, line)) {
    ASSERT_FALSE(line.empty());
    ASSERT_TRUE(std::all_of(line.begin(), line.end(), [](char ch) { return ch >= '0' && ch <= '9'; }))
        << line;
    read.push_back(std::stoul(line));
  }
  EXPECT_EQ(read, r.part);

  // The schedule: "cycle part_a part_b shared_vertices", cycles from 1.
  std::ifstream schedule(scheduleFileName(base, 8));
  std::vector<Exchange> exchanges;
  while (std::getline(schedule, line)) {
    std::istringstream in(line);
    Exchange e;
    std::string rest;
    ASSERT_TRUE(in >> e.cycle >> e.a >> e.b >> e.sharedVertices) << line;
    ASSERT_FALSE(in >> rest) << line;
    ASSERT_GE(e.cycle, 1u);
    --e.cycle;
    exchanges.push_back(e);
  }
  ASSERT_EQ(exchanges.size(), g.exchanges.size());
  for (std::size_t i = 0; i < exchanges.size(); ++i) {
    EXPECT_EQ(exchanges[i].cycle, g.exchanges[i].cycle);
    EXPECT_EQ(exchanges[i].a, g.exchanges[i].a);
    EXPECT_EQ(exchanges[i].b, g.exchanges[i].b);
    EXPECT_EQ(exchanges[i].sharedVertices, g.exchanges[i].sharedVertices);
  }
}

}  // namespace
}  // namespace harley
