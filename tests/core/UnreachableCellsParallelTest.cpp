// The unreachable-cell count on several threads (mesh/Connectivity.cpp, issue 20 item 5): the flood fills
// started at once give the count of the fill in order, checked against the test's own breadth-first walk,
// on meshes cut into pieces by cells taken out of the domain.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <functional>

#include "mesh/Connectivity.h"
#include "support/Generators.h"
#include "support/ThreadCountScope.h"
#include "triangulate/Triangulation.h"
#include "util/Parallel.h"

namespace harley {
namespace {

using test::ThreadCountScope;

// The oracle: cells not reached from the lowest-numbered cell by a breadth-first walk across cell edges.
std::size_t unreachableByWalk(const Mesh& mesh) {
  std::vector<char> seen(mesh.triangleSlotCount(), 0);
  TriangleId first = 0;
  while (first < mesh.triangleSlotCount() && !mesh.isCell(first)) ++first;
  std::size_t cells = 0, reached = 0;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) cells += mesh.isCell(t) ? 1 : 0;
  if (first == mesh.triangleSlotCount()) return 0;
  std::deque<TriangleId> queue{first};
  seen[first] = 1;
  while (!queue.empty()) {
    const TriangleId t = queue.front();
    queue.pop_front();
    ++reached;
    for (int i = 0; i < 3; ++i) {
      const TriangleId u = mesh.triangle(t).n[i];
      if (!seen[u] && mesh.isCell(u)) {
        seen[u] = 1;
        queue.push_back(u);
      }
    }
  }
  return cells - reached;
}

// Takes out of the domain every cell with a corner in no region (region(p) < 0) or with corners in two
// regions, so that no two cells left in different regions share an edge.
void takeOut(Mesh& mesh, const std::function<int(const Point2&)>& region) {
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    const Triangle& T = mesh.triangle(t);
    if (T.hasInfinite()) continue;
    const int a = region(mesh.point(T.v[0])), b = region(mesh.point(T.v[1])), c = region(mesh.point(T.v[2]));
    if (a < 0 || a != b || a != c) mesh.setOutside(t, true);
  }
}

// -1 inside [lo, hi), else 0 below and 1 above.
int sideOf(double x, double lo, double hi) { return x < lo ? 0 : x >= hi ? 1 : -1; }

void expectCountOfTheWalk(const Mesh& mesh, const std::string& what) {
  ASSERT_GE(mesh.triangleSlotCount(), std::size_t{1} << 17) << "too small for the fills on threads";
  const std::size_t expected = unreachableByWalk(mesh);
  for (unsigned threads = 1; threads <= 5; ++threads) {
    ThreadCountScope scope(threads);
    EXPECT_EQ(unreachableCellCount(mesh), expected) << what << ", " << threads << " threads";
  }
}

TEST(UnreachableCellsParallel, AWholeCloudHasNone) {
  const Mesh mesh = test::uniformCloudMesh(80000, 1);
  ASSERT_EQ(unreachableByWalk(mesh), 0u);
  expectCountOfTheWalk(mesh, "the whole cloud");
}

// Without outside cells the count answers 0 without a fill (the cells triangulate the convex hull): the
// walk agrees on clouds of every kind, small and degenerate ones included; and one outside cell anywhere
// brings the fill back (it must then find the cut-off corner cell).
TEST(UnreachableCellsParallel, WithoutOutsideCellsEveryCellIsReachedAsTheWalkFinds) {
  const std::vector<std::vector<Point2>> clouds = {test::uniformPoints(3, 5),
                                                   test::uniformPoints(1000, 6),
                                                   test::squareLattice(40),
                                                   test::circlePoints(300, 2.0),
                                                   test::gaussianClusters(5000, 7, 1e-3, 8),
                                                   test::withDuplicates(2000, 4, 9)};
  for (const std::vector<Point2>& points : clouds) {
    TriangulationOptions options;
    options.threads = 1;
    Mesh mesh = triangulatePointCloud(points, options).mesh;
    EXPECT_EQ(unreachableByWalk(mesh), 0u) << points.size() << " points";
    EXPECT_EQ(unreachableCellCount(mesh), 0u) << points.size() << " points";
    if (mesh.cellCount() < 3) continue;
    // Cut a cell off: take out every cell round one of its corners but itself.
    TriangleId lone = 0;
    while (mesh.triangle(lone).hasInfinite()) ++lone;
    std::size_t cutOff = 0;
    for (TriangleId u : mesh.triangle(lone).n) {
      if (mesh.triangle(u).hasInfinite()) continue;
      mesh.setOutside(u, true);
      ++cutOff;
    }
    if (cutOff == 0) continue;
    EXPECT_EQ(unreachableCellCount(mesh), unreachableByWalk(mesh)) << points.size() << " points, cut";
  }
}

TEST(UnreachableCellsParallel, PiecesCutByBandsAreCountedAsTheWalkCountsThem) {
  Mesh bands = test::uniformCloudMesh(80000, 2);
  takeOut(bands, [](const Point2& p) {
    const int x = sideOf(p.x, 0.30, 0.32), y = sideOf(p.y, 0.55, 0.57);
    return x < 0 || y < 0 ? -1 : 2 * x + y;
  });
  EXPECT_GT(unreachableByWalk(bands), 0u);
  expectCountOfTheWalk(bands, "two bands");

  // Rings round many small islands, so that fills on every thread start in pieces of their own.
  Mesh islands = test::uniformCloudMesh(80000, 3);
  takeOut(islands, [](const Point2& p) {
    const double fx = p.x * 10 - std::floor(p.x * 10), fy = p.y * 10 - std::floor(p.y * 10);
    const double r2 = (fx - 0.5) * (fx - 0.5) + (fy - 0.5) * (fy - 0.5);
    if (r2 > 0.09 && r2 < 0.12) return -1;
    return r2 <= 0.09 ? 1 + static_cast<int>(std::floor(p.x * 10) * 10 + std::floor(p.y * 10)) : 0;
  });
  EXPECT_GT(unreachableByWalk(islands), 0u);
  expectCountOfTheWalk(islands, "100 islands");
}

TEST(UnreachableCellsParallel, AFirstCellCutOffAloneLeavesTheRestUnreachable) {
  Mesh mesh = test::uniformCloudMesh(80000, 4);
  TriangleId first = 0;
  while (mesh.triangle(first).hasInfinite()) ++first;
  for (TriangleId u : mesh.triangle(first).n)
    if (!mesh.triangle(u).hasInfinite()) mesh.setOutside(u, true);
  std::size_t cells = 0;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) cells += mesh.isCell(t) ? 1 : 0;
  ASSERT_EQ(unreachableByWalk(mesh), cells - 1);
  expectCountOfTheWalk(mesh, "a lone first cell");
}

}  // namespace
}  // namespace harley
