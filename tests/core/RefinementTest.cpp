// Steiner refinement with exact oracles: the mesh stays valid and the domain's area is conserved, every
// boundary curve is still a chain of constrained edges, the minimum-angle guarantee holds where it must,
// the cell limit is met exactly, it terminates on sharp corners and slits, and impossible requests are
// refused.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "domain/DomainTriangulation.h"
#include "io/GridFile.h"
#include "mesh/Connectivity.h"
#include "mesh/GridConversion.h"
#include "quality/CellQuality.h"
#include "refine/Refinement.h"
#include "support/Generators.h"
#include "support/MeshChecks.h"
#include "support/TestData.h"
#include "triangulate/Inserter.h"

namespace harley {
namespace {

using Curve = std::vector<Point2>;
using test::readAirfoil;
using test::signedArea;

Curve circle(double cx, double cy, double r, int n) { return test::circleCurve(cx, cy, r, n); }
double cellArea(const Mesh& m) { return test::meshArea(m); }

Domain makeDomain(const std::vector<Curve>& curves, SwapCriterion criterion = SwapCriterion::MaxMin) {
  std::vector<bool> ccw;
  for (const Curve& c : curves) ccw.push_back(signedArea(c) > 0);
  DomainOptions o;
  o.criterion = criterion;
  return triangulateDomain(curves, ccw, {}, o);
}

void checkStructure(const Domain& d, SwapCriterion criterion = SwapCriterion::MaxMin) {
  std::string why;
  ASSERT_TRUE(d.mesh.isValid(&why)) << why;
  // The criterion on every free edge between two cells: constrained Delaunay for MaxMin (the exact incircle
  // test), locally MinMax optimal for MinMax (decided by the rational oracle, not by the mechanism's rule).
  if (criterion == SwapCriterion::MinMax) {
    std::string first;
    ASSERT_EQ(test::countMinMaxViolationsExact(d.mesh, &first), 0u) << first;
  } else {
    for (TriangleId t = 0; t < d.mesh.triangleSlotCount(); ++t)
      for (int i = 0; i < 3; ++i)
        if (d.mesh.isCell(t) && !d.mesh.isConstrained(t, i) && d.mesh.isCell(d.mesh.triangle(t).n[i])) {
          ASSERT_FALSE(Inserter::shouldSwap(d.mesh, criterion, t, i))
              << "free edge " << i << " of cell " << t;
        }
  }
  for (const DomainCurve& c : d.curves)
    for (std::size_t p = 0; p < c.vertices.size(); ++p) {
      const EdgeRef e = findEdge(d.mesh, c.vertices[p], c.vertices[(p + 1) % c.vertices.size()]);
      ASSERT_TRUE(e.found());
      ASSERT_TRUE(d.mesh.isConstrained(e.triangle, e.index));
      ASSERT_TRUE(d.mesh.isCell(e.triangle));
    }
  std::vector<std::vector<VertexId>> curves;
  for (const DomainCurve& c : d.curves) curves.push_back(c.vertices);
  ASSERT_NO_THROW(parseGridText(formatGrid(gridFromDomain(d.mesh, curves)), "refined.grid"));
}

TEST(Refinement, MinimumAngleGuaranteeOnASquareWithAHole) {
  // Every input angle is at least 60 degrees (square corners, a 24-gon's 165), so the guarantee holds
  // everywhere; 30 degrees is beyond Ruppert's bound but reached in practice with off-centres.
  const Curve hole = circle(0.5, 0.5, 0.15, 24);
  const Curve outer = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const double holeArea = std::abs(signedArea(hole));
  for (double target : {20.7, 30.0}) {
    Domain d = makeDomain({hole, outer});
    RefinementOptions o;
    o.measure = ShapeMeasure::MinAngle;
    o.target = target;
    o.straightBoundary = true;
    const RefinementReport r = refineDomain(d, o);
    checkStructure(d);
    EXPECT_TRUE(r.targetReached) << r.stopReason;
    EXPECT_GE(meshQuality(d.mesh).minAngle, target - 1e-9);
    EXPECT_GT(d.mesh.cellCount(), 100u);
    EXPECT_NEAR(cellArea(d.mesh), 1.0 - holeArea, 1e-12);
  }
}

TEST(Refinement, StopsExactlyAtTheCellLimit) {
  for (std::size_t limit : {5000u, 4999u}) {
    Domain d = makeDomain({circle(0, 0, 1, 40)});
    RefinementOptions o;
    o.maxCells = limit;  // target 0: cells only
    const RefinementReport r = refineDomain(d, o);
    checkStructure(d);
    EXPECT_LE(d.mesh.cellCount(), limit);
    EXPECT_GE(d.mesh.cellCount(), limit - 1);  // circumcentres add two cells, segment splits one
    EXPECT_EQ(r.stopReason, "maximum number of cells reached");
  }
}

Curve everyNth(const Curve& c, std::size_t n) {
  Curve out;
  for (std::size_t k = 0; k < c.size(); k += n) out.push_back(c[k]);
  return out;
}

TEST(Refinement, AspectRatioTargetOnTheNlr7301FollowsTheCurvedShape) {
  // Coarse airfoils (every sixth point) so that refinement must split their segments.
  const Curve main = everyNth(readAirfoil("NLR7301-main.dat"), 6),
              flap = everyNth(readAirfoil("NLR7301-flap.dat"), 6);
  Domain d = makeDomain({main, flap, circle(0.5, 0, 20, 60)});
  const double polygonArea = cellArea(d.mesh);
  RefinementOptions o;
  o.target = 1.6;
  o.maxCells = 40000;
  std::vector<RefinementPass> passes;
  o.onPass = [&](const RefinementPass& p) { passes.push_back(p); };
  const RefinementReport r = refineDomain(d, o);
  checkStructure(d);
  EXPECT_GT(r.segmentSplits, 0u) << r.stopReason;
  ASSERT_FALSE(passes.empty());
  EXPECT_TRUE(passes.back().final);
  EXPECT_EQ(passes.back().cells, d.mesh.cellCount());
  // Split points on the spline leave the polygon's segments, so the domain's area changes a little; with
  // straight splits it does not.
  EXPECT_GT(std::abs(cellArea(d.mesh) - polygonArea), 1e-7);
  EXPECT_LT(std::abs(cellArea(d.mesh) - polygonArea), 1e-2);
  Domain straight = makeDomain({main, flap, circle(0.5, 0, 20, 60)});
  o.straightBoundary = true;
  refineDomain(straight, o);
  checkStructure(straight);
  EXPECT_NEAR(cellArea(straight.mesh), polygonArea, 1e-9 * polygonArea);
}

TEST(Refinement, TerminatesOnAOneDegreeWedgeAndASlit) {
  // A quadrilateral with a 1-degree corner at the origin.
  const double a = std::numbers::pi / 180.0;
  const Curve wedge = {{0, 0}, {6, 0}, {6, 0.3}, {5 * std::cos(a), 5 * std::sin(a)}};
  Domain d = makeDomain({wedge});
  RefinementOptions o;
  o.measure = ShapeMeasure::MinAngle;
  o.target = 25.0;
  o.straightBoundary = true;
  const RefinementReport r = refineDomain(d, o);
  checkStructure(d);
  EXPECT_GT(d.mesh.cellCount(), 20u);
  // Bad cells remain only at the sharp corner.
  for (TriangleId t = 0; t < d.mesh.triangleSlotCount(); ++t) {
    if (!d.mesh.isCell(t)) continue;
    const Triangle& T = d.mesh.triangle(t);
    if (minAngleDegrees(d.mesh.point(T.v[0]), d.mesh.point(T.v[1]), d.mesh.point(T.v[2])) >= 25.0 - 1e-9)
      continue;
    bool atCorner = false;
    for (VertexId v : T.v) atCorner |= d.mesh.point(v) == Point2{0, 0};
    EXPECT_TRUE(atCorner) << "a bad cell away from the sharp corner";
  }
  EXPECT_FALSE(r.targetReached);
  EXPECT_NE(r.stopReason.find("cannot be reached"), std::string::npos);

  const Curve slit = {{0.2, 0.5}, {0.8, 0.5001}, {0.8, 0.5002}};
  const Curve outer = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  Domain s = makeDomain({slit, outer});
  refineDomain(s, o);
  checkStructure(s);
  EXPECT_GT(s.mesh.cellCount(), 10u);
}

TEST(Refinement, MinMaxRefinementKeepsFreeEdgesLocallyOptimal) {
  Domain d = makeDomain({circle(0, 0, 1, 30)}, SwapCriterion::MinMax);
  RefinementOptions o;
  o.criterion = SwapCriterion::MinMax;
  o.maxCells = 2000;
  const std::size_t cellsBefore = d.mesh.cellCount();
  const RefinementReport r = refineDomain(d, o);
  checkStructure(d, SwapCriterion::MinMax);
  // It must have refined: a mesh left as it was would pass the check above trivially.
  EXPECT_GT(r.circumcentres, 0u);
  EXPECT_GT(d.mesh.cellCount(), cellsBefore + 1000);
  EXPECT_LE(d.mesh.cellCount(), o.maxCells);
}

TEST(Refinement, ImpossibleRequestsAreRefused) {
  Domain d = makeDomain({circle(0, 0, 1, 10)});
  RefinementOptions o;
  EXPECT_THROW(refineDomain(d, o), std::invalid_argument);  // neither target nor limit
  o.target = 0.5;
  EXPECT_THROW(refineDomain(d, o), std::invalid_argument);  // aspect ratio below 1
  o.measure = ShapeMeasure::MinAngle;
  o.target = 61;
  EXPECT_THROW(refineDomain(d, o), std::invalid_argument);
}

}  // namespace
}  // namespace harley
