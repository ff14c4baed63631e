// MinMax local optimality decided by the rational oracle (tests/support/MeshChecks), not by the mechanism's
// rule: the regression test of issue 10, defect 3 (robustness2 had 26 interior edges of strictly convex
// quadrilaterals whose swap would lower the larger maximum angle), every delaunator fixture in both insertion
// orders, and hard generated clouds.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/Generators.h"
#include "support/MeshChecks.h"
#include "support/TestData.h"
#include "triangulate/Triangulation.h"

namespace harley {
namespace {

std::string fixturePath(const std::string& name) { return test::testDataPath("delaunator-fixtures/" + name); }

std::size_t violations(const std::vector<Point2>& points, InsertionOrder order, std::string* first) {
  TriangulationOptions options;
  options.criterion = SwapCriterion::MinMax;
  options.order = order;
  const PointCloudTriangulation r = triangulatePointCloud(points, options);
  std::string why;
  EXPECT_TRUE(r.mesh.isValid(&why)) << why;
  return test::countMinMaxViolationsExact(r.mesh, first);
}

TEST(MinMaxOptimality, MinMaxIsLocallyOptimalOnNearDuplicatePoints) {
  // Issue 10, defect 3: robustness2 holds points 5e-17 apart; the floating-point decision with a tolerance
  // left 26 edges whose swap lowers the larger maximum angle (e.g. from 178.48 to 107.66 degrees).
  const std::vector<Point2> points = test::readJsonPoints(fixturePath("robustness2.json"));
  for (InsertionOrder order : {InsertionOrder::Spatial, InsertionOrder::File}) {
    std::string first;
    EXPECT_EQ(violations(points, order, &first), 0u) << first;
  }
}

TEST(MinMaxOptimality, EveryDelaunatorFixtureInBothOrders) {
  for (const std::string& name : test::delaunatorFixtures()) {
    SCOPED_TRACE(name);
    const std::vector<Point2> points = test::readJsonPoints(fixturePath(name));
    for (InsertionOrder order : {InsertionOrder::Spatial, InsertionOrder::File}) {
      std::string first;
      EXPECT_EQ(violations(points, order, &first), 0u) << first;
    }
  }
}

TEST(MinMaxOptimality, HardGeneratedClouds) {
  // Near-duplicates around a few centres, a lattice with ulp-perturbed copies, cocircular points, a 1e9
  // offset and a spread of magnitudes.
  std::vector<Point2> near;
  const std::vector<Point2> base = test::uniformPoints(300, 71, 0.25, 0.45);
  for (const Point2& p : base)
    for (int k = 0; k < 3; ++k) near.push_back({p.x + 5e-17 * k, p.y - 5e-17 * k});
  std::vector<Point2> lattice = test::squareLattice(20);
  for (const Point2& p : test::squareLattice(20)) lattice.push_back({p.x + 0x1p-40, p.y});
  const std::vector<std::vector<Point2>> clouds = {near,
                                                   lattice,
                                                   test::exactCocircularPoints(),
                                                   test::circlePoints(300, 3.0),
                                                   test::offsetPoints(2000, 1e9, 72),
                                                   test::logSpreadPoints(2000, 73),
                                                   test::withDuplicates(500, 3, 74)};
  for (std::size_t k = 0; k < clouds.size(); ++k) {
    SCOPED_TRACE("cloud " + std::to_string(k));
    for (InsertionOrder order : {InsertionOrder::Spatial, InsertionOrder::File}) {
      std::string first;
      EXPECT_EQ(violations(clouds[k], order, &first), 0u) << first;
    }
  }
}

}  // namespace
}  // namespace harley
