// The causes of the held-out runs' shortfalls (issue 20, item 3; harley_bench_heldout_partition), each on
// the shape that showed it.
//
// The band: the cut refinement on a shape whose cheap cuts lie far from where a method's median split
// falls. A spiky star polygon of 200 corners
// refined to 20,000 cells: its long spikes put the narrow necks that a balanced cut can use more than the
// refinement's band (64 steps of the dual graph) away from the Fiedler vector's median, so a refinement
// that only looks at the band keeps a cut several times METIS's. The yardstick is METIS's recursive
// bisection of the same graph with the same tolerance.
//
// The tolerance: each bisection had a fixed share, (1 + tolerance)^(1/levels), of the load tolerance, and
// what one bisection left unused was lost; the share is now a budget carried down, so that a bisection may
// use what its parent left while no part passes 1 + tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "domain/DomainTriangulation.h"
#include "mesh/GridConversion.h"
#include "partition/Bisection.h"
#include "partition/Partition.h"
#include "refine/Refinement.h"
#include "support/Shapes.h"

namespace harley {
namespace {

Grid spikyGrid() {
  const test::Shape shape = test::spikyPolygon(200, 1);
  Domain d = triangulateDomain(shape.curves, test::orientations(shape), shape.interior, DomainOptions{});
  RefinementOptions o;
  o.maxCells = 20000;
  o.straightBoundary = true;
  refineDomain(d, o);
  std::vector<std::vector<VertexId>> boundary;
  for (const DomainCurve& c : d.curves) boundary.push_back(c.vertices);
  return gridFromDomain(d.mesh, boundary);
}

// The test's own cut and heaviest half.
struct Count {
  std::size_t cut = 0;
  std::size_t larger = 0;
};

Count count(const Grid& g, const std::vector<std::uint32_t>& part) {
  Count c;
  std::size_t first = 0;
  for (const std::uint32_t p : part) first += p == 0;
  c.larger = std::max(first, part.size() - first);
  for (const auto& [l, r] : g.edgeCells)
    if (l != kNoId && r != kNoId && part[l] != part[r]) ++c.cut;
  return c;
}

TEST(PartitionHeldOut, SpectralWithCutRefinementFindsANeckBeyondTheBand) {
  const Grid g = spikyGrid();
  ASSERT_GT(g.cellCount, 19000u);
  // The tolerance of the first of three bisections into 8 parts: (1.03)^(1/3) - 1.
  const double tolerance = std::pow(1.03, 1.0 / 3.0) - 1.0;
  const DualGraph graph = dualGraph(g);
  const std::vector<std::uint32_t> weights = cellWeights(g, PartitionBalance::Cells);
  const Count metis = count(g, metisPartition(graph, weights, 2, MetisScheme::RecursiveBisection, tolerance));

  PartitionOptions o;
  o.dimension = 1;
  o.method = PartitionMethod::Spectral;
  o.refineCut = true;
  o.tolerance = tolerance;
  for (const SpectralSolver solver : {SpectralSolver::Multilevel, SpectralSolver::Exact}) {
    o.spectralSolver = solver;
    const PartitionResult r = partitionGrid(g, o);
    const Count own = count(g, r.part);
    EXPECT_EQ(own.cut, r.cut);
    EXPECT_LE(double(own.larger), std::ceil(0.5 * g.cellCount * (1.0 + tolerance)));
    // Refined in the band alone the multilevel split (cut 34) came to 16, METIS's 5; refined whole too, 8.
    EXPECT_LE(own.cut, 2 * metis.cut)
        << "METIS " << metis.cut << ", the unrefined split " << r.bisections[0].cutBefore;
  }
}

TEST(PartitionHeldOut, TheToleranceIsABudgetCarriedDownTheRecursion) {
  const Grid g = spikyGrid();
  const double tolerance = 0.03;
  for (const PartitionMethod method : {PartitionMethod::CoordinateBisection, PartitionMethod::Spectral}) {
    PartitionOptions o;
    o.dimension = 3;
    o.method = method;
    o.refineCut = true;
    o.tolerance = tolerance;
    const PartitionResult r = partitionGrid(g, o);
    // No part passes the tolerance (unit weights: the test's own count of cells per part).
    std::vector<std::size_t> cells(8, 0);
    for (const std::uint32_t p : r.part) ++cells.at(p);
    const auto heaviest = static_cast<std::size_t>(std::floor((1.0 + tolerance) * g.cellCount / 8.0));
    for (const std::size_t c : cells) EXPECT_LE(c, heaviest);
    EXPECT_EQ(count(g, r.part).cut, r.cut);
    // Some bisection below the root used more than a fixed share would have let it (one cell over it
    // being the granularity any bisection may miss by).
    bool overFixedShare = false;
    for (const BisectionRecord& b : r.bisections) {
      const double share = 0.5 * b.cells * std::pow(1.0 + tolerance, 1.0 / 3.0);
      if (b.level > 0 && double(std::max(b.firstWeight, b.secondWeight)) > std::ceil(share) + 1)
        overFixedShare = true;
    }
    EXPECT_TRUE(overFixedShare) << "method " << int(method)
                                << ": every bisection kept within its fixed share";
  }
}

}  // namespace
}  // namespace harley
