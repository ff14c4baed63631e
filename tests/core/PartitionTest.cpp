// The recursive bisection driver and its policies on real meshes, each result checked by the test's own
// count: every cell in exactly one part, part weights within the stated tolerance, the cut counted from the
// grid's edges, coordinate bisection's halves separated by a median line at every level, Cuthill-McKee's
// level-set split on a level boundary, METIS and the guards, cancellation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "domain/DomainTriangulation.h"
#include "mesh/GridConversion.h"
#include "partition/Bisection.h"
#include "partition/Partition.h"
#include "refine/Refinement.h"

namespace harley {
namespace {

Grid meshOf(const std::vector<std::vector<Point2>>& curves, const std::vector<bool>& ccw, std::size_t cells) {
  Domain d = triangulateDomain(curves, ccw, {}, {});
  RefinementOptions r;
  r.maxCells = cells;
  refineDomain(d, r);
  std::vector<std::vector<VertexId>> boundary;
  for (const DomainCurve& c : d.curves) boundary.push_back(c.vertices);
  return gridFromDomain(d.mesh, boundary);
}

// The unit square, about `cells` cells.
Grid square(std::size_t cells) { return meshOf({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, {true}, cells); }

// A channel [0,4] x [0,1] round a square hole: its halves fall apart into pieces during the recursion.
Grid channel(std::size_t cells) {
  return meshOf({{{1.5, 0.3}, {1.5, 0.7}, {2.5, 0.7}, {2.5, 0.3}}, {{0, 0}, {4, 0}, {4, 1}, {0, 1}}},
                {false, true}, cells);
}

// The test's own cut: interior edges of the grid whose two cells are in different parts.
std::size_t countCut(const Grid& g, const std::vector<std::uint32_t>& part) {
  std::size_t cut = 0;
  for (const auto& [l, r] : g.edgeCells)
    if (l != kNoId && r != kNoId && part[l] != part[r]) ++cut;
  return cut;
}

// The test's own edge weights: each edge shared evenly by its cells, in half edges.
std::vector<std::uint32_t> halfEdges(const Grid& g) {
  std::vector<std::uint32_t> w(g.cellCount, 0);
  for (const auto& [l, r] : g.edgeCells) {
    const bool interior = l != kNoId && r != kNoId;
    if (l != kNoId) w[l] += interior ? 1 : 2;
    if (r != kNoId) w[r] += interior ? 1 : 2;
  }
  return w;
}

// Checks what every partition must satisfy, with the test's own counts; returns the weights per part.
std::vector<std::uint64_t> checkPartition(const Grid& g, const PartitionOptions& o,
                                          const PartitionResult& r) {
  const std::uint32_t parts = 1u << o.dimension;
  EXPECT_EQ(r.partCount, parts);
  EXPECT_EQ(r.part.size(), g.cellCount);
  const std::vector<std::uint32_t> w =
      o.balance == PartitionBalance::Cells ? std::vector<std::uint32_t>(g.cellCount, 1) : halfEdges(g);
  std::vector<std::uint64_t> weight(parts, 0);
  std::vector<std::uint32_t> cells(parts, 0);
  for (std::uint32_t c = 0; c < g.cellCount; ++c) {
    EXPECT_LT(r.part[c], parts) << "cell " << c;
    if (r.part[c] >= parts) continue;
    weight[r.part[c]] += w[c];
    ++cells[r.part[c]];
  }
  for (std::uint32_t p = 0; p < parts; ++p) {
    EXPECT_GT(cells[p], 0u) << "part " << p << " is empty";
    EXPECT_EQ(cells[p], r.partCells[p]);
    EXPECT_EQ(weight[p], r.partWeight[p]);
  }
  EXPECT_EQ(countCut(g, r.part), r.cut);
  // The stated tolerance: within (1 + tolerance) of the average, plus one cell's weight per level.
  std::uint64_t total = 0;
  for (const std::uint32_t x : w) total += x;
  const std::uint32_t maxw = *std::max_element(w.begin(), w.end());
  const double average = double(total) / parts;
  const std::uint64_t heaviest = *std::max_element(weight.begin(), weight.end());
  EXPECT_LE(double(heaviest), average * (1 + o.tolerance) + o.dimension * maxw);
  EXPECT_NEAR(r.imbalance, heaviest / average, 1e-12);
  return weight;
}

// The cells of every node of the recursion, from the parts alone: at level l a cell's node is its part's top
// l binary digits, and the next digit is its half.
struct Halves {
  std::vector<std::uint32_t> first, second;
};
std::map<std::uint32_t, Halves> halvesAt(const std::vector<std::uint32_t>& part, int dim, int level) {
  std::map<std::uint32_t, Halves> h;
  for (std::uint32_t c = 0; c < part.size(); ++c) {
    const std::uint32_t node = part[c] >> (dim - level);
    ((part[c] >> (dim - level - 1)) & 1 ? h[node].second : h[node].first).push_back(c);
  }
  return h;
}

TEST(Partition, CoordinateBisectionHalvesLieEitherSideOfAMedianLineAtEveryLevel) {
  const Grid g = channel(3000);
  const std::vector<Point2> centroid = cellCentroids(g, gridCellCorners(g));
  for (const CoordinateAxis axis : {CoordinateAxis::Alternate, CoordinateAxis::LongerExtent}) {
    PartitionOptions o;
    o.dimension = 4;
    o.method = PartitionMethod::CoordinateBisection;
    o.axis = axis;
    const PartitionResult r = partitionGrid(g, o);
    checkPartition(g, o, r);
    ASSERT_EQ(r.bisections.size(), 15u);
    for (int level = 0; level < o.dimension; ++level) {
      for (const auto& [node, h] : halvesAt(r.part, o.dimension, level)) {
        ASSERT_FALSE(h.first.empty());
        ASSERT_FALSE(h.second.empty());
        // The axis: x at even levels (Alternate), or across the longer side of the centroids' box.
        bool alongX = level % 2 == 0;
        if (axis == CoordinateAxis::LongerExtent) {
          double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
          for (const auto* half : {&h.first, &h.second})
            for (const std::uint32_t c : *half) {
              x0 = std::min(x0, centroid[c].x), x1 = std::max(x1, centroid[c].x);
              y0 = std::min(y0, centroid[c].y), y1 = std::max(y1, centroid[c].y);
            }
          alongX = x1 - x0 >= y1 - y0;
        }
        const auto key = [&](std::uint32_t c) { return alongX ? centroid[c].x : centroid[c].y; };
        double firstMax = -1e300, secondMin = 1e300;
        for (const std::uint32_t c : h.first) firstMax = std::max(firstMax, key(c));
        for (const std::uint32_t c : h.second) secondMin = std::min(secondMin, key(c));
        EXPECT_LE(firstMax, secondMin) << "level " << level << " node " << node;
        // The median: the halves' cell counts differ by at most one.
        EXPECT_LE(std::max(h.first.size(), h.second.size()) - std::min(h.first.size(), h.second.size()), 1u);
      }
    }
  }
}

// The test's own yardstick of a partition's quality: the cut of `parts` vertical strips of equal cell
// counts, cells ordered by their centroids' x. A partitioner whose cut is far above this one ignores the
// mesh's geometry (round robin, random parts: several times the whole mesh's edges cut).
std::size_t stripsCut(const Grid& g, std::uint32_t parts) {
  const std::vector<std::array<VertexId, 3>> corners = gridCellCorners(g);
  std::vector<std::pair<double, std::uint32_t>> byX;
  for (std::uint32_t c = 0; c < g.cellCount; ++c) {
    double x = 0;
    for (const VertexId v : corners[c]) x += g.points[v].x;
    byX.push_back({x, c});
  }
  std::sort(byX.begin(), byX.end());
  std::vector<std::uint32_t> part(g.cellCount);
  for (std::size_t k = 0; k < byX.size(); ++k) part[byX[k].second] = std::uint32_t(k * parts / byX.size());
  return countCut(g, part);
}

TEST(Partition, EveryMethodAndBalanceGivesAValidPartitionWithTheReportedCut) {
  const Grid g = channel(2500);
  const std::size_t strips = stripsCut(g, 8);
  ASSERT_GT(strips, 0u);
  for (const PartitionMethod m : {PartitionMethod::CoordinateBisection, PartitionMethod::CuthillMcKee,
                                  PartitionMethod::Spectral, PartitionMethod::Metis})
    for (const PartitionBalance b : {PartitionBalance::Cells, PartitionBalance::Edges})
      for (const bool refine : {false, true}) {
        if (m == PartitionMethod::Metis && refine) continue;
        SCOPED_TRACE(testing::Message()
                     << "method " << int(m) << " balance " << int(b) << " refine " << refine);
        PartitionOptions o;
        o.dimension = 3;
        o.method = m;
        o.balance = b;
        o.refineCut = refine;
        const PartitionResult r = partitionGrid(g, o);
        checkPartition(g, o, r);
        EXPECT_EQ(r.bisections.size(), m == PartitionMethod::Metis ? 0u : 7u);
        // Quality, not only validity: no method cuts more than twice what eight strips cut.
        EXPECT_LE(r.cut, 2 * strips) << "strips cut " << strips;
        // And a partition that ignored the geometry would: round robin cuts nearly every edge.
        std::vector<std::uint32_t> roundRobin(g.cellCount);
        for (std::uint32_t c = 0; c < g.cellCount; ++c) roundRobin[c] = c % 8;
        EXPECT_GT(countCut(g, roundRobin), 2 * strips);
      }
}

TEST(Partition, CutRefinementNeverRaisesABisectionsCutAndKeepsItsBalance) {
  const Grid g = square(4000);
  for (const PartitionMethod m :
       {PartitionMethod::CoordinateBisection, PartitionMethod::CuthillMcKee, PartitionMethod::Spectral}) {
    PartitionOptions o;
    o.dimension = 3;
    o.method = m;
    o.refineCut = true;
    o.tolerance = 0.03;
    const PartitionResult refined = partitionGrid(g, o);
    checkPartition(g, o, refined);
    // The tolerance is a budget carried down the recursion (issue 20): a half that is to hold 2^k parts
    // never weighs more than 2^k of the heaviest part the tolerance allows (one cell of granularity aside).
    const double heaviestPart = 1.03 * g.cellCount / 8.0;
    for (const BisectionRecord& b : refined.bisections) {
      EXPECT_LE(b.cutAfter, b.cutBefore) << "node " << b.node;
      const double partsPerHalf = double(1u << (o.dimension - b.level - 1));
      EXPECT_LE(double(std::max(b.firstWeight, b.secondWeight)), std::floor(heaviestPart * partsPerHalf) + 1)
          << "node " << b.node;
    }
    // The whole mesh's first bisection: refinement improves a coordinate or Cuthill-McKee cut here.
    if (m != PartitionMethod::Spectral) {
      EXPECT_LT(refined.bisections[0].cutAfter, refined.bisections[0].cutBefore);
    }
  }
}

TEST(Partition, EdgeBalanceWeighsEachEdgeOnceSharedByItsCells) {
  const Grid g = square(600);
  const std::vector<std::uint32_t> w = cellWeights(g, PartitionBalance::Edges);
  EXPECT_EQ(w, halfEdges(g));
  std::uint64_t total = 0;
  for (const std::uint32_t x : w) total += x;
  EXPECT_EQ(total, 2 * g.edgeVertices.size());
}

TEST(Partition, CuthillMcKeeLevelSetSplitFallsOnALevelBoundary) {
  const Grid g = square(1500);
  const DualGraph graph = dualGraph(g);
  std::vector<std::uint32_t> level;
  const std::vector<std::uint32_t> order = cuthillMcKeeOrder(graph, &level);
  // The ordering is a permutation and breadth-first: levels never decrease along it, and every vertex but
  // the first has a neighbour one level up that comes before it.
  std::vector<std::uint32_t> position(order.size(), kNoId);
  for (std::size_t i = 0; i < order.size(); ++i) position[order[i]] = static_cast<std::uint32_t>(i);
  for (const std::uint32_t p : position) ASSERT_NE(p, kNoId);
  for (std::size_t i = 1; i < order.size(); ++i) {
    EXPECT_LE(level[order[i - 1]], level[order[i]]);
    bool parent = false;
    for (const std::uint32_t u : graph.neighbours(order[i]))
      parent = parent || (level[u] + 1 == level[order[i]] && position[u] < i);
    EXPECT_TRUE(parent) << "vertex " << order[i];
  }
  PartitionOptions o;
  o.dimension = 1;
  o.method = PartitionMethod::CuthillMcKee;
  o.cuthillMcKeeSplit = CuthillMcKeeSplit::LevelSet;
  const PartitionResult r = partitionGrid(g, o);
  checkPartition(g, o, r);
  // Every level is wholly in one half, and the halves are the levels below and above one boundary.
  std::map<std::uint32_t, std::set<std::uint32_t>> partsOfLevel;
  for (std::uint32_t c = 0; c < g.cellCount; ++c) partsOfLevel[level[c]].insert(r.part[c]);
  std::uint32_t lastFirst = 0;
  for (const auto& [l, parts] : partsOfLevel) {
    EXPECT_EQ(parts.size(), 1u) << "level " << l;
    if (*parts.begin() == 0) lastFirst = l;
  }
  for (const auto& [l, parts] : partsOfLevel) EXPECT_EQ(*parts.begin(), l <= lastFirst ? 0u : 1u);
}

TEST(Partition, OnePartIsTheWholeMeshAndTooManyPartsOrABadDimensionAreRefused) {
  const Grid g = square(40);
  for (const PartitionMethod m : {PartitionMethod::CoordinateBisection, PartitionMethod::CuthillMcKee,
                                  PartitionMethod::Spectral, PartitionMethod::Metis}) {
    PartitionOptions o;
    o.method = m;
    o.dimension = 0;
    const PartitionResult r = partitionGrid(g, o);
    EXPECT_EQ(r.partCount, 1u);
    EXPECT_EQ(std::count(r.part.begin(), r.part.end(), 0u), std::ptrdiff_t(g.cellCount));
    EXPECT_EQ(r.cut, 0u);
    o.dimension = 12;  // 4096 parts
    EXPECT_THROW(partitionGrid(g, o), std::invalid_argument);
    o.dimension = 13;
    EXPECT_THROW(partitionGrid(g, o), std::invalid_argument);
    o.dimension = -1;
    EXPECT_THROW(partitionGrid(g, o), std::invalid_argument);
  }
  // Nearly one cell per part: the most parts the cells allow.
  const Grid tiny = square(20);
  int dim = 0;
  while ((2u << dim) <= tiny.cellCount) ++dim;
  for (const PartitionMethod m : {PartitionMethod::CoordinateBisection, PartitionMethod::Spectral}) {
    PartitionOptions o;
    o.method = m;
    o.dimension = dim;
    const PartitionResult r = partitionGrid(tiny, o);
    checkPartition(tiny, o, r);
  }
}

TEST(Partition, IsReproducible) {
  const Grid g = channel(1200);
  for (const PartitionMethod m : {PartitionMethod::CoordinateBisection, PartitionMethod::CuthillMcKee,
                                  PartitionMethod::Spectral, PartitionMethod::Metis}) {
    PartitionOptions o;
    o.method = m;
    o.dimension = 3;
    o.refineCut = m != PartitionMethod::Metis;
    EXPECT_EQ(partitionGrid(g, o).part, partitionGrid(g, o).part);
  }
}

TEST(Partition, CutRefinementOfAnyBisectionKeepsTheBoundAndLowersTheCut) {
  const Grid g = channel(3000);
  const DualGraph graph = dualGraph(g);
  const std::vector<std::uint32_t> w = halfEdges(g);
  std::uint64_t total = 0;
  for (const std::uint32_t x : w) total += x;
  // Bisections of three kinds: by x (a straight cut), by cell id parity (a cut almost everywhere) and by
  // blocks of ids; the bound leaves 2% of slack.
  const std::vector<Point2> centroid = cellCentroids(g, gridCellCorners(g));
  for (int kind = 0; kind < 3; ++kind) {
    std::vector<std::uint8_t> side(g.cellCount);
    std::uint64_t first = 0;
    for (std::uint32_t c = 0; c < g.cellCount; ++c) {
      side[c] = kind == 0 ? centroid[c].x > 2.0 : kind == 1 ? c % 2 : (c / 97) % 2;
      if (side[c] == 0) first += w[c];
    }
    const std::uint64_t bound = std::max(first, total - first) + total / 50;
    std::vector<std::uint8_t> before = side;
    const std::size_t cut = refineBisection(graph, w, side, bound, 10);
    std::size_t counted = 0, cutBefore = 0;
    for (const auto& [l, r] : g.edgeCells)
      if (l != kNoId && r != kNoId) {
        counted += side[l] != side[r];
        cutBefore += before[l] != before[r];
      }
    EXPECT_EQ(cut, counted) << "kind " << kind;
    EXPECT_LT(cut, cutBefore) << "kind " << kind;
    std::uint64_t weight[2] = {0, 0};
    std::uint32_t cells[2] = {0, 0};
    for (std::uint32_t c = 0; c < g.cellCount; ++c) weight[side[c]] += w[c], ++cells[side[c]];
    EXPECT_LE(std::max(weight[0], weight[1]), bound) << "kind " << kind;
    EXPECT_GE(std::min(cells[0], cells[1]), 10u) << "kind " << kind;
  }
}

TEST(Partition, MinimumDegreeOrderIsAPermutationAndAnyOrderGivesTheSameFiedlerPair) {
  const Grid g = channel(800);
  const DualGraph graph = dualGraph(g);
  const std::vector<std::uint32_t> order = minimumDegreeOrder(graph);
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], k);
  std::vector<std::uint32_t> identity(graph.vertexCount()), reversed(graph.vertexCount());
  for (std::uint32_t k = 0; k < identity.size(); ++k)
    identity[k] = k, reversed[k] = graph.vertexCount() - 1 - k;
  const FiedlerPair a = fiedlerPair(graph), b = fiedlerPair(graph, nullptr, identity),
                    c = fiedlerPair(graph, nullptr, reversed);
  EXPECT_NEAR(a.value, b.value, 1e-10);
  EXPECT_NEAR(a.value, c.value, 1e-10);
  double ab = 0, ac = 0;
  for (std::size_t i = 0; i < a.vector.size(); ++i)
    ab += a.vector[i] * b.vector[i], ac += a.vector[i] * c.vector[i];
  EXPECT_NEAR(std::abs(ab), 1.0, 1e-6);
  EXPECT_NEAR(std::abs(ac), 1.0, 1e-6);
  std::vector<std::uint32_t> bad = identity;
  bad[0] = bad[1];
  EXPECT_THROW(fiedlerPair(graph, nullptr, bad), std::invalid_argument);
}

class CancelAfter : public ProgressObserver {
 public:
  explicit CancelAfter(int reports) : left_(reports) {}
  void progress(std::string_view, std::size_t, std::size_t) override {
    --left_;
    ++reports;
  }
  bool cancelRequested() const override { return left_ <= 0; }
  int reports = 0;

 private:
  int left_;
};

TEST(Partition, ReportsProgressAndStopsWhenAskedTo) {
  const Grid g = square(2000);
  for (const PartitionMethod m : {PartitionMethod::CoordinateBisection, PartitionMethod::Spectral}) {
    CancelAfter never(1 << 30);
    PartitionOptions o;
    o.method = m;
    o.dimension = 3;
    o.progress = &never;
    partitionGrid(g, o);
    EXPECT_GE(never.reports, 7);
    CancelAfter soon(2);
    o.progress = &soon;
    EXPECT_THROW(partitionGrid(g, o), OperationCancelled);
  }
}

TEST(Partition, WeightedSplitTakesThePrefixNearestTheTarget) {
  // Against a full sort: keys with ties, weights 1..5.
  std::vector<double> key;
  std::vector<std::uint32_t> weight;
  for (std::uint32_t i = 0; i < 1000; ++i) {
    key.push_back(double((i * 7919u) % 97));
    weight.push_back(1 + (i * 31u) % 5);
  }
  std::vector<std::uint32_t> sorted(key.size());
  for (std::uint32_t i = 0; i < sorted.size(); ++i) sorted[i] = i;
  std::sort(sorted.begin(), sorted.end(),
            [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b] || (key[a] == key[b] && a < b); });
  std::uint64_t total = 0;
  for (const std::uint32_t w : weight) total += w;
  for (const std::uint64_t target :
       {std::uint64_t(0), std::uint64_t(1), total / 3, total / 2, total - 1, total}) {
    std::vector<std::uint32_t> order;
    const std::size_t k = weightedSplit(key, weight, target, 0, order);
    std::set<std::uint32_t> first(order.begin(), order.begin() + k),
        expected(sorted.begin(), sorted.begin() + k);
    EXPECT_EQ(first, expected) << "target " << target;
    // No other prefix is nearer the target.
    std::uint64_t prefix = 0;
    std::uint64_t chosen = 0;
    for (std::size_t i = 0; i < k; ++i) chosen += weight[sorted[i]];
    const auto distance = [&](std::uint64_t p) { return p > target ? p - target : target - p; };
    for (std::size_t i = 0; i <= sorted.size(); ++i) {
      EXPECT_GE(distance(prefix), distance(chosen)) << "target " << target << " prefix " << i;
      if (i < sorted.size()) prefix += weight[sorted[i]];
    }
  }
}

}  // namespace
}  // namespace harley
