// The size smoothing after refinement to a size field (refine/SizeSmoothing.h): the mesh stays valid with
// its curves in place and its cells as many; neighbouring cells' longest edges (the test's own, in long
// double) come closer together; no move takes a cell below the angle to keep; a flow solution follows the
// moved vertices. (A boundary layer's cells keep their shape: BoundaryLayerTest, through the pipeline.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "domain/DomainTriangulation.h"
#include "pipeline/Refine.h"
#include "refine/SizeSmoothing.h"
#include "size/BuildSizeField.h"
#include "support/Generators.h"

namespace harley {
namespace {

using Curve = std::vector<Point2>;

Domain makeDomain(const std::vector<Curve>& curves) {
  std::vector<bool> ccw;
  for (const Curve& c : curves) ccw.push_back(test::signedArea(c) > 0);
  return triangulateDomain(curves, ccw, {}, DomainOptions{});
}

// A unit square with a square hole, refined to `h` (and a minimum angle) with no size smoothing.
struct Refined {
  Domain domain;
  std::shared_ptr<const SizeField> field;
};

Refined refinedSquare(double h, double minAngle = 0) {
  const Curve outer{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const Curve hole{{0.4, 0.4}, {0.4, 0.6}, {0.6, 0.6}, {0.6, 0.4}};
  Refined r{makeDomain({outer, hole}), nullptr};
  SizeSpec spec;
  spec.sizeMax = h;
  spec.attractors.push_back({SizeAttractor::Kind::Curve, 2, {}, h / 4, 0.02, h, 0.3});
  r.field = buildSizeField(spec, r.domain);
  pipeline::RefineRequest request;
  request.sizeField = r.field;
  request.sizeSmoothingSweeps = 0;
  if (minAngle > 0) {
    request.options.measure = ShapeMeasure::MinAngle;
    request.options.target = minAngle;
  }
  pipeline::refine(r.domain, nullptr, request);
  return r;
}

long double length(const Point2& a, const Point2& b) {
  const long double dx = (long double)b.x - a.x, dy = (long double)b.y - a.y;
  return std::sqrt(dx * dx + dy * dy);
}

long double smallestAngle(const Mesh& m, TriangleId t) {
  const Triangle& T = m.triangle(t);
  const Point2 a = m.point(T.v[0]), b = m.point(T.v[1]), c = m.point(T.v[2]);
  const long double la = length(b, c), lb = length(c, a), lc = length(a, b);
  const auto angle = [](long double opp, long double s1, long double s2) {
    return std::acos(std::clamp((s1 * s1 + s2 * s2 - opp * opp) / (2 * s1 * s2), -1.0L, 1.0L)) * 180.0L /
           std::numbers::pi_v<long double>;
  };
  return std::min({angle(la, lb, lc), angle(lb, lc, la), angle(lc, la, lb)});
}

// The share of pairs of cells sharing an edge whose longest edges differ by at most `bound`.
double pairShareWithin(const Mesh& m, long double bound) {
  std::vector<long double> longest(m.triangleSlotCount(), 0);
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    const Triangle& T = m.triangle(t);
    const Point2 a = m.point(T.v[0]), b = m.point(T.v[1]), c = m.point(T.v[2]);
    longest[t] = std::max({length(a, b), length(b, c), length(c, a)});
  }
  std::size_t pairs = 0, within = 0;
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    for (TriangleId u : m.triangle(t).n) {
      if (!m.isCell(u) || u < t) continue;
      ++pairs;
      within += std::max(longest[t], longest[u]) <= bound * std::min(longest[t], longest[u]);
    }
  }
  return double(within) / double(pairs);
}

TEST(SizeSmoothing, KeepsTheMeshValidTheCurvesInPlaceAndTheCells) {
  Refined r = refinedSquare(0.04);
  Mesh& m = r.domain.mesh;
  std::vector<Point2> curvePoints;
  for (const DomainCurve& c : r.domain.curves)
    for (VertexId v : c.vertices) curvePoints.push_back(m.point(v));
  const std::size_t cells = m.cellCount();
  const SizeSmoothingReport report = smoothToSize(m, *r.field, {});
  std::string why;
  ASSERT_TRUE(m.isValid(&why)) << why;
  EXPECT_EQ(m.cellCount(), cells);
  EXPECT_GT(report.moved, 0u);
  EXPECT_LE(report.sweeps, kSizeSmoothingSweeps);
  std::size_t k = 0;
  for (const DomainCurve& c : r.domain.curves)
    for (VertexId v : c.vertices) EXPECT_EQ(m.point(v), curvePoints[k++]) << "curve vertex " << v;
}

TEST(SizeSmoothing, BringsNeighbouringCellsCloserInSize) {
  Refined r = refinedSquare(0.03);
  const double before = pairShareWithin(r.domain.mesh, 1.32L);
  smoothToSize(r.domain.mesh, *r.field, {});
  const double after = pairShareWithin(r.domain.mesh, 1.32L);
  std::printf("pairs of neighbouring cells within 1.32: %.2f%% refined, %.2f%% smoothed\n", 100 * before,
              100 * after);
  EXPECT_LT(before, 0.93);
  EXPECT_GT(after, 0.97);
}

TEST(SizeSmoothing, NoMoveTakesACellBelowTheAngleToKeep) {
  for (bool keep : {true, false}) {
    Refined r = refinedSquare(0.04, 32);
    const Mesh& m = r.domain.mesh;
    for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
      if (m.isCell(t)) {
        ASSERT_GE(smallestAngle(m, t), 32 - 1e-9);
      }
    }
    SizeSmoothingOptions options;
    options.keepAngle = keep ? 32 : 1e-6;
    smoothToSize(r.domain.mesh, *r.field, options);
    std::size_t below = 0;
    for (TriangleId t = 0; t < m.triangleSlotCount(); ++t)
      if (m.isCell(t)) below += smallestAngle(m, t) < 32 - 1e-9;
    std::printf("keep %d: %zu cells below 32 degrees\n", keep, below);
    if (keep)
      EXPECT_EQ(below, 0u);
    else
      EXPECT_GT(below, 0u);  // the rule is what keeps them: without it, moves make cells sharper
  }
}

// Through the pipeline with a flow solution on a mesh refined before (so it has interior vertices the
// smoothing moves): every vertex, moved or new, holds the solution where it is now (a linear field, which
// the mesh's interpolation reproduces to rounding); a moved vertex left with its old values would not.
TEST(SizeSmoothing, MovedVerticesTakeTheSolutionWhereTheyAreNow) {
  Refined r = refinedSquare(0.08);
  Domain& d = r.domain;
  const auto linear = [](const Point2& p) {
    return Conserved{1.0 + 0.5 * p.x - 0.25 * p.y, 0.3 * p.x, -0.2 * p.y, 2.0 + p.x + p.y};
  };
  std::vector<Conserved> values;
  for (VertexId v = 0; v < d.mesh.vertexCount(); ++v) values.push_back(linear(d.mesh.point(v)));
  const std::vector<Point2> placed = d.mesh.points();
  SizeSpec spec;
  spec.sizeMax = 0.03;
  pipeline::RefineRequest request;
  request.sizeField = buildSizeField(spec, d);
  pipeline::refine(d, &values, request);
  ASSERT_EQ(values.size(), d.mesh.vertexCount());
  std::size_t moved = 0;
  for (VertexId v = 0; v < placed.size(); ++v) moved += d.mesh.point(v) != placed[v];
  EXPECT_GT(moved, 10u);
  for (VertexId v = 0; v < d.mesh.vertexCount(); ++v) {
    const Conserved want = linear(d.mesh.point(v));
    ASSERT_NEAR(values[v].rho, want.rho, 1e-12) << "vertex " << v;
    ASSERT_NEAR(values[v].rhoU, want.rhoU, 1e-12) << "vertex " << v;
    ASSERT_NEAR(values[v].rhoV, want.rhoV, 1e-12) << "vertex " << v;
    ASSERT_NEAR(values[v].E, want.E, 1e-12) << "vertex " << v;
  }
}

}  // namespace
}  // namespace harley
