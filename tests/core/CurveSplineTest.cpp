// The boundary spline (core/geometry/CurveSpline.h): exact data points, straight sides kept straight,
// accuracy on a circle, and monotonicity / C1 / no self-intersection on a real airfoil (NLR 7301 main).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/CurveSpline.h"
#include "geometry/Predicates.h"
#include "support/TestData.h"

namespace harley {
namespace {

// ---- Helpers ----------------------------------------------------------------------------------------------

double distance(const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Distance from p to the segment ab.
double distanceToSegment(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double u = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return distance(p, {a.x + u * dx, a.y + u * dy});
}

bool inBox(const Point2& p, const Point2& a, const Point2& b) {
  return p.x >= std::min(a.x, b.x) && p.x <= std::max(a.x, b.x) && p.y >= std::min(a.y, b.y) &&
         p.y <= std::max(a.y, b.y);
}

// A name line, then "x y" per line. The file closes the curve by repeating the trailing edge at the end;
// CurveSpline wants the curve without that repetition.
std::vector<Point2> readAirfoil(const std::string& path) {
  std::istringstream in(test::readFile(path));
  std::string name;
  std::getline(in, name);
  std::vector<Point2> points;
  double x, y;
  while (in >> x >> y) points.push_back({x, y});
  if (points.size() > 1 && points.front() == points.back()) points.pop_back();
  return points;
}

std::vector<Point2> circle(int n, double radius, Point2 centre, double phase) {
  std::vector<Point2> points;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * (k + phase) / n;
    points.push_back({centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)});
  }
  return points;
}

// Points along the sides of an axis-parallel rectangle [0, 4] x [0, 1.5], counter-clockwise, unevenly
// spaced; optionally rotated by `angle` about the origin and shifted.
std::vector<Point2> rectangle(double angle = 0.0, Point2 shift = {0.0, 0.0}) {
  const std::vector<Point2> raw = {{0, 0},   {0.3, 0}, {1.1, 0}, {2.5, 0},   {4, 0},   {4, 0.2},
                                   {4, 0.9}, {4, 1.5}, {3, 1.5}, {1.7, 1.5}, {0, 1.5}, {0, 0.7}};
  std::vector<Point2> points;
  const double c = std::cos(angle), s = std::sin(angle);
  for (const Point2& p : raw) points.push_back({shift.x + c * p.x - s * p.y, shift.y + s * p.x + c * p.y});
  return points;
}

// The parameters of 2^depth equal-chord splits of piece `segment`, found by splitting sub-pieces in turn as
// refinement does (0 and 1 included).
std::vector<double> repeatedSplits(const CurveSpline& spline, std::size_t segment, int depth) {
  std::vector<double> t = {0.0, 1.0};
  for (int level = 0; level < depth; ++level) {
    std::vector<double> finer = {t.front()};
    for (std::size_t k = 0; k + 1 < t.size(); ++k) {
      finer.push_back(spline.splitParameter(segment, t[k], t[k + 1]));
      finer.push_back(t[k + 1]);
    }
    t = std::move(finer);
  }
  return t;
}

// Every split point (the midpoint, a few fixed parameters, and repeated splits) of a piece lies on the
// segment between its end points.
void expectPieceOnChord(const CurveSpline& spline, std::size_t i, double tolerance) {
  const std::size_t n = spline.segmentCount();
  const Point2 a = spline.points()[i], b = spline.points()[(i + 1) % n];
  std::vector<Point2> samples = {spline.midpoint(i)};
  for (double t = 0.05; t < 1.0; t += 0.05) samples.push_back(spline.pointOn(i, t));
  for (double t : repeatedSplits(spline, i, 4)) samples.push_back(spline.pointOn(i, t));
  for (const Point2& p : samples) EXPECT_LE(distanceToSegment(p, a, b), tolerance) << "piece " << i;
}

// ---- Construction -----------------------------------------------------------------------------------------

TEST(CurveSpline, RejectsInvalidCurves) {
  EXPECT_THROW(CurveSpline({}), std::invalid_argument);
  EXPECT_THROW(CurveSpline({{0, 0}}), std::invalid_argument);
  EXPECT_THROW(CurveSpline({{0, 0}, {1, 0}}), std::invalid_argument);
  // Consecutive duplicates, also the first point repeated at the end.
  EXPECT_THROW(CurveSpline({{0, 0}, {1, 0}, {1, 0}, {0, 1}}), std::invalid_argument);
  EXPECT_THROW(CurveSpline({{0, 0}, {1, 0}, {0, 1}, {0, 0}}), std::invalid_argument);
  EXPECT_THROW(CurveSpline({{0, 0}, {1, 0}, {0, std::numeric_limits<double>::quiet_NaN()}}),
               std::invalid_argument);
  EXPECT_THROW(CurveSpline({{0, 0}, {std::numeric_limits<double>::infinity(), 0}, {0, 1}}),
               std::invalid_argument);
  // Equal points that are not consecutive are allowed (a curve may touch itself).
  EXPECT_NO_THROW(CurveSpline({{0, 0}, {1, 0}, {0, 0}, {0, 1}}));
}

TEST(CurveSpline, RejectsOutOfRangeArguments) {
  const CurveSpline spline({{0, 0}, {1, 0}, {0, 1}});
  EXPECT_THROW(spline.pointOn(3, 0.5), std::out_of_range);
  EXPECT_THROW(spline.pointOn(0, -0.1), std::out_of_range);
  EXPECT_THROW(spline.pointOn(0, 1.1), std::out_of_range);
  EXPECT_THROW(spline.pointOn(0, std::numeric_limits<double>::quiet_NaN()), std::out_of_range);
  EXPECT_THROW(spline.splitParameter(0, 0.6, 0.4), std::out_of_range);
  EXPECT_THROW(spline.midpoint(3), std::out_of_range);
  EXPECT_EQ(spline.splitParameter(1, 0.25, 0.25), 0.25);
}

TEST(CurveSpline, SegmentCountIsPointCount) {
  EXPECT_EQ(CurveSpline({{0, 0}, {1, 0}, {0, 1}}).segmentCount(), 3u);
  EXPECT_EQ(CurveSpline(rectangle()).segmentCount(), rectangle().size());
}

TEST(CurveSpline, ReproducesDataPointsExactly) {
  for (const std::vector<Point2>& points : {rectangle(0.4, {10.0, -3.0}), circle(37, 2.5, {1.0, -0.5}, 0.2),
                                            readAirfoil(test::testDataPath("nlr7301/NLR7301-main.dat"))}) {
    const CurveSpline spline(points);
    const std::size_t n = points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 start = spline.pointOn(i, 0.0), end = spline.pointOn(i, 1.0);
      EXPECT_EQ(start.x, points[i].x);
      EXPECT_EQ(start.y, points[i].y);
      EXPECT_EQ(end.x, points[(i + 1) % n].x);
      EXPECT_EQ(end.y, points[(i + 1) % n].y);
    }
  }
}

// ---- Straight sides ---------------------------------------------------------------------------------------

TEST(CurveSpline, SquareSidesStayStraight) {
  for (double scale : {1.0, 1e-3, 1e4}) {
    const Point2 o = {7.0 * scale, -3.0 * scale};
    const CurveSpline spline(
        {{o.x, o.y}, {o.x + scale, o.y}, {o.x + scale, o.y + scale}, {o.x, o.y + scale}});
    for (std::size_t i = 0; i < 4; ++i) expectPieceOnChord(spline, i, 1e-12 * scale);
  }
}

TEST(CurveSpline, RectangleWithPointsAlongSidesStaysOnSides) {
  const CurveSpline spline(rectangle());
  for (std::size_t i = 0; i < spline.segmentCount(); ++i) expectPieceOnChord(spline, i, 1e-12 * 4.0);
}

// A tilted straight run: pieces whose end points and both outer neighbours are collinear stay on their
// line. (The pieces next to a tilted corner bow, as the per-coordinate construction implies; they still
// keep to their bounding boxes.)
TEST(CurveSpline, TiltedStraightRunsStayStraight) {
  const std::vector<Point2> raw = rectangle();
  const std::vector<Point2> points = rectangle(0.4, {10.0, -3.0});
  const CurveSpline spline(points);
  const std::size_t n = points.size();
  int straightPieces = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& p1 = points[i];
    const Point2& p2 = points[(i + 1) % n];
    // Rotation rounds the coordinates, so collinearity is judged on the unrotated rectangle.
    const bool straight = orient2d(raw[(i + n - 1) % n], raw[i], raw[(i + 1) % n]) == 0 &&
                          orient2d(raw[i], raw[(i + 1) % n], raw[(i + 2) % n]) == 0;
    if (straight) {
      ++straightPieces;
      expectPieceOnChord(spline, i, 1e-12 * 14.0);
    }
    for (double t = 0.05; t < 1.0; t += 0.05) EXPECT_TRUE(inBox(spline.pointOn(i, t), p1, p2)) << i;
  }
  EXPECT_EQ(straightPieces, 4);  // pieces 1, 2 (bottom), 5 (right) and 8 (top)
}

// ---- Monotonicity -----------------------------------------------------------------------------------------

// Along a piece whose end points differ in a coordinate, that coordinate, sampled at t = k / 64, strictly
// increases or decreases: the cubic is monotone of itself. (pointOn also clamps into the bounding box
// against rounding; a cubic that overshot would show up here as a flat run at the bound.)
void expectStrictlyMonotonePieces(const CurveSpline& spline) {
  const std::size_t n = spline.segmentCount();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 a = spline.points()[i], b = spline.points()[(i + 1) % n];
    Point2 previous = a;
    for (int k = 1; k <= 64; ++k) {
      const Point2 p = spline.pointOn(i, k / 64.0);
      if (a.x != b.x) {
        EXPECT_EQ(p.x > previous.x, b.x > a.x) << "piece " << i << " k " << k;
      } else {
        EXPECT_EQ(p.x, a.x) << "piece " << i;
      }
      if (a.y != b.y) {
        EXPECT_EQ(p.y > previous.y, b.y > a.y) << "piece " << i << " k " << k;
      } else {
        EXPECT_EQ(p.y, a.y) << "piece " << i;
      }
      previous = p;
    }
  }
}

// A staircase: long treads and short risers alternate, so next to every step one secant slope is 50x the
// other. The unlimited parabola slope would overshoot there; the Fritsch–Carlson limit keeps every piece
// monotone.
TEST(CurveSpline, StaircaseStaysMonotone) {
  const CurveSpline spline(
      {{0, 0}, {1, 0.02}, {1.02, 1}, {2, 1.02}, {2.02, 2}, {3, 2.02}, {3.02, 3}, {-1, 3.01}, {-1.01, 0.5}});
  expectStrictlyMonotonePieces(spline);
}

// ---- A circle ---------------------------------------------------------------------------------------------

struct CircleErrors {
  double spline = 0.0;  // the largest | |midpoint - centre| - R | over the pieces, relative to R
  double chord = 0.0;   // the same for the chord midpoints
  double splineMean = 0.0;
  double chordMean = 0.0;
};

CircleErrors circleErrors(int n, double phase) {
  const double radius = 2.5;
  const Point2 centre = {1.0, -0.5};
  const std::vector<Point2> points = circle(n, radius, centre, phase);
  const CurveSpline spline(points);
  CircleErrors e;
  for (int i = 0; i < n; ++i) {
    const Point2 a = points[i], b = points[(i + 1) % n];
    const Point2 m = spline.midpoint(i);
    const Point2 chordMid = {0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
    const double splineError = std::abs(distance(m, centre) - radius) / radius;
    const double chordError = std::abs(distance(chordMid, centre) - radius) / radius;
    // The circle runs counter-clockwise, so the arc side of each chord is its right.
    EXPECT_LT(orient2d(a, b, m), 0) << "n " << n << " piece " << i << " midpoint not on the arc side";
    EXPECT_LE(splineError, chordError) << "n " << n << " piece " << i;
    e.spline = std::max(e.spline, splineError);
    e.chord = std::max(e.chord, chordError);
    e.splineMean += splineError / n;
    e.chordMean += chordError / n;
  }
  return e;
}

// Samples at 2 pi k / n with n a multiple of 4, so the extrema of x and y are data points.
TEST(CurveSpline, CircleMidpointsAreFarCloserThanChordMidpoints) {
  double previous = std::numeric_limits<double>::infinity();
  for (int n : {16, 64, 256}) {
    const CircleErrors e = circleErrors(n, 0.0);
    std::printf("circle n=%3d: max relative error spline %.3e, chord %.3e, ratio %.1f\n", n, e.spline,
                e.chord, e.chord / e.spline);
    EXPECT_LT(e.spline, previous);
    previous = e.spline;
    EXPECT_GE(e.chord / e.spline, 10.0) << "n " << n;
    if (n >= 64) {
      EXPECT_GE(e.chord / e.spline, 100.0) << "n " << n;
    }
  }
}

// Sampled off the extrema (phase 0.37), the pieces that contain an extremum of x or y are flattened to the
// data there (monotone: no overshoot), so the worst piece gains little; the others are still far better.
TEST(CurveSpline, CircleSampledOffItsExtremaIsNeverWorseThanChords) {
  double previous = std::numeric_limits<double>::infinity();
  for (int n : {16, 64, 256}) {
    const CircleErrors e = circleErrors(n, 0.37);
    std::printf(
        "circle n=%3d, phase 0.37: max relative error spline %.3e, chord %.3e (ratio %.1f); mean "
        "spline %.3e, chord %.3e (ratio %.1f)\n",
        n, e.spline, e.chord, e.chord / e.spline, e.splineMean, e.chordMean, e.chordMean / e.splineMean);
    EXPECT_LT(e.spline, previous);
    previous = e.spline;
    if (n >= 64) {
      EXPECT_GE(e.chordMean / e.splineMean, 10.0) << "n " << n;
    }
  }
}

// ---- Subdivision ------------------------------------------------------------------------------------------

TEST(CurveSpline, RepeatedSplitsStayOnThePiece) {
  const int n = 16;
  const double radius = 2.5;
  const Point2 centre = {1.0, -0.5};
  const CurveSpline spline(circle(n, radius, centre, 0.0));
  for (std::size_t i = 0; i < spline.segmentCount(); ++i) {
    const Point2 m = spline.midpoint(i);
    const Point2 viaParameter = spline.pointOn(i, spline.splitParameter(i, 0.0, 1.0));
    EXPECT_EQ(m.x, viaParameter.x);
    EXPECT_EQ(m.y, viaParameter.y);

    const std::vector<double> t = repeatedSplits(spline, i, 5);
    ASSERT_EQ(t.size(), 33u);
    for (std::size_t k = 0; k + 1 < t.size(); ++k) {
      ASSERT_LT(t[k], t[k + 1]);
      const Point2 a = spline.pointOn(i, t[k]), b = spline.pointOn(i, t[k + 1]);
      if (k % 2 == 0) {  // t[k + 1] split [t[k], t[k + 2]] into two equal chords
        const Point2 c = spline.pointOn(i, t[k + 2]);
        EXPECT_NEAR(distance(a, b), distance(b, c), 1e-9 * distance(a, c));
        const Point2 s = spline.pointOnSubsegment(i, t[k], t[k + 2]);
        EXPECT_EQ(s.x, b.x);
        EXPECT_EQ(s.y, b.y);
      }
      // Every split point is on the (accurate) cubic, so it stays close to the circle: far closer than the
      // chords of the 16-gon (relative error 1.9e-2).
      EXPECT_LT(std::abs(distance(b, centre) - radius) / radius, 1e-3);
    }
    // The 32 sub-pieces have about equal chords, so they are about equal in arc length.
    const double first = distance(spline.pointOn(i, t[0]), spline.pointOn(i, t[1]));
    const double last = distance(spline.pointOn(i, t[31]), spline.pointOn(i, t[32]));
    EXPECT_NEAR(first, last, 0.05 * first);
  }
}

// ---- A real airfoil ---------------------------------------------------------------------------------------

class AirfoilSpline : public ::testing::Test {
 protected:
  void SetUp() override {
    points_ = readAirfoil(test::testDataPath("nlr7301/NLR7301-main.dat"));
    ASSERT_GE(points_.size(), 200u);
  }
  std::vector<Point2> points_;
};

TEST_F(AirfoilSpline, MidpointsStayInTheirPiecesBoundingBoxes) {
  const CurveSpline spline(points_);
  const std::size_t n = points_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 a = points_[i], b = points_[(i + 1) % n];
    const Point2 m = spline.midpoint(i);
    EXPECT_TRUE(inBox(m, a, b)) << "piece " << i;
    EXPECT_NEAR(distance(m, a), distance(m, b), 1e-9 * distance(a, b)) << "piece " << i;
    for (double t = 1.0 / 64; t < 1.0; t += 1.0 / 64) EXPECT_TRUE(inBox(spline.pointOn(i, t), a, b)) << i;
  }
}

TEST_F(AirfoilSpline, PiecesAreStrictlyMonotone) { expectStrictlyMonotonePieces(CurveSpline(points_)); }

// dP/ds from both sides of every data point, by second-order one-sided differences in t scaled by the
// pieces' chord lengths.
TEST_F(AirfoilSpline, IsC1AtTheDataPoints) {
  const CurveSpline spline(points_);
  const std::size_t n = points_.size();
  const double e = 1e-4;
  double largestJump = 0.0;
  std::vector<double> kinks;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n, next = (i + 1) % n;
    const double hPrev = distance(points_[prev], points_[i]), hNext = distance(points_[i], points_[next]);
    const Point2 f0 = spline.pointOn(i, 0.0), f1 = spline.pointOn(i, e), f2 = spline.pointOn(i, 2 * e);
    const Point2 b0 = spline.pointOn(prev, 1.0), b1 = spline.pointOn(prev, 1 - e),
                 b2 = spline.pointOn(prev, 1 - 2 * e);
    const Point2 after = {(-3 * f0.x + 4 * f1.x - f2.x) / (2 * e * hNext),
                          (-3 * f0.y + 4 * f1.y - f2.y) / (2 * e * hNext)};
    const Point2 before = {(3 * b0.x - 4 * b1.x + b2.x) / (2 * e * hPrev),
                           (3 * b0.y - 4 * b1.y + b2.y) / (2 * e * hPrev)};
    const double jump = distance(after, before);
    EXPECT_LE(jump, 1e-6) << "point " << i;
    largestJump = std::max(largestJump, jump);
    // For scale: how much the polygon's own direction turns there.
    const Point2 u = {(points_[next].x - points_[i].x) / hNext, (points_[next].y - points_[i].y) / hNext};
    const Point2 v = {(points_[i].x - points_[prev].x) / hPrev, (points_[i].y - points_[prev].y) / hPrev};
    kinks.push_back(distance(u, v));
  }
  std::sort(kinks.begin(), kinks.end());
  std::printf(
      "airfoil: largest slope jump %.2e (the polygon's direction jumps by %.2e at the median point, "
      "%.2e at the least)\n",
      largestJump, kinks[kinks.size() / 2], kinks.front());
}

// Segments ab and cd share a point (exact predicates).
bool segmentsMeet(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int o1 = orient2d(a, b, c), o2 = orient2d(a, b, d), o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  auto onSegment = [](const Point2& p, const Point2& q, const Point2& r) { return inBox(r, p, q); };
  return (o1 == 0 && onSegment(a, b, c)) || (o2 == 0 && onSegment(a, b, d)) ||
         (o3 == 0 && onSegment(c, d, a)) || (o4 == 0 && onSegment(c, d, b));
}

TEST_F(AirfoilSpline, DoesNotIntersectItselfAroundTheTrailingEdge) {
  const CurveSpline spline(points_);
  const std::size_t n = points_.size();

  // The data run from the trailing edge over the upper surface to the leading edge and back underneath:
  // counter-clockwise, so the inside is on the left.
  double area = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    area += points_[i].x * points_[(i + 1) % n].y - points_[(i + 1) % n].x * points_[i].y;
  ASSERT_GT(area, 0.0);

  // The sharp trailing edge is point 0: the last piece arrives along the lower surface, the first leaves
  // along the upper one. Each midpoint must lie on the inner side of the other piece's chord (upper above
  // lower), and the corner must turn left, as the polygon's does.
  const Point2 te = points_[0], upper = points_[1], lower = points_[n - 1];
  for (const Point2& p : points_) ASSERT_LE(p.x, te.x);
  const Point2 firstMid = spline.midpoint(0), lastMid = spline.midpoint(n - 1);
  EXPECT_GT(orient2d(lower, te, firstMid), 0);
  EXPECT_GT(orient2d(te, upper, lastMid), 0);
  EXPECT_GT(orient2d(lastMid, te, firstMid), 0);
  EXPECT_GT(firstMid.y, lastMid.y);

  // Over the x range both trailing-edge pieces cover, the upper one stays above the lower one (each is
  // monotone in x, so each is a graph y(x); its y at a given x is found by bisection on t).
  auto yAt = [&](std::size_t piece, double x) {
    double lo = 0.0, hi = 1.0;
    const bool increasing = spline.pointOn(piece, 1.0).x > spline.pointOn(piece, 0.0).x;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      if ((spline.pointOn(piece, mid).x < x) == increasing)
        lo = mid;
      else
        hi = mid;
    }
    return spline.pointOn(piece, 0.5 * (lo + hi)).y;
  };
  const double xFrom = std::max(upper.x, lower.x), xTo = te.x;
  for (int k = 1; k < 100; ++k) {
    const double x = xFrom + (xTo - xFrom) * k / 100.0;
    EXPECT_GT(yAt(0, x), yAt(n - 1, x)) << "x " << x;
  }

  // And nowhere else either: the spline, sampled 16 times per piece, is a simple polygon.
  std::vector<Point2> dense;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 16; ++k) dense.push_back(spline.pointOn(i, k / 16.0));
  const std::size_t m = dense.size();
  int crossings = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const Point2 a = dense[i], b = dense[(i + 1) % m];
    for (std::size_t j = i + 2; j < m; ++j) {
      if (i == 0 && j == m - 1) continue;  // adjacent across the wrap
      const Point2 c = dense[j], d = dense[(j + 1) % m];
      if (std::max(a.x, b.x) < std::min(c.x, d.x) || std::max(c.x, d.x) < std::min(a.x, b.x) ||
          std::max(a.y, b.y) < std::min(c.y, d.y) || std::max(c.y, d.y) < std::min(a.y, b.y))
        continue;
      if (segmentsMeet(a, b, c, d)) ++crossings;
    }
  }
  EXPECT_EQ(crossings, 0);
}

}  // namespace
}  // namespace harley
