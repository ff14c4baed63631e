// The one point location (triangulate/Locate.h): the walk's answer against a brute-force scan written apart
// from it, for points inside triangles, on edges, on vertices and beyond the hull, on Delaunay (MaxMin) and
// non-Delaunay (MinMax) meshes from every kind of hint; the fallback scan; cellContaining's lowest slot.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include "domain/DomainTriangulation.h"
#include "geometry/Predicates.h"
#include "triangulate/Locate.h"
#include "triangulate/Triangulation.h"

namespace harley {
namespace {

// A jittered lattice (many collinear triples, so many points exactly on edges) and random points.
std::vector<Point2> cloud(std::mt19937_64& rng, int n) {
  std::vector<Point2> p;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) p.push_back({double(i), double(j)});
  for (int k = 0; k < n * n / 2; ++k) p.push_back({u(rng) * (n - 1), u(rng) * (n - 1)});
  return p;
}

// Closed-triangle containment of p, by the three orientations (written apart from Locate.cpp).
bool holds(const Mesh& m, TriangleId t, const Point2& p) {
  const Triangle& T = m.triangle(t);
  return orient2d(m.point(T.v[0]), m.point(T.v[1]), p) >= 0 &&
         orient2d(m.point(T.v[1]), m.point(T.v[2]), p) >= 0 &&
         orient2d(m.point(T.v[2]), m.point(T.v[0]), p) >= 0;
}

// What the location says, checked against the mesh: the triangle holds p as the kind says.
void expectTrue(const Mesh& m, const Point2& p, const Location& where) {
  ASSERT_NE(where.triangle, kNoId);
  std::vector<TriangleId> holding;
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t)
    if (!m.isGhost(t) && holds(m, t, p)) holding.push_back(t);
  switch (where.kind) {
    case Location::Kind::Outside: {
      EXPECT_TRUE(holding.empty());
      const Triangle& G = m.triangle(where.triangle);
      ASSERT_EQ(G.v[where.index], kInfiniteVertex);
      EXPECT_LT(orient2d(m.point(G.v[prev3(where.index)]), m.point(G.v[next3(where.index)]), p), 0);
      break;
    }
    case Location::Kind::InTriangle:
      EXPECT_EQ(holding, std::vector<TriangleId>{where.triangle});
      break;
    case Location::Kind::OnEdge: {
      const Triangle& T = m.triangle(where.triangle);
      const bool hull = m.isGhost(T.n[where.index]);  // a hull edge: a ghost on its other side
      EXPECT_EQ(holding.size(), hull ? 1u : 2u);
      EXPECT_EQ(orient2d(m.point(T.v[next3(where.index)]), m.point(T.v[prev3(where.index)]), p), 0);
      EXPECT_TRUE(std::count(holding.begin(), holding.end(), where.triangle));
      if (!hull) {
        EXPECT_TRUE(std::count(holding.begin(), holding.end(), T.n[where.index]));
      }
      break;
    }
    case Location::Kind::OnVertex:
      EXPECT_EQ(m.point(m.triangle(where.triangle).v[where.index]), p);
      break;
  }
}

TEST(Locate, TheWalkFindsEveryKindOfPointFromAnyHintOnBothCriteria) {
  for (const SwapCriterion criterion : {SwapCriterion::MaxMin, SwapCriterion::MinMax}) {
    std::mt19937_64 rng(11);
    const std::vector<Point2> points = cloud(rng, 12);
    TriangulationOptions o;
    o.criterion = criterion;
    const Mesh m = triangulatePointCloud(points, o).mesh;
    ASSERT_TRUE(m.isValid());
    std::vector<Point2> queries;
    std::uniform_real_distribution<double> u(-3.0, 14.0);
    for (int k = 0; k < 300; ++k) queries.push_back({u(rng), u(rng)});  // inside and beyond the hull
    for (VertexId v = 0; v < m.vertexCount(); v += 7) queries.push_back(m.point(v));  // on vertices
    for (int i = 0; i < 11; ++i)  // on lattice edges (or on vertices a random point split them at)
      for (int j = 0; j < 12; j += 3) queries.push_back({i + 0.5, double(j)});
    std::size_t kinds[4] = {0, 0, 0, 0};
    std::uniform_int_distribution<TriangleId> hint(0, TriangleId(m.triangleSlotCount() - 1));
    WalkRandom random;
    for (const Point2& p : queries) {
      for (const TriangleId h : {kNoId, TriangleId(0), hint(rng), hint(rng)}) {
        const Location where = locate(m, p, h, random);
        expectTrue(m, p, where);
        ++kinds[int(where.kind)];
        // The scan says the same kind, and agrees on the cell itself where there is one answer.
        const Location scanned = scanLocate(m, p);
        EXPECT_EQ(scanned.kind, where.kind);
        if (where.kind == Location::Kind::InTriangle) {
          EXPECT_EQ(scanned.triangle, where.triangle);
        }
      }
    }
    for (const std::size_t k : kinds) EXPECT_GT(k, 0u);
  }
}

TEST(Locate, AFreshSequenceAndAPointSeededOneAreEachRepeatable) {
  std::mt19937_64 rng(5);
  TriangulationOptions o;
  o.criterion = SwapCriterion::MinMax;
  const Mesh m = triangulatePointCloud(cloud(rng, 10), o).mesh;
  for (int i = 0; i < 9; ++i) {
    const Point2 p{i + 0.5, 3.0};  // on an edge: which side is found depends on the sequence
    const Location a = locate(m, p, 0), b = locate(m, p, 0);
    EXPECT_EQ(a.triangle, b.triangle);
    WalkRandom r1 = WalkRandom::seededBy(p), r2 = WalkRandom::seededBy(p);
    EXPECT_EQ(locate(m, p, 5, r1).triangle, locate(m, p, 5, r2).triangle);
  }
}

TEST(Locate, AnEmptyMeshIsOutsideEverything) {
  const Mesh m;
  const Location where = locate(m, {0, 0});
  EXPECT_EQ(where.kind, Location::Kind::Outside);
  EXPECT_EQ(where.triangle, kNoId);
  EXPECT_EQ(cellContaining(m, {0, 0}), kNoId);
}

// cellContaining is the first cell in slot order whose closed triangle holds the point (what picking's scan
// gave), whatever side of an edge the walk ends on; outside triangles and ghosts are not cells.
TEST(Locate, CellContainingIsTheLowestSlotCellHoldingThePoint) {
  // A square with a square hole (inner curve first, clockwise) and a few interior points.
  const std::vector<Point2> interior{{0.5, 0.5}, {3.5, 0.5}, {2.0, 3.5}, {0.5, 2.0}, {3.5, 3.5}};
  const Domain d = triangulateDomain({{{1, 1}, {1, 3}, {3, 3}, {3, 1}}, {{0, 0}, {4, 0}, {4, 4}, {0, 4}}},
                                     {false, true}, interior, DomainOptions{});
  const Mesh& m = d.mesh;
  std::vector<Point2> queries;
  for (VertexId v = 0; v < m.vertexCount(); ++v) queries.push_back(m.point(v));
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (m.isGhost(t)) continue;
    const Triangle& T = m.triangle(t);
    for (int k = 0; k < 3; ++k) {
      const Point2 &a = m.point(T.v[k]), &b = m.point(T.v[next3(k)]);
      queries.push_back({0.5 * (a.x + b.x), 0.5 * (a.y + b.y)});
    }
  }
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 5.0);
  for (int k = 0; k < 200; ++k) queries.push_back({u(rng), u(rng)});
  std::size_t inCells = 0;
  for (const Point2& p : queries) {
    TriangleId expected = kNoId;
    for (TriangleId t = 0; t < m.triangleSlotCount() && expected == kNoId; ++t)
      if (m.isCell(t) && holds(m, t, p)) expected = t;
    for (const TriangleId h : {kNoId, TriangleId(m.triangleSlotCount() - 1)})
      EXPECT_EQ(cellContaining(m, p, h), expected) << "(" << p.x << ", " << p.y << ")";
    inCells += expected != kNoId;
  }
  EXPECT_GT(inCells, 0u);
  EXPECT_LT(inCells, queries.size());
}

}  // namespace
}  // namespace harley
