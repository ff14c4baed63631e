// Refinement of a region keeps the mesh's quality at the region's border (issue 17, defect B): the cells
// it makes that straddle the border, or lie just outside it, are no worse than the mesh was before the
// edit or the target, whichever is laxer; and the report says what was reached, "target reached" only when
// it was. The angles are computed here from the coordinates (long double, law of cosines), apart from the
// refiner's measure.
#include <gtest/gtest.h>

#include <cmath>

#include "EditTestSupport.h"
#include "io/PointFile.h"
#include "support/Generators.h"
#include "support/MeshChecks.h"
#include "support/TestData.h"

namespace harley::test::edit {
namespace {

// The smallest angle of a cell in degrees, by the law of cosines in long double.
long double smallestAngle(const Mesh& m, TriangleId t) {
  const Triangle& T = m.triangle(t);
  long double len2[3];
  for (int k = 0; k < 3; ++k) {
    const Point2 &p = m.point(T.v[next3(k)]), &q = m.point(T.v[prev3(k)]);
    const long double dx = (long double)p.x - q.x, dy = (long double)p.y - q.y;
    len2[k] = dx * dx + dy * dy;  // the side opposite corner k
  }
  long double smallest = 180.0L;
  for (int k = 0; k < 3; ++k) {
    const long double a2 = len2[k], b2 = len2[(k + 1) % 3], c2 = len2[(k + 2) % 3];
    const long double c = std::clamp((b2 + c2 - a2) / (2.0L * std::sqrt(b2 * c2)), -1.0L, 1.0L);
    smallest = std::min(smallest, std::acos(c) * 180.0L / std::numbers::pi_v<long double>);
  }
  return smallest;
}

struct Angles {
  long double mesh = 180.0L, region = 180.0L;
};
Angles smallestAngles(const Mesh& m, const Region& region) {
  Angles a;
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    const long double x = smallestAngle(m, t);
    a.mesh = std::min(a.mesh, x);
    // The region's cells: the centroid inside, computed here.
    const Triangle& T = m.triangle(t);
    const Point2 g{(m.point(T.v[0]).x + m.point(T.v[1]).x + m.point(T.v[2]).x) / 3.0,
                   (m.point(T.v[0]).y + m.point(T.v[1]).y + m.point(T.v[2]).y) / 3.0};
    const Point2 &lo = region.points()[0], &hi = region.points()[1];
    if (lo.x <= g.x && g.x <= hi.x && lo.y <= g.y && g.y <= hi.y) a.region = std::min(a.region, x);
  }
  return a;
}

Domain case3(SwapCriterion criterion, double minAngle) {
  const PointInput input = readPointFile(test::sourcePath("examples/case3.input"));
  std::vector<std::vector<Point2>> curves;
  std::vector<bool> ccw;
  for (const InputCurve& c : input.curves) {
    curves.push_back(c.points);
    ccw.push_back(test::signedArea(c.points) > 0);
  }
  DomainOptions o;
  o.criterion = criterion;
  Domain d = triangulateDomain(curves, ccw, input.interior, o);
  RefinementOptions r;
  r.measure = ShapeMeasure::MinAngle;
  r.target = minAngle;
  r.criterion = criterion;
  refineDomain(d, r);
  return d;
}

// The box round every curve but the outer one, 5% wider on each side.
Region boxRoundTheInnerCurves(const Domain& d) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (std::size_t k = 0; k + 1 < d.curves.size(); ++k)
    for (VertexId v : d.curves[k].vertices) {
      x0 = std::min(x0, d.mesh.point(v).x);
      x1 = std::max(x1, d.mesh.point(v).x);
      y0 = std::min(y0, d.mesh.point(v).y);
      y1 = std::max(y1, d.mesh.point(v).y);
    }
  const double mx = 0.05 * (x1 - x0), my = 0.05 * (y1 - y0);
  return Region::box({x0 - mx, y0 - my}, {x1 + mx, y1 + my});
}

// Refines the region and checks everything the issue asks: a valid mesh and curves, the criterion kept,
// the smallest angle at least min(before, target) when refinement was not cut short by the cell limit,
// and a report that tells the truth about it.
void refineAndCheck(Domain& d, SwapCriterion criterion, const Region& box, double target, std::size_t cells,
                    const std::string& label) {
  const long double before = smallestAngles(d.mesh, box).mesh;
  DomainEditor editor(d, criterion);
  RegionRefinementOptions o;
  o.refinement.measure = ShapeMeasure::MinAngle;
  o.refinement.target = target;
  o.maxNewCells = cells;
  const EditResult r = editor.refineRegion(box, o);
  ASSERT_TRUE(r.ok()) << label << ": " << r.message;
  ASSERT_TRUE(r.refinement && r.regionQuality);
  EXPECT_EQ(validity(d.mesh), "") << label;
  EXPECT_EQ(curveProblem(d), "") << label;
  if (criterion == SwapCriterion::MaxMin) {
    EXPECT_TRUE(nonDelaunayEdges(d.mesh).empty()) << label;
  } else {
    EXPECT_EQ(countMinMaxViolationsExact(d.mesh), 0u) << label;
  }
  const Angles after = smallestAngles(d.mesh, box);
  const long double floor = std::min<long double>(before, target) - 1e-9L;
  const std::string& why = r.refinement->stopReason;
  // What the edit says it reached is what the mesh has.
  EXPECT_NEAR(double(after.mesh), r.regionQuality->meshAfter, 1e-6) << label;
  EXPECT_NEAR(double(after.region), r.regionQuality->region, 1e-6) << label;
  EXPECT_NEAR(double(before), r.regionQuality->meshBefore, 1e-6) << label;
  EXPECT_EQ(r.regionQuality->meshWorse, after.mesh < before - 1e-9L) << label << ": " << why;
  const bool claimed = why.find("target reached") != std::string::npos;
  EXPECT_EQ(claimed, r.refinement->targetReached) << label << ": " << why;
  if (claimed) {
    EXPECT_GE(after.region, target - 1e-9L) << label << ": " << why;
    EXPECT_GE(after.mesh, floor) << label << ": " << why;
  }
  if (r.refinement->stop != RefinementStop::CellLimit) {
    EXPECT_GE(after.mesh, floor) << label << ": the border made the mesh worse: " << why;
  }
  if (after.mesh < floor) {
    EXPECT_FALSE(claimed) << label << ": " << why;
  }
  std::cout << label << ": smallest angle " << double(before) << " -> " << double(after.mesh) << " (region "
            << double(after.region) << "), " << why << "\n";
}

// The reproduction: Case 3 refined to 25 degrees, a box round the three elements refined to 30 with
// at most 3000 new cells. Before the fix it said "target reached" with the mesh's smallest angle at 9.65
// degrees (2.99 for a target of 33.5).
TEST(RegionRefinement, Case3TheBorderOfABoxRoundTheElementsIsNoWorseThanTheMeshWas) {
  for (SwapCriterion criterion : {SwapCriterion::MaxMin, SwapCriterion::MinMax}) {
    for (double target : {30.0, 33.5}) {
      Domain d = case3(criterion, 25.0);
      const Region box = boxRoundTheInnerCurves(d);
      refineAndCheck(d, criterion, box, target, 3000,
                     std::string(criterion == SwapCriterion::MaxMin ? "MaxMin" : "MinMax") +
                         " case 3, target " + std::to_string(target));
    }
  }
}

// Random boxes on random domains (a square, one with holes, an airfoil), both criteria.
TEST(RegionRefinement, RandomBoxesOnRandomDomainsKeepTheMeshsQuality) {
  std::mt19937_64 rng(17);
  for (SwapCriterion criterion : {SwapCriterion::MaxMin, SwapCriterion::MinMax}) {
    for (int trial = 0; trial < 6; ++trial) {
      Domain d = trial % 3 == 0   ? squareDomain(criterion, 300 + 50 * trial)
                 : trial % 3 == 1 ? holeyDomain(criterion, 400 + 50 * trial)
                                  : airfoilDomain(criterion, 500 + 50 * trial);
      double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
      for (VertexId v : d.curves.back().vertices) {
        x0 = std::min(x0, d.mesh.point(v).x);
        x1 = std::max(x1, d.mesh.point(v).x);
        y0 = std::min(y0, d.mesh.point(v).y);
        y1 = std::max(y1, d.mesh.point(v).y);
      }
      std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1), size(0.15, 0.5);
      const double cx = ux(rng), cy = uy(rng), w = size(rng) * (x1 - x0), h = size(rng) * (y1 - y0);
      const Region box = Region::box({cx - w / 2, cy - h / 2}, {cx + w / 2, cy + h / 2});
      const double target = std::uniform_real_distribution<double>(26.0, 33.0)(rng);
      refineAndCheck(d, criterion, box, target, 20000,
                     std::string(criterion == SwapCriterion::MaxMin ? "MaxMin" : "MinMax") + " trial " +
                         std::to_string(trial));
    }
  }
}

}  // namespace
}  // namespace harley::test::edit
