// The manual's "Poor Man's" Laplacian smoothing: validity after every sweep, the fixed set (hull,
// constrained edges, outside triangles) bit-identical, area conserved, coefficient 0 a no-op, quality
// improved on a jittered lattice, inverting moves refused, bad options rejected, cancellation safe.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "geometry/Predicates.h"
#include "quality/CellQuality.h"
#include "refine/Smoothing.h"
#include "support/Generators.h"
#include "support/MeshChecks.h"
#include "triangulate/Triangulation.h"
#include "util/Errors.h"

namespace harley {
namespace {

bool sameBits(const Point2& p, const Point2& q) {
  return std::bit_cast<std::uint64_t>(p.x) == std::bit_cast<std::uint64_t>(q.x) &&
         std::bit_cast<std::uint64_t>(p.y) == std::bit_cast<std::uint64_t>(q.y);
}

std::string validity(const Mesh& mesh) {
  std::string why;
  return mesh.isValid(&why) ? std::string() : why;
}

/// The finite corners of the ghost triangles: the hull vertices.
std::vector<VertexId> hullVertices(const Mesh& mesh) {
  std::set<VertexId> hull;
  for (const Triangle& T : mesh.triangles())
    if (T.hasInfinite())
      for (VertexId x : T.v)
        if (x != kInfiniteVertex) hull.insert(x);
  return {hull.begin(), hull.end()};
}

std::vector<char> hullMask(const Mesh& mesh) {
  std::vector<char> mask(mesh.vertexCount(), 0);
  for (VertexId v : hullVertices(mesh)) mask[v] = 1;
  return mask;
}

/// The neighbours of an interior vertex, counter-clockwise (an independent walk for the tests).
std::vector<VertexId> ringOf(const Mesh& mesh, VertexId v) {
  std::vector<VertexId> ring;
  const TriangleId start = mesh.vertexTriangle(v);
  TriangleId t = start;
  do {
    const Triangle& T = mesh.triangle(t);
    const int k = T.indexOf(v);
    ring.push_back(T.v[next3(k)]);
    t = T.n[next3(k)];
  } while (t != start && ring.size() <= mesh.triangleSlotCount());
  return ring;
}

/// Mean distance of the interior (non-hull) vertices from the centroid of their neighbours.
double meanCentroidDeviation(const Mesh& mesh) {
  const std::vector<char> hull = hullMask(mesh);
  double sum = 0.0;
  std::size_t n = 0;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    if (hull[v]) continue;
    const std::vector<VertexId> ring = ringOf(mesh, v);
    double x = 0.0, y = 0.0;
    for (VertexId w : ring) {
      x += mesh.point(w).x;
      y += mesh.point(w).y;
    }
    x /= double(ring.size());
    y /= double(ring.size());
    sum += std::hypot(x - mesh.point(v).x, y - mesh.point(v).y);
    ++n;
  }
  return n ? sum / double(n) : 0.0;
}

/// The triangle and corner whose opposite edge joins a and b.
std::pair<TriangleId, int> findEdge(const Mesh& mesh, VertexId a, VertexId b) {
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    const Triangle& T = mesh.triangle(t);
    for (int i = 0; i < 3; ++i)
      if ((T.v[next3(i)] == a && T.v[prev3(i)] == b) || (T.v[next3(i)] == b && T.v[prev3(i)] == a))
        return {t, i};
  }
  return {kNoId, -1};
}

/// A side x side lattice whose interior points are jittered by up to `amount` in each coordinate; the
/// boundary points stay on the square, so the hull is the square.
std::vector<Point2> jitteredLattice(std::size_t side, double amount, std::uint64_t seed) {
  std::vector<Point2> pts = test::squareLattice(side);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  const double last = double(side - 1);
  for (Point2& p : pts) {
    if (p.x == 0 || p.y == 0 || p.x == last || p.y == last) continue;
    p.x += u(rng);
    p.y += u(rng);
  }
  return pts;
}

SmoothingReport smooth(Mesh& mesh, double coefficient, int iterations, ProgressObserver* observer = nullptr) {
  SmoothingOptions o;
  o.coefficient = coefficient;
  o.iterations = iterations;
  o.observer = observer;
  return smoothMesh(mesh, o);
}

Mesh triangulate(const std::vector<Point2>& pts, SwapCriterion criterion = SwapCriterion::MaxMin) {
  TriangulationOptions o;
  o.criterion = criterion;
  return triangulatePointCloud(pts, o).mesh;
}

// ---- properties over clouds x criteria x coefficients x iteration counts ----

enum class Cloud { Random, Clustered, Lattice };

std::vector<Point2> cloud(Cloud c) {
  switch (c) {
    case Cloud::Random:
      return test::uniformPoints(2000, 11);
    case Cloud::Clustered:
      return test::gaussianClusters(2000, 5, 0.03, 12);
    case Cloud::Lattice:
      return test::squareLattice(40);
  }
  return {};
}

using Params = std::tuple<Cloud, SwapCriterion, double, int>;

class SmoothingProperties : public ::testing::TestWithParam<Params> {};

TEST_P(SmoothingProperties, ValidHullFixedAreaConserved) {
  const auto [kind, criterion, coefficient, iterations] = GetParam();
  Mesh mesh = triangulate(cloud(kind), criterion);
  ASSERT_EQ(validity(mesh), "");
  const std::vector<Point2> before = mesh.points();
  const std::vector<VertexId> hull = hullVertices(mesh);
  const std::size_t interior = mesh.vertexCount() - hull.size();
  const double area = test::meshArea(mesh);
  const std::size_t cells = mesh.cellCount();

  std::size_t moved = 0;
  for (int it = 0; it < iterations; ++it) {
    const SmoothingReport r = smooth(mesh, coefficient, 1);
    SCOPED_TRACE("after sweep " + std::to_string(it + 1));
    EXPECT_EQ(r.iterations, 1);
    EXPECT_LE(r.moved + r.refused, interior);
    moved += r.moved;
    ASSERT_EQ(validity(mesh), "");
    for (VertexId v : hull)
      ASSERT_TRUE(sameBits(mesh.point(v), before[v])) << "hull vertex " << v << " moved";
    EXPECT_NEAR(test::meshArea(mesh), area, 1e-12 * area);
    EXPECT_EQ(mesh.cellCount(), cells);
  }
  if (coefficient == 0.0) {
    EXPECT_EQ(moved, 0u);
    for (VertexId v = 0; v < mesh.vertexCount(); ++v) ASSERT_TRUE(sameBits(mesh.point(v), before[v]));
  } else {
    EXPECT_GT(moved, 0u);
  }
}

std::string paramName(const ::testing::TestParamInfo<Params>& info) {
  const auto [kind, criterion, coefficient, iterations] = info.param;
  const char* k = kind == Cloud::Random ? "random" : kind == Cloud::Clustered ? "clustered" : "lattice";
  const char* c = criterion == SwapCriterion::MaxMin ? "MaxMin" : "MinMax";
  return std::string(k) + "_" + c + "_c" + std::to_string(int(std::lround(coefficient * 100))) + "_it" +
         std::to_string(iterations);
}

INSTANTIATE_TEST_SUITE_P(
    Clouds, SmoothingProperties,
    ::testing::Combine(::testing::Values(Cloud::Random, Cloud::Clustered, Cloud::Lattice),
                       ::testing::Values(SwapCriterion::MaxMin, SwapCriterion::MinMax),
                       ::testing::Values(0.0, 0.5, 0.9, 1.0), ::testing::Values(1, 3, 10)),
    paramName);

// Several sweeps in one call agree with the same number of one-sweep calls (the sweep is deterministic and
// keeps no state between calls).
TEST(Smoothing, OneCallEqualsRepeatedSingleSweeps) {
  const std::vector<Point2> pts = test::uniformPoints(1500, 13);
  Mesh a = triangulate(pts), b = triangulate(pts);
  const SmoothingReport r = smooth(a, 0.7, 4);
  EXPECT_EQ(r.iterations, 4);
  SmoothingReport sum;
  for (int i = 0; i < 4; ++i) {
    const SmoothingReport s = smooth(b, 0.7, 1);
    sum.moved += s.moved;
    sum.refused += s.refused;
  }
  EXPECT_EQ(r.moved, sum.moved);
  EXPECT_EQ(r.refused, sum.refused);
  for (VertexId v = 0; v < a.vertexCount(); ++v) ASSERT_TRUE(sameBits(a.point(v), b.point(v)));
}

TEST(Smoothing, ZeroIterationsChangesNothing) {
  Mesh mesh = triangulate(test::uniformPoints(500, 14));
  const std::vector<Point2> before = mesh.points();
  const SmoothingReport r = smooth(mesh, 1.0, 0);
  EXPECT_EQ(r.moved, 0u);
  EXPECT_EQ(r.refused, 0u);
  EXPECT_EQ(r.iterations, 0);
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) ASSERT_TRUE(sameBits(mesh.point(v), before[v]));
}

// ---- quality ----

TEST(Smoothing, ImprovesAJitteredLattice) {
  for (SwapCriterion criterion : {SwapCriterion::MaxMin, SwapCriterion::MinMax}) {
    SCOPED_TRACE(criterion == SwapCriterion::MaxMin ? "MaxMin" : "MinMax");
    Mesh mesh = triangulate(jitteredLattice(30, 0.3, 15), criterion);
    const double minAngle0 = meshQuality(mesh).minAngle;
    const double deviation0 = meanCentroidDeviation(mesh);
    const SmoothingReport r = smooth(mesh, 0.5, 10);
    ASSERT_EQ(validity(mesh), "");
    EXPECT_GT(r.moved, 0u);
    const double minAngle1 = meshQuality(mesh).minAngle;
    const double deviation1 = meanCentroidDeviation(mesh);
    EXPECT_GT(minAngle1, minAngle0 + 5.0) << minAngle0 << " -> " << minAngle1;
    EXPECT_LT(deviation1, 0.25 * deviation0) << deviation0 << " -> " << deviation1;
  }
}

// ---- the fixed set ----

TEST(Smoothing, ConstrainedEdgesKeepTheirEnds) {
  Mesh mesh = triangulate(test::uniformPoints(3000, 16));
  std::vector<std::pair<TriangleId, int>> constrained;
  std::set<VertexId> ends;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); t += 37) {
    if (!mesh.isCell(t) || mesh.isGhost(mesh.triangle(t).n[0])) continue;
    mesh.setConstrained(t, 0, true);
    constrained.push_back({t, 0});
    ends.insert(mesh.triangle(t).v[1]);
    ends.insert(mesh.triangle(t).v[2]);
  }
  ASSERT_GT(constrained.size(), 20u);
  ASSERT_EQ(validity(mesh), "");
  const std::vector<Point2> before = mesh.points();
  const std::vector<char> hull = hullMask(mesh);
  std::size_t othersMoved = 0;
  for (int it = 0; it < 5; ++it) {
    smooth(mesh, 0.8, 1);
    ASSERT_EQ(validity(mesh), "");
  }
  for (VertexId v : ends)
    EXPECT_TRUE(sameBits(mesh.point(v), before[v])) << "constrained end " << v << " moved";
  for (auto [t, i] : constrained) EXPECT_TRUE(mesh.isConstrained(t, i));
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (!hull[v] && !ends.count(v) && !sameBits(mesh.point(v), before[v])) ++othersMoved;
  EXPECT_GT(othersMoved, mesh.vertexCount() / 2);
}

TEST(Smoothing, OutsideTrianglesKeepTheirCorners) {
  Mesh mesh = triangulate(test::uniformPoints(3000, 17));
  // A round hole: every real triangle whose centroid is within 0.15 of the centre is outside the domain.
  std::set<VertexId> corners;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (mesh.isGhost(t)) continue;
    const Triangle& T = mesh.triangle(t);
    double x = 0, y = 0;
    for (VertexId v : T.v) {
      x += mesh.point(v).x / 3;
      y += mesh.point(v).y / 3;
    }
    if (std::hypot(x - 0.5, y - 0.5) < 0.15) {
      mesh.setOutside(t, true);
      corners.insert(T.v.begin(), T.v.end());
    }
  }
  ASSERT_GT(corners.size(), 50u);
  const std::size_t cells = mesh.cellCount();
  const std::vector<Point2> before = mesh.points();
  const double area = test::meshArea(mesh);
  for (int it = 0; it < 5; ++it) {
    const SmoothingReport r = smooth(mesh, 1.0, 1);
    EXPECT_GT(r.moved, 0u);
    ASSERT_EQ(validity(mesh), "");
  }
  for (VertexId v : corners)
    EXPECT_TRUE(sameBits(mesh.point(v), before[v])) << "outside corner " << v << " moved";
  EXPECT_EQ(mesh.cellCount(), cells);
  EXPECT_NEAR(test::meshArea(mesh), area, 1e-12 * area);
}

// ---- refused moves ----

// An arrowhead ("dart"): hull A (tip), D, B (wings), the notch N inside, and V just above the notch. The
// Delaunay triangulation gives V the non-convex ring A, D, N, B; the centroid of that ring, (0, -0.125),
// lies below the notch, where the cells (V, D, N) and (V, N, B) would fold. N is pinned by constraining the
// edges D-N and N-B, so only V is free.
TEST(Smoothing, RefusesAMoveThatWouldInvertACell) {
  const std::vector<Point2> pts = {{0, 3}, {-2, -2}, {2, -2}, {0, 0.5}, {0, 1}};
  const PointCloudTriangulation tri = triangulatePointCloud(pts, {});
  Mesh mesh = tri.mesh;
  const VertexId A = tri.vertexOfInput[0], D = tri.vertexOfInput[1], B = tri.vertexOfInput[2];
  const VertexId N = tri.vertexOfInput[3], V = tri.vertexOfInput[4];
  const std::vector<VertexId> ring = ringOf(mesh, V);
  ASSERT_EQ(std::set<VertexId>(ring.begin(), ring.end()), (std::set<VertexId>{A, D, N, B}));
  // The full move really folds a cell: the centroid is on the wrong side of D -> N.
  const Point2 centroid{0.0, (3.0 - 2.0 + 0.5 - 2.0) / 4.0};
  ASSERT_LT(orient2d(centroid, mesh.point(D), mesh.point(N)), 0);
  for (auto [a, b] : {std::pair{D, N}, std::pair{N, B}}) {
    const auto [t, i] = findEdge(mesh, a, b);
    ASSERT_NE(t, kNoId);
    mesh.setConstrained(t, i, true);
  }
  ASSERT_EQ(validity(mesh), "");
  const Point2 v0 = mesh.point(V);

  // c = 1 (to the centroid) and c = 0.5 (to y = 0.4375, still below the notch at 0.5) are refused.
  for (double c : {1.0, 0.5}) {
    SCOPED_TRACE(c);
    const SmoothingReport r = smooth(mesh, c, 3);
    EXPECT_EQ(r.refused, 3u);  // once per sweep
    EXPECT_GT(r.refused, 0u);
    EXPECT_EQ(r.moved, 0u);
    EXPECT_TRUE(sameBits(mesh.point(V), v0));
    ASSERT_EQ(validity(mesh), "");
  }
  // c = 0.3 stops above the notch (y = 1 - 0.3 * 1.125 = 0.6625): allowed.
  const SmoothingReport r = smooth(mesh, 0.3, 1);
  EXPECT_EQ(r.moved, 1u);
  EXPECT_EQ(r.refused, 0u);
  EXPECT_NEAR(mesh.point(V).y, 0.6625, 1e-15);
  EXPECT_EQ(mesh.point(V).x, 0.0);
  ASSERT_EQ(validity(mesh), "");
}

// The same dart inside a larger mesh: the arrowhead at the centre of a jittered lattice annulus whose
// points are all farther from it than any circumcircle of V's cells reaches (those lie within |x| < 10,
// -4 < y < 7), so the Delaunay triangulation still gives V the ring A, D, N, B. The ring is pinned by
// constraining its four edges; V's move is refused in every sweep while the annulus smooths.
TEST(Smoothing, RefusesInsideALargerMesh) {
  std::vector<Point2> pts = {{0, 3}, {-2, -2}, {2, -2}, {0, 0.5}, {0, 1}};
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) {
      if (std::max(std::abs(i), std::abs(j)) < 12) continue;
      const bool boundary = std::max(std::abs(i), std::abs(j)) == 20;
      pts.push_back({i + (boundary ? 0.0 : jitter(rng)), j + (boundary ? 0.0 : jitter(rng))});
    }
  const PointCloudTriangulation tri = triangulatePointCloud(pts, {});
  Mesh mesh = tri.mesh;
  const VertexId A = tri.vertexOfInput[0], D = tri.vertexOfInput[1], B = tri.vertexOfInput[2];
  const VertexId N = tri.vertexOfInput[3], V = tri.vertexOfInput[4];
  const std::vector<VertexId> ring = ringOf(mesh, V);
  ASSERT_EQ(std::set<VertexId>(ring.begin(), ring.end()), (std::set<VertexId>{A, D, N, B}));
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const auto [t, i] = findEdge(mesh, ring[k], ring[(k + 1) % ring.size()]);
    ASSERT_NE(t, kNoId);
    mesh.setConstrained(t, i, true);
  }
  ASSERT_EQ(validity(mesh), "");
  const Point2 v0 = mesh.point(V);
  const double area = test::meshArea(mesh);
  for (int it = 0; it < 3; ++it) {
    const SmoothingReport r = smooth(mesh, 1.0, 1);
    EXPECT_GT(r.refused, 0u);
    EXPECT_GT(r.moved, 100u);
    EXPECT_TRUE(sameBits(mesh.point(V), v0));
    ASSERT_EQ(validity(mesh), "");
    EXPECT_NEAR(test::meshArea(mesh), area, 1e-12 * area);
  }
}

// ---- options, progress, cancellation ----

TEST(Smoothing, InvalidOptionsThrowAndTouchNothing) {
  Mesh mesh = triangulate(test::uniformPoints(300, 18));
  const std::vector<Point2> before = mesh.points();
  EXPECT_THROW(smooth(mesh, -0.1, 1), std::invalid_argument);
  EXPECT_THROW(smooth(mesh, 1.0000001, 1), std::invalid_argument);
  EXPECT_THROW(smooth(mesh, std::numeric_limits<double>::quiet_NaN(), 1), std::invalid_argument);
  EXPECT_THROW(smooth(mesh, std::numeric_limits<double>::infinity(), 1), std::invalid_argument);
  EXPECT_THROW(smooth(mesh, 0.5, -1), std::invalid_argument);
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) ASSERT_TRUE(sameBits(mesh.point(v), before[v]));
  EXPECT_NO_THROW(smooth(mesh, 0.0, 1));
  EXPECT_NO_THROW(smooth(mesh, 1.0, 1));
}

class RecordingObserver : public ProgressObserver {
 public:
  explicit RecordingObserver(std::size_t cancelAfter = std::numeric_limits<std::size_t>::max())
      : cancelAfter_(cancelAfter) {}
  void progress(std::string_view stage, std::size_t done, std::size_t total) override {
    calls.push_back({std::string(stage), done, total});
  }
  bool cancelRequested() const override { return calls.size() >= cancelAfter_; }
  struct Call {
    std::string stage;
    std::size_t done, total;
  };
  std::vector<Call> calls;

 private:
  std::size_t cancelAfter_;
};

TEST(Smoothing, ReportsOneProgressCallPerSweep) {
  Mesh mesh = triangulate(test::uniformPoints(1000, 19));
  RecordingObserver observer;
  const SmoothingReport r = smooth(mesh, 0.5, 4, &observer);
  EXPECT_EQ(r.iterations, 4);
  ASSERT_EQ(observer.calls.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(observer.calls[i].stage, "Smoothing");
    EXPECT_EQ(observer.calls[i].done, i + 1);
    EXPECT_EQ(observer.calls[i].total, 4u);
  }
}

TEST(Smoothing, CancelBetweenSweepsLeavesAValidMesh) {
  Mesh mesh = triangulate(test::uniformPoints(2000, 20));
  const std::vector<Point2> before = mesh.points();
  const double area = test::meshArea(mesh);
  RecordingObserver observer(2);  // cancel once two sweeps are reported
  EXPECT_THROW(smooth(mesh, 0.9, 10, &observer), OperationCancelled);
  EXPECT_EQ(observer.calls.size(), 2u);
  ASSERT_EQ(validity(mesh), "");
  for (VertexId v : hullVertices(mesh)) EXPECT_TRUE(sameBits(mesh.point(v), before[v]));
  EXPECT_NEAR(test::meshArea(mesh), area, 1e-12 * area);
  // The same mesh can be smoothed again afterwards.
  EXPECT_NO_THROW(smooth(mesh, 0.9, 1));
  ASSERT_EQ(validity(mesh), "");
}

TEST(Smoothing, CancelWithinASweepLeavesAValidMesh) {
  // More free vertices than the cancel-polling stride, so the request is seen part way through sweep one.
  Mesh mesh = triangulate(test::uniformPoints(40000, 21));
  const std::vector<Point2> before = mesh.points();
  RecordingObserver observer(0);  // cancel at once
  EXPECT_THROW(smooth(mesh, 1.0, 3, &observer), OperationCancelled);
  EXPECT_TRUE(observer.calls.empty());
  ASSERT_EQ(validity(mesh), "");
  std::size_t moved = 0;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) moved += sameBits(mesh.point(v), before[v]) ? 0 : 1;
  EXPECT_GT(moved, 0u);                      // some whole moves were made ...
  EXPECT_LT(moved, mesh.vertexCount() / 2);  // ... and the sweep stopped early
}

}  // namespace
}  // namespace harley
