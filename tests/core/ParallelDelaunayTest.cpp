// The Delaunay triangulation made in two halves at once and merged (issue 20 item 5,
// triangulate/ParallelDelaunay.h): on inputs in general position the same triangles as the run in order
// (as sets of input-point triples); on lattices, cocircular, duplicated and degenerate inputs a valid
// structure whose every interior edge passes the exact incircle test (locally Delaunay, so Delaunay), with
// the run in order's hull and cell count; and the run in order when the merge's own check fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>
#include <string>
#include <vector>

#include "support/Generators.h"
#include "support/MeshChecks.h"
#include "support/TestData.h"
#include "triangulate/Triangulation.h"
#include "util/Errors.h"

namespace harley {
namespace {

using Corner = std::pair<double, double>;
using TriangleKey = std::array<Corner, 3>;

std::set<TriangleKey> triangleSet(const Mesh& mesh) {
  std::set<TriangleKey> set;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    TriangleKey key;
    for (int i = 0; i < 3; ++i)
      key[i] = {mesh.point(mesh.triangle(t).v[i]).x, mesh.point(mesh.triangle(t).v[i]).y};
    std::sort(key.begin(), key.end());
    set.insert(key);
  }
  return set;
}

PointCloudTriangulation run(const std::vector<Point2>& points, unsigned threads, bool spoil = false) {
  TriangulationOptions options;
  options.threads = threads;
  options.parallelFromPoints = 3;  // the halves for every size here
  options.spoilMergeForTesting = spoil;
  return triangulatePointCloud(points, options);
}

// What every result must be, whichever path made it: valid, Delaunay by the exact oracle, every input point
// at a vertex with its coordinates, and the in-order run's vertex, cell and duplicate counts and hull.
void expectDelaunayLikeInOrder(const std::vector<Point2>& points, const PointCloudTriangulation& two,
                               const PointCloudTriangulation& one) {
  std::string why;
  ASSERT_TRUE(two.mesh.isValid(&why)) << why;
  EXPECT_EQ(test::delaunayViolation(two.mesh), "");
  EXPECT_EQ(two.mesh.vertexCount(), one.mesh.vertexCount());
  EXPECT_EQ(two.mesh.cellCount(), one.mesh.cellCount());
  EXPECT_EQ(two.duplicateCount, one.duplicateCount);
  EXPECT_EQ(test::meshHull(two.mesh), test::meshHull(one.mesh));
  ASSERT_EQ(two.vertexOfInput.size(), points.size());
  for (std::size_t k = 0; k < points.size(); ++k) ASSERT_EQ(two.mesh.point(two.vertexOfInput[k]), points[k]);
}

struct Input {
  std::string name;
  std::vector<Point2> points;
};

TEST(ParallelDelaunay, GeneralPositionGivesTheInOrderTrianglesFromTheHalves) {
  std::vector<Input> inputs;
  for (std::size_t n : {10u, 100u, 1000u, 20000u, 60000u})
    for (std::uint64_t seed : {1u, 2u, 3u})
      inputs.push_back({"uniform", test::uniformPoints(n, seed * 7 + n)});
  inputs.push_back({"clusters", test::gaussianClusters(20000, 9, 0.01, 4)});
  inputs.push_back({"clusters_tight", test::gaussianClusters(5000, 3, 1e-4, 5)});
  inputs.push_back({"offset_1e9", test::offsetPoints(5000, 1e9, 7)});
  inputs.push_back({"log_spread", test::logSpreadPoints(5000, 6)});
  inputs.push_back({"tiny", test::uniformPoints(3000, 8, 0.0, 1e-12)});
  inputs.push_back({"huge", test::uniformPoints(3000, 9, -1e12, 1e12)});
  inputs.push_back({"duplicates", test::withDuplicates(3000, 3, 5)});
  for (const Input& input : inputs) {
    SCOPED_TRACE(input.name + " n=" + std::to_string(input.points.size()));
    const PointCloudTriangulation one = run(input.points, 1);
    const PointCloudTriangulation two = run(input.points, 2);
    EXPECT_EQ(one.path, TriangulationPath::InOrder);
    EXPECT_EQ(two.path, TriangulationPath::Halves);
    EXPECT_GT(two.mergePoints, 0u);
    expectDelaunayLikeInOrder(input.points, two, one);
    EXPECT_TRUE(triangleSet(two.mesh) == triangleSet(one.mesh));
  }
}

TEST(ParallelDelaunay, DegenerateInputsGiveAValidDelaunayTriangulation) {
  std::vector<Input> inputs;
  inputs.push_back({"lattice_150", test::squareLattice(150)});
  inputs.push_back({"lattice_7", test::squareLattice(7)});
  inputs.push_back({"circle_500", test::circlePoints(500, 3.0)});
  inputs.push_back({"exact_cocircular", test::exactCocircularPoints()});
  inputs.push_back({"many_copies", test::withDuplicates(500, 9, 11)});
  // Many points on the median line itself, and columns of collinear points either side of it.
  std::vector<Point2> columns;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 60; ++j) columns.push_back({double(i % 5) * 0.25, j * 0.1 + i * 1e-3});
  inputs.push_back({"columns", columns});
  std::vector<Point2> onLine = test::uniformPoints(2000, 12);
  for (int j = 0; j < 500; ++j) onLine.push_back({0.5, j / 500.0});
  inputs.push_back({"on_the_median", onLine});
  std::vector<Point2> thin = test::uniformPoints(4000, 13);
  for (Point2& p : thin) p.y *= 1e-13;  // a strip 1e-13 wide
  inputs.push_back({"thin_strip", thin});
  std::vector<Point2> tall = test::uniformPoints(4000, 14);
  for (Point2& p : tall) p.x *= 1e-13;  // cut across the thin direction
  inputs.push_back({"tall_strip", tall});
  for (const std::string& f : test::delaunatorFixtures())
    inputs.push_back({f, test::readJsonPoints(test::testDataPath("delaunator-fixtures/" + f))});
  std::size_t halves = 0;
  for (const Input& input : inputs) {
    SCOPED_TRACE(input.name + " n=" + std::to_string(input.points.size()));
    const PointCloudTriangulation one = run(input.points, 1);
    const PointCloudTriangulation two = run(input.points, 2);
    expectDelaunayLikeInOrder(input.points, two, one);
    halves += two.path == TriangulationPath::Halves ? 1 : 0;
  }
  // Not every degenerate input may take the halves (a half can be collinear), but most must: a merge that
  // always gave up would pass the checks above without being tested by them.
  EXPECT_GE(halves, inputs.size() - 3);
}

// Points stored row by row with a row length that divides n / 4096: an even stride of the cut's sample
// would see one column only, cut at the smallest x and leave the left half empty (both halves made, then
// the whole run in order again). The sample's pseudo-random positions, and the count of the sides, keep
// the halves.
TEST(ParallelDelaunay, PointsStoredRowByRowAreCutNearTheMiddle) {
  std::vector<Point2> rows;
  for (int j = 0; j < 4096; ++j)
    for (int i = 0; i < 8; ++i) rows.push_back({double(i), double(j)});
  const PointCloudTriangulation one = run(rows, 1);
  const PointCloudTriangulation two = run(rows, 2);
  EXPECT_EQ(two.path, TriangulationPath::Halves);
  expectDelaunayLikeInOrder(rows, two, one);
}

// The same arrays, slot for slot, the same vertex of every input point and the same duplicates (whichever
// path made each).
void expectSameArrays(const PointCloudTriangulation& a, const PointCloudTriangulation& b) {
  ASSERT_EQ(a.mesh.triangleSlotCount(), b.mesh.triangleSlotCount());
  for (TriangleId t = 0; t < a.mesh.triangleSlotCount(); ++t) {
    ASSERT_EQ(a.mesh.triangle(t).v, b.mesh.triangle(t).v);
    ASSERT_EQ(a.mesh.triangle(t).n, b.mesh.triangle(t).n);
  }
  EXPECT_EQ(a.mesh.points(), b.mesh.points());
  EXPECT_EQ(a.vertexOfInput, b.vertexOfInput);
  EXPECT_EQ(a.duplicateCount, b.duplicateCount);
}

TEST(ParallelDelaunay, AMergeThatFailsItsOwnCheckFallsBackToTheRunInOrder) {
  for (std::uint64_t seed : {1u, 2u}) {
    const std::vector<Point2> points = test::uniformPoints(5000, seed);
    const PointCloudTriangulation one = run(points, 1);
    const PointCloudTriangulation spoiled = run(points, 2, true);
    EXPECT_EQ(spoiled.path, TriangulationPath::FellBack);
    std::string why;
    ASSERT_TRUE(spoiled.mesh.isValid(&why)) << why;
    expectSameArrays(spoiled, one);  // the run in order itself
  }
}

// The form that takes the points frees them on the way and gives what the span form gives, on every path:
// the halves, the run in order (one thread), a merge that gives up (the input made whole again from the
// assembly and the right half), a half that spans no area (from that half's points and the other's mesh).
TEST(ParallelDelaunay, TheFormThatTakesThePointsGivesTheSameResultOnEveryPath) {
  std::vector<Point2> leftOnALine;  // every point left of the cut on the line x = 0
  for (int j = 0; j < 3000; ++j) leftOnALine.push_back({0.0, j / 3000.0});
  for (const Point2& p : test::uniformPoints(3000, 21)) leftOnALine.push_back({0.5 + p.x, p.y});
  struct Case {
    std::string name;
    std::vector<Point2> points;
    unsigned threads;
    bool spoil;
    TriangulationPath path;
  };
  const std::vector<Case> cases = {
      {"halves", test::withDuplicates(4000, 5, 22), 2, false, TriangulationPath::Halves},
      {"in_order", test::uniformPoints(4000, 23), 1, false, TriangulationPath::InOrder},
      {"spoiled_merge", test::uniformPoints(4000, 24), 2, true, TriangulationPath::FellBack},
      {"left_half_on_a_line", leftOnALine, 2, false, TriangulationPath::FellBack},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const PointCloudTriangulation viewed = run(c.points, c.threads, c.spoil);
    EXPECT_EQ(viewed.path, c.path);
    TriangulationOptions options;
    options.threads = c.threads;
    options.parallelFromPoints = 3;
    options.spoilMergeForTesting = c.spoil;
    std::vector<Point2> given = c.points;
    const PointCloudTriangulation taken = triangulatePointCloud(std::move(given), options);
    EXPECT_EQ(given.capacity(), 0u);  // freed, not only cleared
    std::string why;
    ASSERT_TRUE(taken.mesh.isValid(&why)) << why;
    EXPECT_EQ(taken.path, viewed.path);
    expectSameArrays(taken, viewed);
  }
}

// Points refused (all on a line, here cut into two halves that each span no area) are left to the caller.
TEST(ParallelDelaunay, TheFormThatTakesThePointsLeavesPointsItRefuses) {
  std::vector<Point2> line;
  for (int j = 0; j < 5000; ++j) line.push_back({j * 0.5, j * 0.25});
  for (unsigned threads : {1u, 2u}) {
    TriangulationOptions options;
    options.threads = threads;
    options.parallelFromPoints = 3;
    std::vector<Point2> given = line;
    EXPECT_THROW(triangulatePointCloud(std::move(given), options), GeometryError);
    EXPECT_EQ(given, line);
  }
}

TEST(ParallelDelaunay, MinMaxAndTheFileOrderAreMadeInOrder) {
  const std::vector<Point2> points = test::uniformPoints(3000, 4);
  TriangulationOptions options;
  options.threads = 2;
  options.parallelFromPoints = 3;
  options.criterion = SwapCriterion::MinMax;
  EXPECT_EQ(triangulatePointCloud(points, options).path, TriangulationPath::InOrder);
  options.criterion = SwapCriterion::MaxMin;
  options.order = InsertionOrder::File;
  EXPECT_EQ(triangulatePointCloud(points, options).path, TriangulationPath::InOrder);
}

}  // namespace
}  // namespace harley
