// Shape measures against values known in closed form, and the mesh summary against the Euler counts.
#include <gtest/gtest.h>

#include <cmath>

#include "quality/CellQuality.h"
#include "support/Generators.h"
#include "support/MeshChecks.h"
#include "triangulate/Triangulation.h"

namespace harley {
namespace {

TEST(CellQuality, KnownTriangles) {
  const Point2 a{0, 0}, b{1, 0}, c{0.5, std::sqrt(3.0) / 2};
  EXPECT_NEAR(aspectRatio(a, b, c), 1.0, 1e-12);  // equilateral
  EXPECT_NEAR(minAngleDegrees(a, b, c), 60.0, 1e-10);
  EXPECT_NEAR(maxAngleDegrees(a, b, c), 60.0, 1e-10);
  // Right isosceles: R = sqrt(2)/2, r = (2 - sqrt(2))/2, so R/(2r) = sqrt(2)/(2(2 - sqrt(2))).
  const Point2 p{0, 0}, q{1, 0}, r{0, 1};
  EXPECT_NEAR(aspectRatio(p, q, r), std::sqrt(2.0) / (2 * (2 - std::sqrt(2.0))), 1e-12);
  EXPECT_NEAR(minAngleDegrees(p, q, r), 45.0, 1e-10);
  EXPECT_NEAR(maxAngleDegrees(p, q, r), 90.0, 1e-10);
  // The measure does not depend on orientation or scale.
  EXPECT_NEAR(aspectRatio(p, r, q), aspectRatio(p, q, r), 1e-12);
  EXPECT_NEAR(aspectRatio({0, 0}, {1e-9, 0}, {0, 1e-9}), aspectRatio(p, q, r), 1e-9);
  // A sliver: nearly 180 degrees, huge aspect ratio; a degenerate one: infinite.
  EXPECT_GT(maxAngleDegrees({0, 0}, {1, 0}, {0.5, 1e-9}), 179.99);
  EXPECT_GT(aspectRatio({0, 0}, {1, 0}, {0.5, 1e-9}), 1e8);
  EXPECT_TRUE(std::isinf(aspectRatio({0, 0}, {1, 0}, {2, 0})));
}

TEST(CellQuality, MeshSummaryMatchesTheTriangulation) {
  const std::vector<Point2> pts = test::uniformPoints(3000, 21);
  const Mesh mesh = triangulatePointCloud(pts, {}).mesh;
  const MeshQuality q = meshQuality(mesh);
  const std::size_t h = test::meshHull(mesh).size();
  EXPECT_EQ(q.cells, 2 * pts.size() - h - 2);
  EXPECT_EQ(q.edges, 3 * pts.size() - h - 3);
  EXPECT_EQ(q.boundaryEdges, h);
  EXPECT_EQ(q.points, pts.size());
  std::size_t histogramTotal = 0;
  for (std::size_t c : q.minAngleHistogram) histogramTotal += c;
  EXPECT_EQ(histogramTotal, q.cells);
  const std::vector<double> minAngles = cellMeasure(mesh, CellMeasure::MinAngle);
  ASSERT_EQ(minAngles.size(), q.cells);
  EXPECT_DOUBLE_EQ(*std::min_element(minAngles.begin(), minAngles.end()), q.minAngle);
  const std::vector<double> ar = cellMeasure(mesh, CellMeasure::AspectRatio);
  EXPECT_DOUBLE_EQ(*std::max_element(ar.begin(), ar.end()), q.maxAspectRatio);
  for (double v : ar) EXPECT_GE(v, 1.0 - 1e-12);
  const std::vector<double> area = cellMeasure(mesh, CellMeasure::Area);
  double total = 0;
  for (double v : area) {
    EXPECT_GT(v, 0.0);
    total += v;
  }
  EXPECT_NEAR(total, test::meshArea(mesh), 1e-12);
  // MinMax lowers (or keeps) the largest angle on this input; MaxMin maximises the smallest.
  TriangulationOptions minmax;
  minmax.criterion = SwapCriterion::MinMax;
  const MeshQuality m = meshQuality(triangulatePointCloud(pts, minmax).mesh);
  EXPECT_LE(m.maxAngle, q.maxAngle + 1e-9);
  EXPECT_GE(q.minAngle, m.minAngle - 1e-9);
}

}  // namespace
}  // namespace harley
