// Regression tests for the refinement defects of issue 10, each named after its bug, and the corner rules
// that fixed the second: the bookkeeping of boundary vertices across insertions (a read through a reference
// into an array the insertion grew), refinement that never ended on a spiky polygon with the spline
// boundary, and a spline that turned polygons (a glyph) into blobs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "domain/DomainTriangulation.h"
#include "geometry/CurveCorners.h"
#include "geometry/Predicates.h"
#include "io/PointFile.h"
#include "mesh/Connectivity.h"
#include "quality/CellQuality.h"
#include "refine/Refinement.h"
#include "support/Generators.h"
#include "support/MeshChecks.h"
#include "support/Shapes.h"
#include "support/TestData.h"

namespace harley {
namespace {

using Curve = std::vector<Point2>;

Domain makeDomain(const std::vector<Curve>& curves, SwapCriterion criterion = SwapCriterion::MaxMin) {
  std::vector<bool> ccw;
  for (const Curve& c : curves) ccw.push_back(test::signedArea(c) > 0);
  DomainOptions o;
  o.criterion = criterion;
  return triangulateDomain(curves, ccw, {}, o);
}

// Every curve is a closed chain of constrained edges between cells, and every boundary edge of the mesh
// (a cell beside a non-cell) is on exactly one curve: the curve bookkeeping agrees with the mesh.
void expectCurvesMatchMesh(const Domain& d) {
  std::set<std::pair<VertexId, VertexId>> onCurves;
  for (const DomainCurve& c : d.curves) {
    ASSERT_GE(c.vertices.size(), 3u);
    for (std::size_t p = 0; p < c.vertices.size(); ++p) {
      const VertexId a = c.vertices[p], b = c.vertices[(p + 1) % c.vertices.size()];
      const EdgeRef e = findEdge(d.mesh, a, b);
      ASSERT_TRUE(e.found()) << "curve edge " << a << "-" << b << " is not in the mesh";
      ASSERT_TRUE(d.mesh.isConstrained(e.triangle, e.index));
      ASSERT_TRUE(onCurves.insert({std::min(a, b), std::max(a, b)}).second) << "a curve edge listed twice";
    }
  }
  std::size_t boundaryEdges = 0;
  for (TriangleId t = 0; t < d.mesh.triangleSlotCount(); ++t) {
    if (!d.mesh.isCell(t)) continue;
    for (int i = 0; i < 3; ++i)
      if (!d.mesh.isCell(d.mesh.triangle(t).n[i])) ++boundaryEdges;
  }
  EXPECT_EQ(boundaryEdges, onCurves.size());
}

// Refines and checks what every case must hold afterwards: a valid mesh whose curves agree with it.
RefinementReport refineChecked(Domain& d, const RefinementOptions& o) {
  const RefinementReport r = refineDomain(d, o);
  std::string why;
  const bool valid = d.mesh.isValid(&why);
  EXPECT_TRUE(valid) << why;
  if (valid) expectCurvesMatchMesh(d);
  return r;
}

// The point lies on the segment a-b up to the rounding of a split point computed on it (a point on a
// tilted segment is rarely exactly representable): a spline point would be off by far more.
bool onSegment(const Point2& p, const Point2& a, const Point2& b) {
  return test::segmentDistance(p, a, b) <= 1e-13 * std::hypot(b.x - a.x, b.y - a.y);
}

// Defect 1 of issue 10: splitSegment read the two ends' entries through references into the boundary
// array after the insertion had grown (and so reallocated) it; caught by AddressSanitizer as a
// heap-use-after-free. A cell limit small against the splits a spiky polygon needs makes the array outgrow
// the room reserved from the limit early.
TEST(RefinementRegression, SplitSegmentReadsNoBoundaryEntryThroughAStaleReference) {
  const test::Shape shape = test::spikyPolygon(300, 7);
  Domain d = makeDomain(shape.curves);
  const std::size_t before = d.mesh.cellCount();
  RefinementOptions o;
  o.measure = ShapeMeasure::MinAngle;
  o.target = 20.7;
  o.maxCells = before + 4000;
  const RefinementReport r = refineChecked(d, o);
  EXPECT_GT(r.segmentSplits, 1000u) << "the case must be dominated by boundary splits";
  EXPECT_LE(d.mesh.cellCount(), o.maxCells);
}

// Defect 2 of issue 10: with the spline boundary (the default), refinement of a spiky polygon kept making
// new small angles and ran to any cell limit, the worst angle never moving. Now it stops by itself, far
// below the limit, and says why.
TEST(RefinementRegression, SpikyPolygonRefinementStopsByItselfWithTheDefaultBoundary) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const test::Shape shape = test::spikyPolygon(1000, seed);
    Domain d = makeDomain(shape.curves);
    RefinementOptions o;
    o.measure = ShapeMeasure::MinAngle;
    o.target = 20.7;
    o.maxCells = 2'000'000;
    const RefinementReport r = refineChecked(d, o);
    EXPECT_LT(d.mesh.cellCount(), o.maxCells / 10) << "seed " << seed;
    EXPECT_FALSE(r.targetReached);
    EXPECT_EQ(r.stop, RefinementStop::Unreachable) << r.stopReason;
    EXPECT_NE(r.stopReason.find("cannot be reached"), std::string::npos) << r.stopReason;
    // The cells left under the target are the rungs of the ladders that concentric shells build in the
    // spikes (Shewchuk's rule leaves them): all three corners on the boundary. No interior vertex is in a
    // bad cell.
    std::set<VertexId> boundary;
    for (const DomainCurve& c : d.curves) boundary.insert(c.vertices.begin(), c.vertices.end());
    std::size_t bad = 0;
    for (TriangleId t = 0; t < d.mesh.triangleSlotCount(); ++t) {
      if (!d.mesh.isCell(t)) continue;
      const Triangle& T = d.mesh.triangle(t);
      if (minAngleDegrees(d.mesh.point(T.v[0]), d.mesh.point(T.v[1]), d.mesh.point(T.v[2])) >= 20.7 - 1e-9)
        continue;
      ++bad;
      for (VertexId v : T.v)
        EXPECT_TRUE(boundary.count(v)) << "a bad cell with an interior corner, seed " << seed;
    }
    EXPECT_GT(bad, 0u);
  }
}

// The same with MinMax swapping and the aspect-ratio measure (defect 4's case, small).
TEST(RefinementRegression, SpikyPolygonMinMaxAspectRatioRefinementStopsByItself) {
  const test::Shape shape = test::spikyPolygon(1000, 4);
  Domain d = makeDomain(shape.curves, SwapCriterion::MinMax);
  RefinementOptions o;
  o.criterion = SwapCriterion::MinMax;
  o.target = 1.5;
  o.maxCells = 2'000'000;
  const RefinementReport r = refineChecked(d, o);
  EXPECT_LT(d.mesh.cellCount(), o.maxCells / 10);
  EXPECT_NE(r.stop, RefinementStop::CellLimit) << r.stopReason;
}

// Defect 2, second half: the spline moved a glyph's boundary by 11.7% of its size and grew its area by
// 32%; its triangular counter became a rounded blob. A polygon must stay that polygon: every boundary
// vertex lies exactly on one of the input segments, and the cells' area is the polygon's.
TEST(RefinementRegression, GlyphKeepsItsPolygonWithTheDefaultBoundary) {
  for (const char letter : {'A', 'E'}) {
    const test::Shape shape = test::glyph(letter);
    Domain d = makeDomain(shape.curves);
    RefinementOptions o;
    o.measure = ShapeMeasure::MinAngle;
    o.target = 30.0;
    o.maxCells = 200'000;
    const RefinementReport r = refineChecked(d, o);
    EXPECT_GT(r.segmentSplits, 4u);
    double polygonArea = 0;
    for (std::size_t k = 0; k < shape.curves.size(); ++k) {
      const double a = std::abs(test::signedArea(shape.curves[k]));
      polygonArea += k + 1 == shape.curves.size() ? a : -a;
    }
    EXPECT_NEAR(test::meshArea(d.mesh), polygonArea, 1e-12 * polygonArea) << letter;
    ASSERT_EQ(d.curves.size(), shape.curves.size());
    for (std::size_t k = 0; k < d.curves.size(); ++k) {
      const Curve& input = shape.curves[k];
      for (VertexId v : d.curves[k].vertices) {
        const Point2& p = d.mesh.point(v);
        bool found = false;
        for (std::size_t i = 0; i < input.size() && !found; ++i)
          found = onSegment(p, input[i], input[(i + 1) % input.size()]);
        EXPECT_TRUE(found) << letter << ": boundary point (" << p.x << ", " << p.y << ") of curve " << k + 1
                           << " is off the input polygon";
      }
    }
  }
}

// Smooth runs still follow the spline: on the NLR 7301 main element (every fourth point, so that its
// segments need splitting), split points away from the trailing edge leave the polygon's chords, while
// those on the two pieces at the trailing edge (a corner) stay on their chords.
TEST(RefinementRegression, AirfoilSplitPointsFollowTheSplineAlongSmoothRunsOnly) {
  const Curve full = test::readAirfoil("NLR7301-main.dat");
  Curve airfoil;
  for (std::size_t i = 0; i < full.size(); i += 4) airfoil.push_back(full[i]);
  const Curve farField = test::circleCurve(0.5, 0.0, 0.75, 64);  // close, so the airfoil is split often
  const std::vector<bool> corner = findCorners(airfoil);
  std::size_t corners = 0;
  for (bool c : corner) corners += c;
  EXPECT_EQ(corners, 1u) << "the trailing edge only";
  Domain d = makeDomain({airfoil, farField});
  RefinementOptions o;  // by cell count only: the worst cells first, until the limit
  o.measure = ShapeMeasure::MinAngle;
  o.maxCells = 20'000;
  refineChecked(d, o);
  std::size_t offChord = 0, onCornerPieces = 0;
  const std::size_t n = airfoil.size();
  for (VertexId v : d.curves[0].vertices) {
    const Point2& p = d.mesh.point(v);
    if (std::find(airfoil.begin(), airfoil.end(), p) != airfoil.end()) continue;
    // The piece it came from: the nearest chord (by distance to the segment).
    std::size_t best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      const double distance = test::segmentDistance(p, airfoil[i], airfoil[(i + 1) % n]);
      if (distance < bestDistance) bestDistance = distance, best = i;
    }
    const bool cornerPiece = corner[best] || corner[(best + 1) % n];
    if (cornerPiece) {
      ++onCornerPieces;
      EXPECT_LT(bestDistance, 1e-12) << "a split point off a corner's piece";
    } else if (bestDistance > 1e-9) {
      ++offChord;
    }
  }
  EXPECT_GT(offChord, 20u) << "split points on smooth pieces should follow the spline";
  EXPECT_GT(onCornerPieces, 0u);
}

TEST(CurveCorners, TurningAnglesAndTheThreshold) {
  const auto corners = [](const Curve& c, double angle) {
    const std::vector<bool> found = findCorners(c, angle);
    return std::count(found.begin(), found.end(), true);
  };
  const Curve square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (double t : turningAngles(square)) EXPECT_NEAR(t, 90.0, 1e-12);
  EXPECT_EQ(corners(square, kDefaultCornerAngle), 4);
  EXPECT_EQ(corners(square, 90.0), 0);  // more than the threshold makes a corner
  // A 64-gon turns by 5.625 degrees at each point: no corners at the default, all at 5.
  const Curve circle = test::circleCurve(0, 0, 1, 64);
  EXPECT_EQ(corners(circle, kDefaultCornerAngle), 0);
  EXPECT_EQ(corners(circle, 5.0), 64);
  // A spike turns by nearly 180 degrees; a point on a straight run by 0.
  const Curve spike = {{0, 0}, {1, 0}, {2, 0}, {0, 1e-3}};
  const std::vector<double> t = turningAngles(spike);
  EXPECT_NEAR(t[1], 0.0, 1e-12);
  EXPECT_GT(t[2], 179.9);
}

// The per-curve choices: a straight curve keeps its polygon even where it is smooth, a smooth curve takes
// spline points even next to its corners.
TEST(CurveCorners, PerCurveBoundaryChoices) {
  const Curve hole = test::circleCurve(0, 0, 1, 24);
  const Curve square = {{-3, -3}, {3, -3}, {3, 3}, {-3, 3}};
  for (const CurveBoundary mode : {CurveBoundary::Straight, CurveBoundary::Smooth, CurveBoundary::Auto}) {
    Domain d = makeDomain({hole, square});
    RefinementOptions o;
    o.measure = ShapeMeasure::MinAngle;  // by cell count only, so that both curves are split often
    o.maxCells = 5'000;
    o.curveBoundary = {mode, CurveBoundary::Smooth};
    refineChecked(d, o);
    std::size_t holeOff = 0, squareOff = 0;
    const auto offPolygon = [&](const Point2& p, const Curve& c) {
      for (std::size_t i = 0; i < c.size(); ++i)
        if (onSegment(p, c[i], c[(i + 1) % c.size()])) return false;
      return true;
    };
    for (VertexId v : d.curves[0].vertices) holeOff += offPolygon(d.mesh.point(v), hole);
    for (VertexId v : d.curves[1].vertices) squareOff += offPolygon(d.mesh.point(v), square);
    if (mode == CurveBoundary::Straight)
      EXPECT_EQ(holeOff, 0u);
    else
      EXPECT_GT(holeOff, 0u) << curveBoundaryName(mode);
    // The square's sides are axis-parallel: the per-coordinate spline keeps them straight even when asked
    // to spline them (CurveSpline.h), so "smooth" costs a polygon like this nothing.
    EXPECT_EQ(squareOff, 0u);
  }
}

}  // namespace
}  // namespace harley

namespace harley {
namespace {

// Defect 4 of issue 10: MinMax refinement of a spiky polygon slowed to about 400 cells per second. A MinMax
// mesh keeps slivers whose circumcircles hold many vertices, so a cell's walk to its circumcentre crossed a
// whole fan of them to a segment on the far wall of a thin channel that it did not encroach; splitting that
// segment left the cell as it was, so it walked again, each split one more sliver to cross (walks of
// thousands of triangles). Counted, not timed: the walks stay short on average, as they are for MaxMin.
// (Before the fix this case took minutes; a test timeout is a failure too.)
TEST(RefinementRegression, MinMaxRefinementWalksStayShortOnASpikyPolygon) {
  for (const std::uint64_t seed : {1u, 2u}) {
    for (const SwapCriterion criterion : {SwapCriterion::MaxMin, SwapCriterion::MinMax}) {
      const test::Shape shape = test::spikyPolygon(1000, seed);
      Domain d = makeDomain(shape.curves, criterion);
      RefinementOptions o;
      o.criterion = criterion;
      o.target = 1.5;
      o.maxCells = 100'000;
      // Spline throughout, as the default boundary was when this was found: the channels of slivers form
      // between spline points (with corners found, the spikes' sides are straight and they do not).
      o.curveBoundary = {CurveBoundary::Smooth};
      const RefinementReport r = refineChecked(d, o);
      ASSERT_GT(r.walks, 1000u);
      EXPECT_LT(double(r.walkSteps), 4.0 * double(r.walks))
          << (criterion == SwapCriterion::MinMax ? "MinMax" : "MaxMin") << ", seed " << seed << ": "
          << r.walkSteps << " steps in " << r.walks << " walks";
    }
  }
}

// A MinMax insertion may flip edges away from the new vertex (backward propagation); the cells those flips
// make must be queued too, or refinement stops with bad cells it never looked at (issue 10: Case 3 with
// MinMax and aspect ratio 1.5 stopped at 1.862 claiming no cell was left).
TEST(RefinementRegression, MinMaxRefinementQueuesTheCellsItsFlipsMake) {
  const PointInput input = readPointFile(test::sourcePath("examples/case3.input"));
  std::vector<Curve> curves;
  for (const auto& c : input.curves) curves.push_back(c.points);
  Domain d = makeDomain(curves, SwapCriterion::MinMax);
  RefinementOptions o;
  o.criterion = SwapCriterion::MinMax;
  o.target = 1.5;
  const RefinementReport r = refineChecked(d, o);
  EXPECT_TRUE(r.targetReached) << r.stopReason << ", worst " << r.worst;
  EXPECT_LE(r.worst, 1.5);
}

// Found refining the Case 3 example (three airfoil elements in a far-field circle) by cell count: past
// about 2*10^5 cells, 73% of the cells of a 10^6-cell mesh sat within 0.05 of one point. Once every cell is
// as good as circumcentre refinement makes them (aspect ratio about 1.37), refining the worst cell makes
// children of the same shape, and the queue, most recent first within a badness bucket, refined them ever
// deeper in one spot. Refinement by cell count, or towards a target stricter than that settled quality,
// must spread instead. The oracle counts the vertices in each square of a 16 x 16 grid over the domain:
// before the fix the fullest square of a 20,000-cell aspect-ratio mesh held 12% of them (a uniform mesh
// puts 0.4% in each), after it 2 to 3%.
TEST(RefinementRegression, RefinementByCellCountSpreadsInsteadOfCrowdingOneSpot) {
  Curve square;
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i < 8; ++i) {
      const double s = i / 8.0;
      const Point2 corners[4] = {{s, 0}, {1, s}, {1 - s, 1}, {0, 1 - s}};
      square.push_back(corners[side]);
    }
  struct Case {
    ShapeMeasure measure;
    double target;  // 0: by cell count only; else a target stricter than refinement settles at
    bool straight;
  };
  for (const Case c :
       {Case{ShapeMeasure::AspectRatio, 0.0, false}, Case{ShapeMeasure::AspectRatio, 0.0, true},
        Case{ShapeMeasure::AspectRatio, 1.2, false}, Case{ShapeMeasure::MinAngle, 0.0, false},
        Case{ShapeMeasure::MinAngle, 36.0, true}}) {
    SCOPED_TRACE(testing::Message() << (c.measure == ShapeMeasure::AspectRatio ? "aspect ratio" : "min angle")
                                    << " target " << c.target << (c.straight ? " straight" : " spline"));
    Domain d = makeDomain({square});
    RefinementOptions o;
    o.measure = c.measure;
    o.target = c.target;
    o.maxCells = 20'000;
    o.straightBoundary = c.straight;
    const RefinementReport r = refineChecked(d, o);
    EXPECT_EQ(r.stop, RefinementStop::CellLimit);
    ASSERT_GT(d.mesh.cellCount(), 19'900u);
    constexpr int kSquares = 16;
    std::vector<std::size_t> inSquare(kSquares * kSquares, 0);
    std::size_t vertices = 0;
    for (VertexId v = 0; v < d.mesh.vertexCount(); ++v) {
      const Point2& p = d.mesh.point(v);
      if (p.x < 0 || p.x > 1 || p.y < 0 || p.y > 1) continue;  // the corners of the box round the domain
      const int i = std::min(kSquares - 1, static_cast<int>(p.x * kSquares));
      const int j = std::min(kSquares - 1, static_cast<int>(p.y * kSquares));
      ++inSquare[i * kSquares + j];
      ++vertices;
    }
    const std::size_t fullest = *std::max_element(inSquare.begin(), inSquare.end());
    EXPECT_LT(static_cast<double>(fullest) / vertices, 0.06) << fullest << " of " << vertices << " vertices";
  }
}

}  // namespace
}  // namespace harley
