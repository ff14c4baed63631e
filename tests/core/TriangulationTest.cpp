// Property tests of point-cloud triangulation with exact oracles: validity of the structure, the empty
// circumcircle (MaxMin) or local optimality (MinMax), Euler counts, the exact convex hull, and the mapping of
// every input point, over random, clustered, degenerate and real inputs, in both insertion orders.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mesh/Connectivity.h"
#include "mesh/GridConversion.h"
#include "support/Generators.h"
#include "support/MeshChecks.h"
#include "support/TestData.h"
#include "triangulate/Inserter.h"
#include "triangulate/Triangulation.h"
#include "util/Errors.h"

namespace harley {
namespace {

using test::delaunayViolation;
using test::exactHull;
using test::localOptimalityViolation;
using test::meshHull;

struct Case {
  std::string name;
  std::vector<Point2> points;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"uniform_10", test::uniformPoints(10, 1)});
  c.push_back({"uniform_1000", test::uniformPoints(1000, 2)});
  c.push_back({"uniform_20000", test::uniformPoints(20000, 3)});
  c.push_back({"clusters", test::gaussianClusters(5000, 7, 0.01, 4)});
  c.push_back({"lattice_40", test::squareLattice(40)});
  c.push_back({"circle_200", test::circlePoints(200, 3.0)});
  c.push_back({"exact_cocircular", test::exactCocircularPoints()});
  c.push_back({"duplicates", test::withDuplicates(800, 3, 5)});
  c.push_back({"log_spread", test::logSpreadPoints(3000, 6)});
  c.push_back({"offset_1e9", test::offsetPoints(3000, 1e9, 7)});
  c.push_back({"tiny", test::uniformPoints(2000, 8, 0.0, 1e-12)});
  c.push_back({"huge", test::uniformPoints(2000, 9, -1e12, 1e12)});
  // A lattice whose rows are collinear and whose first points are all on one line (file order).
  std::vector<Point2> line = test::squareLattice(30);
  std::vector<Point2> collinearFirst;
  for (int k = 0; k < 200; ++k) collinearFirst.push_back({double(k), 0.0});
  collinearFirst.insert(collinearFirst.end(), line.begin(), line.end());
  c.push_back({"collinear_prefix", collinearFirst});
  for (const std::string& f : test::delaunatorFixtures())
    c.push_back({"fixture_" + f, test::readJsonPoints(test::testDataPath("delaunator-fixtures/" + f))});
  return c;
}

std::size_t distinctCount(const std::vector<Point2>& pts) {
  std::set<std::pair<double, double>> s;
  for (const Point2& p : pts) s.insert({p.x, p.y});
  return s.size();
}

void checkTriangulation(const Case& c, const TriangulationOptions& options) {
  SCOPED_TRACE(c.name);
  const PointCloudTriangulation r = triangulatePointCloud(c.points, options);
  const Mesh& mesh = r.mesh;
  std::string why;
  ASSERT_TRUE(mesh.isValid(&why)) << why;

  const std::size_t n = distinctCount(c.points);
  EXPECT_EQ(mesh.vertexCount(), n);
  EXPECT_EQ(r.duplicateCount, c.points.size() - n);
  for (std::size_t k = 0; k < c.points.size(); ++k) {
    ASSERT_LT(r.vertexOfInput[k], mesh.vertexCount());
    ASSERT_EQ(mesh.point(r.vertexOfInput[k]), c.points[k]);
  }

  EXPECT_EQ(meshHull(mesh), exactHull(c.points));
  const std::size_t h = exactHull(c.points).size();
  EXPECT_EQ(mesh.cellCount(), 2 * n - h - 2);
  const Grid grid = gridFromMesh(mesh);
  EXPECT_EQ(grid.edgeVertices.size(), 3 * n - h - 3);
  EXPECT_EQ(grid.cellCount, mesh.cellCount());
  EXPECT_EQ(unreachableCellCount(mesh), 0u);

  if (options.criterion == SwapCriterion::MaxMin) {
    EXPECT_EQ(delaunayViolation(mesh), "");
  }
  EXPECT_EQ(localOptimalityViolation(mesh, options.criterion), "");
}

class TriangulationProperties : public ::testing::TestWithParam<std::tuple<SwapCriterion, InsertionOrder>> {};

TEST_P(TriangulationProperties, HoldOnEveryInput) {
  TriangulationOptions options;
  options.criterion = std::get<0>(GetParam());
  options.order = std::get<1>(GetParam());
  for (const Case& c : cases()) checkTriangulation(c, options);
}

INSTANTIATE_TEST_SUITE_P(AllCriteriaAndOrders, TriangulationProperties,
                         ::testing::Combine(::testing::Values(SwapCriterion::MaxMin, SwapCriterion::MinMax),
                                            ::testing::Values(InsertionOrder::Spatial,
                                                              InsertionOrder::File)));

TEST(Triangulation, MaxMinResultDoesNotDependOnInsertionOrder) {
  // With no four points cocircular the Delaunay triangulation is unique.
  const std::vector<Point2> pts = test::uniformPoints(5000, 11);
  TriangulationOptions spatial, file;
  file.order = InsertionOrder::File;
  EXPECT_EQ(test::meshEdges(triangulatePointCloud(pts, spatial).mesh),
            test::meshEdges(triangulatePointCloud(pts, file).mesh));
}

TEST(Triangulation, MinMaxDiffersFromMaxMinWithTheSameCellsAndArea) {
  const std::vector<Point2> pts = test::uniformPoints(2000, 12);
  TriangulationOptions maxmin, minmax;
  minmax.criterion = SwapCriterion::MinMax;
  const Mesh a = triangulatePointCloud(pts, maxmin).mesh;
  const Mesh b = triangulatePointCloud(pts, minmax).mesh;
  EXPECT_NE(test::meshEdges(a), test::meshEdges(b));
  EXPECT_EQ(a.cellCount(), b.cellCount());
  EXPECT_NEAR(test::meshArea(a), test::meshArea(b), 1e-12);
}

TEST(Triangulation, InsertingOneByOneKeepsTheMeshValidAfterEveryPoint) {
  for (SwapCriterion criterion : {SwapCriterion::MaxMin, SwapCriterion::MinMax}) {
    std::vector<Point2> pts = test::uniformPoints(150, 13);
    const std::vector<Point2> lattice = test::squareLattice(6);
    pts.insert(pts.end(), lattice.begin(), lattice.end());  // points on edges and on vertices
    pts.push_back({-3.0, 0.5});                             // outside the hull, then on its lines
    pts.push_back({-3.0, -3.0});
    pts.push_back({10.0, -3.0});
    pts.push_back({3.5, -3.0});  // on a hull edge
    Mesh mesh;
    for (int k = 0; k < 3; ++k) mesh.addVertex(pts[k]);
    TriangleId hint = Inserter::makeFirstTriangle(mesh, 0, 1, 2);
    Inserter inserter(mesh, criterion);
    std::string why;
    for (std::size_t k = 3; k < pts.size(); ++k) {
      hint = inserter.insert(pts[k], hint).triangle;
      ASSERT_TRUE(mesh.isValid(&why)) << "after point " << k << ": " << why;
      ASSERT_EQ(localOptimalityViolation(mesh, criterion), "") << "after point " << k;
    }
  }
}

TEST(Triangulation, DuplicatesAreMergedAndCounted) {
  std::vector<Point2> pts = {{0, 0}, {1, 0}, {0, 1}, {0, 0}, {1, 0}, {0.25, 0.25}, {0.25, 0.25}, {0, 1}};
  const PointCloudTriangulation r = triangulatePointCloud(pts, {});
  EXPECT_EQ(r.duplicateCount, 4u);
  EXPECT_EQ(r.mesh.vertexCount(), 4u);
  EXPECT_EQ(r.vertexOfInput[0], r.vertexOfInput[3]);
  EXPECT_EQ(r.vertexOfInput[5], r.vertexOfInput[6]);
  EXPECT_EQ(r.mesh.cellCount(), 3u);
}

TEST(Triangulation, DegenerateInputsAreClearErrors) {
  const auto message = [](const std::vector<Point2>& pts) -> std::string {
    try {
      triangulatePointCloud(pts, {});
    } catch (const GeometryError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message({{0, 0}, {1, 1}, {2, 2}, {3, 3}, {1, 1}}).find("straight line"), std::string::npos);
  EXPECT_NE(message({{1, 1}, {1, 1}, {1, 1}}).find("same point"), std::string::npos);
  EXPECT_NE(message({{1, 1}, {2, 1}}).find("fewer than 3"), std::string::npos);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message({{0, 0}, {1, 0}, {nan, 1}}).find("point 3"), std::string::npos);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(message({{0, 0}, {1, 0}, {0, inf}}).find("not a finite number"), std::string::npos);
}

struct CountingObserver : ProgressObserver {
  std::size_t calls = 0, lastDone = 0;
  std::size_t cancelAfter = 0;  // 0: never
  void progress(std::string_view, std::size_t done, std::size_t) override {
    ++calls;
    lastDone = done;
  }
  bool cancelRequested() const override { return cancelAfter != 0 && calls >= cancelAfter; }
};

TEST(Triangulation, ReportsProgressAndCanBeCancelled) {
  const std::vector<Point2> pts = test::uniformPoints(100000, 14);
  CountingObserver watch;
  TriangulationOptions options;
  options.observer = &watch;
  triangulatePointCloud(pts, options);
  EXPECT_GT(watch.calls, 3u);
  EXPECT_EQ(watch.lastDone, pts.size());

  CountingObserver canceller;
  canceller.cancelAfter = 2;
  options.observer = &canceller;
  EXPECT_THROW(triangulatePointCloud(pts, options), OperationCancelled);
  EXPECT_LT(canceller.lastDone, pts.size());
}

TEST(Triangulation, GridOfAPointCloudHasTheHullAsItsOneCurve) {
  const std::vector<Point2> pts = test::uniformPoints(500, 15);
  const Mesh mesh = triangulatePointCloud(pts, {}).mesh;
  const Grid g = gridFromMesh(mesh);
  const std::size_t h = meshHull(mesh).size();
  ASSERT_EQ(g.curveStart.size(), 2u);
  EXPECT_EQ(g.curveStart[1], h);
  ASSERT_EQ(g.boundaryEdges.size(), h);
  for (std::size_t k = 0; k < h; ++k) {
    const auto& e = g.edgeVertices[g.boundaryEdges[k]];
    // Boundary order, counter-clockwise: hull vertex k to k+1, domain (c1) on the left, c2 empty.
    EXPECT_EQ(e[0], k);
    EXPECT_EQ(e[1], (k + 1) % h);
    EXPECT_NE(g.edgeCells[g.boundaryEdges[k]][0], kNoId);
    EXPECT_EQ(g.edgeCells[g.boundaryEdges[k]][1], kNoId);
  }
  // Every cell appears on exactly three edge sides.
  std::vector<int> sides(g.cellCount, 0);
  for (const auto& c : g.edgeCells)
    for (std::uint32_t cell : c)
      if (cell != kNoId) ++sides[cell];
  for (int s : sides) EXPECT_EQ(s, 3);
}

}  // namespace
}  // namespace harley

namespace harley {
namespace {}  // namespace
}  // namespace harley
