// The order in which solution-adaptive refinement (Case 4) takes its cells: the manual's rule is the cell
// with the largest measure first, and the engine keeps it to within its queue's resolution (k buckets per
// doubling of the measure: every cell taken has a measure of at least the largest one in the mesh divided by
// 2^(1/k), RefinementMeasure::queueResolution). Checked at every cell the loop takes, by an oracle written
// apart from the engine: it scans every cell of the mesh as it is at that moment and computes the measure
// from the vertices' U itself (the density's largest jump along an edge times the area to the power / 2, in
// long double), not by the engine's measure or queue.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "domain/DomainTriangulation.h"
#include "mesh/GridConversion.h"
#include "refine/Refinement.h"
#include "solution/Adaptation.h"

namespace harley {
namespace {

using Field = std::function<Conserved(const Point2&)>;

// The channel [0,4] x [0,1] refined by aspect ratio to about `cells` cells, as a grid file holds it.
Grid channelGrid(std::size_t cells) {
  const std::vector<Point2> outer{{0, 0}, {4, 0}, {4, 1}, {0, 1}};
  Domain domain = triangulateDomain({outer}, {true}, {}, {});
  RefinementOptions r;
  r.maxCells = cells;
  refineDomain(domain, r);
  return gridFromDomain(domain.mesh, {domain.curves[0].vertices});
}

// Two oblique fronts of width 0.02, as a reflected shock has, and a smooth wave: the largest measures are
// along two lines in the first, everywhere in the second.
Conserved fronts(const Point2& p) {
  const double a = std::tanh((p.y - 1.0 + 0.55 * p.x) / 0.02),
               b = std::tanh((p.y - 0.4 * (p.x - 1.8)) / 0.02);
  const double rho = 1.0 + 0.35 * (1.0 + a) + 0.3 * (1.0 + b);
  return conservedFromPrimitive(rho, 2.9 - 0.2 * (1.0 + a), -0.25 * (1.0 + a), rho * rho, kDefaultGamma);
}
Conserved wave(const Point2& p) {
  const double rho = 1.0 + 0.3 * std::sin(3.0 * p.x) * std::cos(4.0 * p.y);
  return conservedFromPrimitive(rho, 1.0, 0.2, 1.0 + 0.2 * rho, kDefaultGamma);
}

// The oracle's density divided difference of cell t: max |rho_i - rho_j| over its edges times area^(power/2).
long double oracleMeasure(const Mesh& mesh, const std::vector<Conserved>& values, TriangleId t,
                          double power) {
  const Triangle& T = mesh.triangle(t);
  const Point2 &a = mesh.point(T.v[0]), &b = mesh.point(T.v[1]), &c = mesh.point(T.v[2]);
  const long double area =
      0.5L * ((static_cast<long double>(b.x) - a.x) * (static_cast<long double>(c.y) - a.y) -
              (static_cast<long double>(b.y) - a.y) * (static_cast<long double>(c.x) - a.x));
  const long double ra = values[T.v[0]].rho, rb = values[T.v[1]].rho, rc = values[T.v[2]].rho;
  const long double jump = std::max({std::fabs(ra - rb), std::fabs(rb - rc), std::fabs(rc - ra)});
  return jump * std::pow(area, static_cast<long double>(power) / 2.0L);
}

struct OrderCheck {
  std::size_t taken = 0;
  std::size_t outOfOrder = 0;
  long double worstRatio = 1.0L;  // the smallest (taken measure) / (largest measure in the mesh)
};

OrderCheck adaptAndCheckOrder(const Field& field, std::size_t startCells, std::size_t maxCells,
                              double power) {
  const Grid grid = channelGrid(startCells);
  Solution solution;
  for (const Point2& p : grid.points) solution.values.push_back(field(p));
  AdaptiveDomain a = adaptiveDomainFromGrid(grid, solution);
  const InputSolution input(a.domain.mesh, a.values);
  AdaptationOptions o;
  o.maxCells = maxCells;
  o.measure.ival = 6;  // density divided difference
  o.measure.power = power;
  const std::vector<double> noScalars;
  const int resolution = SolutionRefinementMeasure(o.measure, 0.0, noScalars).queueResolution();
  // What the queue promises, with room for the rounding of log2 at a bucket's edge and of the two
  // computations of the measure (the engine's in double, the oracle's in long double).
  const long double bound = std::exp2(-1.0L / resolution) * (1.0L - 1e-12L);
  OrderCheck check;
  o.onTakeCell = [&](TriangleId taken) {
    const Mesh& mesh = a.domain.mesh;
    long double largest = 0.0L;
    for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
      if (mesh.isCell(t)) largest = std::max(largest, oracleMeasure(mesh, a.values, t, power));
    ASSERT_TRUE(mesh.isCell(taken));
    const long double ratio = oracleMeasure(mesh, a.values, taken, power) / largest;
    ++check.taken;
    check.worstRatio = std::min(check.worstRatio, ratio);
    if (ratio < bound) ++check.outOfOrder;
  };
  const RefinementReport report = adaptDomain(a.domain, a.values, input, o);
  std::string why;
  EXPECT_TRUE(a.domain.mesh.isValid(&why)) << why;
  EXPECT_EQ(report.stop, RefinementStop::CellLimit);
  EXPECT_EQ(a.values.size(), a.domain.mesh.vertexCount());
  return check;
}

TEST(AdaptationOrder, EveryCellTakenHasTheLargestMeasureToWithinTheQueuesResolution) {
  for (const double power : {0.0, 0.5, 1.0}) {
    const OrderCheck fronted = adaptAndCheckOrder(fronts, 500, 2000, power);
    EXPECT_GT(fronted.taken, 600u);
    EXPECT_EQ(fronted.outOfOrder, 0u) << "power " << power << ": worst ratio " << double(fronted.worstRatio);
    const OrderCheck waved = adaptAndCheckOrder(wave, 500, 2000, power);
    EXPECT_GT(waved.taken, 600u);
    EXPECT_EQ(waved.outOfOrder, 0u) << "power " << power << ": worst ratio " << double(waved.worstRatio);
  }
}

}  // namespace
}  // namespace harley
