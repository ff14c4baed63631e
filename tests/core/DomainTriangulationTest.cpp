// Constrained triangulation of domains bounded by curves, with exact oracles: every boundary segment is a
// constrained edge, no cell lies outside the domain, the cells' area is the domain's, the constrained
// Delaunay property (MaxMin) or local MinMax optimality holds on every free edge, interior points outside
// or on a curve are skipped and counted, and the grid written from it passes the file's own checks.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "domain/DomainTriangulation.h"
#include "geometry/Predicates.h"
#include "io/GridFile.h"
#include "mesh/Connectivity.h"
#include "mesh/GridConversion.h"
#include "support/Generators.h"
#include "support/MeshChecks.h"
#include "support/TestData.h"
#include "triangulate/Inserter.h"
#include "triangulate/Triangulation.h"

namespace harley {
namespace {

using Curve = std::vector<Point2>;
using test::readAirfoil;
using test::signedArea;

Curve circle(double cx, double cy, double r, int n) { return test::circleCurve(cx, cy, r, n); }

Curve square(double x0, double y0, double side, int perSide, bool ccw) {
  Curve c;
  const double corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int s = 0; s < 4; ++s)
    for (int k = 0; k < perSide; ++k) {
      const double t = double(k) / perSide;
      const double* a = corners[s];
      const double* b = corners[(s + 1) % 4];
      c.push_back({x0 + side * (a[0] + t * (b[0] - a[0])), y0 + side * (a[1] + t * (b[1] - a[1]))});
    }
  if (!ccw) std::reverse(c.begin() + 1, c.end());
  return c;
}

// Exact: p strictly inside the closed polygon (crossing number with orient2d; p on no edge assumed).
bool insidePolygon(const Curve& c, const Point2& p) {
  bool inside = false;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const Point2 &a = c[k], &b = c[(k + 1) % c.size()];
    if ((a.y > p.y) != (b.y > p.y)) {
      const int o = orient2d(a, b, p);
      if ((b.y > a.y) ? o > 0 : o < 0) inside = !inside;
    }
  }
  return inside;
}

struct Case {
  std::string name;
  std::vector<Curve> curves;  // last = outer
  std::vector<Point2> interior;
};

void check(const Case& c, SwapCriterion criterion) {
  SCOPED_TRACE(c.name + (criterion == SwapCriterion::MaxMin ? " MaxMin" : " MinMax"));
  std::vector<bool> ccw;
  for (const Curve& k : c.curves) ccw.push_back(signedArea(k) > 0);
  DomainOptions options;
  options.criterion = criterion;
  const Domain d = triangulateDomain(c.curves, ccw, c.interior, options);
  const Mesh& m = d.mesh;
  std::string why;
  ASSERT_TRUE(m.isValid(&why)) << why;

  // Every segment is a constrained edge with a cell on its left and none on its right.
  std::size_t segments = 0;
  for (const DomainCurve& curve : d.curves) {
    for (std::size_t p = 0; p < curve.vertices.size(); ++p) {
      const VertexId a = curve.vertices[p], b = curve.vertices[(p + 1) % curve.vertices.size()];
      const EdgeRef e = findEdge(m, a, b);
      ASSERT_TRUE(e.found()) << "segment " << a << "-" << b << " is not an edge";
      EXPECT_TRUE(m.isConstrained(e.triangle, e.index));
      EXPECT_TRUE(m.isCell(e.triangle));
      EXPECT_FALSE(m.isCell(m.triangle(e.triangle).n[e.index]));
      ++segments;
    }
  }
  // No other edge is constrained.
  std::size_t constrainedSides = 0;
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t)
    for (int i = 0; i < 3; ++i) constrainedSides += m.isConstrained(t, i) ? 1 : 0;
  EXPECT_EQ(constrainedSides, 2 * segments);

  // Cells: inside the outer curve, outside the holes (checked at each cell's centroid), and their area is
  // the domain's.
  double area = 0;
  const Curve& outer = c.curves.back();
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    const Triangle& T = m.triangle(t);
    const Point2 &a = m.point(T.v[0]), &b = m.point(T.v[1]), &cc = m.point(T.v[2]);
    area += 0.5 * ((b.x - a.x) * (cc.y - a.y) - (b.y - a.y) * (cc.x - a.x));
    const Point2 g{(a.x + b.x + cc.x) / 3, (a.y + b.y + cc.y) / 3};
    ASSERT_TRUE(insidePolygon(outer, g)) << "cell " << t << " outside the outer curve";
    for (std::size_t k = 0; k + 1 < c.curves.size(); ++k)
      ASSERT_FALSE(insidePolygon(c.curves[k], g)) << "cell in hole " << k;
  }
  double expected = std::abs(signedArea(outer));
  for (std::size_t k = 0; k + 1 < c.curves.size(); ++k) expected -= std::abs(signedArea(c.curves[k]));
  EXPECT_NEAR(area, expected, 1e-11 * std::abs(signedArea(outer)));

  // The criterion on every free edge between cells: the exact incircle test for MaxMin, the rational
  // MinMax oracle (not the mechanism's own rule) for MinMax.
  if (criterion == SwapCriterion::MinMax) {
    std::string first;
    EXPECT_EQ(test::countMinMaxViolationsExact(m, &first), 0u) << first;
  } else {
    for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
      if (!m.isCell(t)) continue;
      for (int i = 0; i < 3; ++i) {
        if (m.isConstrained(t, i) || !m.isCell(m.triangle(t).n[i])) continue;
        EXPECT_FALSE(Inserter::shouldSwap(m, criterion, t, i)) << "free edge " << i << " of cell " << t;
      }
    }
  }

  // Interior points: inserted + skipped = given; every inserted one is a vertex of the mesh.
  EXPECT_EQ(d.interiorInserted + d.interiorOutside + d.interiorOnCurve + d.interiorDuplicates,
            c.interior.size());
  std::size_t curveVertices = 0;
  for (const DomainCurve& curve : d.curves) curveVertices += curve.vertices.size();
  EXPECT_EQ(m.vertexCount(), curveVertices + d.interiorInserted + 4);  // and the 4 box corners

  // The grid: the file's own reader accepts it, with the domain's counts.
  std::vector<std::vector<VertexId>> curves;
  for (const DomainCurve& curve : d.curves) curves.push_back(curve.vertices);
  const Grid grid = gridFromDomain(m, curves);
  Grid reread;
  ASSERT_NO_THROW(reread = parseGridText(formatGrid(grid), c.name + ".grid"));
  EXPECT_EQ(reread.cellCount, m.cellCount());
  EXPECT_EQ(reread.boundaryEdges.size(), segments);
  EXPECT_EQ(reread.curveCount(), c.curves.size());
}

std::vector<Case> cases() {
  std::vector<Case> all;
  {
    Case c{"square_two_holes",
           {square(0.2, 0.2, 0.2, 5, true), square(0.6, 0.55, 0.25, 3, false), square(0, 0, 1, 10, true)},
           {}};
    c.interior = test::uniformPoints(2000, 51);
    c.interior.push_back({0.55, 0.0});  // on the outer curve
    c.interior.push_back({0.3, 0.2});   // on a hole's side
    c.interior.push_back({0.0, 0.0});   // a curve vertex
    c.interior.push_back({2.0, 2.0});   // outside
    all.push_back(c);
  }
  {
    // A concave outer boundary (an L) with no interior points.
    Curve l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    all.push_back({"l_shape", {l}, {}});
    Case withPoints{"l_shape_points", {l}, test::uniformPoints(500, 52, 0.0, 2.0)};
    all.push_back(withPoints);
  }
  {
    // A star: sharp reflex corners everywhere.
    Curve star;
    for (int k = 0; k < 20; ++k) {
      const double r = k % 2 ? 0.3 : 1.0, a = std::numbers::pi * k / 10;
      star.push_back({r * std::cos(a), r * std::sin(a)});
    }
    all.push_back({"star", {star}, test::uniformPoints(300, 53, -1.0, 1.0)});
  }
  {
    // The NLR 7301 main element and flap in a far-field circle, points clustered towards them.
    Case c{"nlr7301",
           {readAirfoil("NLR7301-main.dat"), readAirfoil("NLR7301-flap.dat"), circle(0.5, 0, 10, 80)},
           {}};
    for (const Point2& p : test::gaussianClusters(3000, 1, 0.3, 54)) c.interior.push_back({p.x, p.y - 0.5});
    all.push_back(c);
  }
  {
    // A thin slit: a hole that is a long sliver.
    Curve slit = {{0.2, 0.5}, {0.8, 0.5001}, {0.8, 0.5002}};
    all.push_back({"slit", {slit, square(0, 0, 1, 4, true)}, test::uniformPoints(400, 55)});
  }
  return all;
}

TEST(DomainTriangulation, PropertiesHoldOnEveryDomain) {
  for (const Case& c : cases()) {
    ASSERT_GT(c.curves.back().size(), 2u) << c.name;
    check(c, SwapCriterion::MaxMin);
    check(c, SwapCriterion::MinMax);
  }
}

TEST(DomainTriangulation, SkippedInteriorPointsAreCounted) {
  const Case c = cases()[0];
  std::vector<bool> ccw;
  for (const Curve& k : c.curves) ccw.push_back(signedArea(k) > 0);
  const Domain d = triangulateDomain(c.curves, ccw, c.interior, {});
  EXPECT_GE(d.interiorOnCurve, 2u);
  EXPECT_GE(d.interiorOutside, 1u);
  EXPECT_GE(d.interiorDuplicates, 1u);
}

TEST(DomainTriangulation, ConvexHullCurveMatchesThePointCloudTriangulation) {
  // With the outer curve on the convex hull and MaxMin, the constrained Delaunay triangulation of the
  // curve and interior points is the plain Delaunay triangulation when every curve edge is Delaunay.
  Curve outer = square(0, 0, 1, 1, true);  // the 4 corners only
  const std::vector<Point2> inside = test::uniformPoints(1000, 56, 0.01, 0.99);
  const Domain d = triangulateDomain({outer}, {true}, inside, {});
  std::vector<Point2> all = outer;
  all.insert(all.end(), inside.begin(), inside.end());
  const Mesh cloud = triangulatePointCloud(all, {}).mesh;
  EXPECT_EQ(d.mesh.cellCount(), cloud.cellCount());
  // Compare the cells' edges (the domain's mesh also holds the triangles of the box round its curves).
  const auto cellEdges = [](const Mesh& m) {
    std::set<std::pair<std::pair<double, double>, std::pair<double, double>>> edges;
    for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
      if (!m.isCell(t)) continue;
      for (int i = 0; i < 3; ++i) {
        const Point2 &p = m.point(m.triangle(t).v[i]), &q = m.point(m.triangle(t).v[next3(i)]);
        std::pair<double, double> a{p.x, p.y}, b{q.x, q.y};
        if (b < a) std::swap(a, b);
        edges.insert({a, b});
      }
    }
    return edges;
  };
  EXPECT_EQ(cellEdges(d.mesh), cellEdges(cloud));
}

}  // namespace
}  // namespace harley
