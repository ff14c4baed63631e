// Boundary-curve validation: valid domains (squares, an airfoil in a circle, the NLR 7301 two-element
// aerofoil), every error with its message and file line, exactness at touching distance, the n log n growth
// of the sweep's work on 10^5-point curves (including layouts that defeat grids), and a randomised comparison
// with a brute-force O(n^2) exact oracle on small integer-grid curves full of degeneracies.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>

#include "domain/CurveValidation.h"
#include "geometry/Predicates.h"
#include "io/PointFile.h"
#include "support/TestData.h"
#include "util/Errors.h"

namespace harley {
namespace {

using Curve = std::vector<Point2>;
constexpr double kPi = std::numbers::pi;

/// A PointInput laid out as the writer would print it: line 1 the curve count, then each curve's count line
/// and one line per point.
PointInput makeInput(const std::vector<Curve>& curves, const std::string& name = "test.input") {
  PointInput input;
  input.fileName = name;
  std::size_t line = 1;
  for (const Curve& c : curves) {
    ++line;
    InputCurve& in = input.curves.emplace_back();
    for (const Point2& p : c) {
      in.points.push_back(p);
      in.lines.push_back(++line);
    }
  }
  return input;
}

/// File line of point `point` (1-based) of curve `curve` (1-based) in makeInput's layout.
std::size_t lineOf(const std::vector<Curve>& curves, std::size_t curve, std::size_t point) {
  std::size_t line = 1;
  for (std::size_t c = 0; c + 1 < curve; ++c) line += 1 + curves[c].size();
  return line + 1 + point;
}

struct Failure {
  std::string what;
  std::string file;
  std::size_t line;
};

std::optional<Failure> failureOf(const PointInput& input) {
  try {
    validateCurves(input);
  } catch (const InputError& e) {
    return Failure{e.what(), e.file(), e.line()};
  }
  return std::nullopt;
}

/// Expects validation to fail with exactly `message` at `line`.
void expectFailure(const std::vector<Curve>& curves, std::size_t line, const std::string& message) {
  const std::optional<Failure> f = failureOf(makeInput(curves));
  ASSERT_TRUE(f.has_value()) << "expected: " << message;
  EXPECT_EQ(f->file, "test.input");
  EXPECT_EQ(f->line, line) << f->what;
  EXPECT_EQ(f->what, "test.input:" + std::to_string(line) + ": " + message);
}

Curve square(double x0, double y0, double x1, double y1, bool ccw = true) {
  Curve c{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  if (!ccw) std::reverse(c.begin(), c.end());
  return c;
}

Curve circle(std::size_t n, double r, double cx = 0.0, double cy = 0.0, bool ccw = true) {
  Curve c;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2.0 * kPi * double(i) / double(n) * (ccw ? 1.0 : -1.0);
    c.push_back({cx + r * std::cos(t), cy + r * std::sin(t)});
  }
  return c;
}

/// A NACA 00xx section (closed trailing edge) with about 2m points, counter-clockwise: trailing edge, upper
/// surface to the leading edge, lower surface back.
Curve naca(std::size_t m, double thickness, double dx = 0.0, double dy = 0.0) {
  auto yt = [&](double x) {
    return 5.0 * thickness *
           (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
            0.1036 * x * x * x * x);
  };
  Curve c;
  for (std::size_t i = 0; i <= m; ++i) {
    const double x = 0.5 * (1.0 + std::cos(kPi * double(i) / double(m)));
    c.push_back({dx + x, dy + (i == 0 || i == m ? 0.0 : yt(x))});
  }
  for (std::size_t i = 1; i < m; ++i) {
    const double x = 0.5 * (1.0 - std::cos(kPi * double(i) / double(m)));
    c.push_back({dx + x, dy - yt(x)});
  }
  return c;
}

/// Shoelace in long double, for comparison (exact for small integer coordinates).
long double shoelace(const Curve& c) {
  long double s = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Point2& p = c[i];
    const Point2& q = c[(i + 1) % c.size()];
    s += (long double)p.x * q.y - (long double)q.x * p.y;
  }
  return s / 2;
}

// ---------------------------------------------------------------------------------------------------------
// Valid domains

TEST(CurveValidation, SquareWithTwoInnerSquares) {
  const std::vector<Curve> curves{square(1, 1, 3, 3, false), square(5, 5, 8, 8, true), square(0, 0, 10, 10)};
  const std::vector<CurveSummary> s = validateCurves(makeInput(curves));
  ASSERT_EQ(s.size(), 3u);
  EXPECT_FALSE(s[0].counterClockwise);
  EXPECT_TRUE(s[1].counterClockwise);
  EXPECT_TRUE(s[2].counterClockwise);
  EXPECT_EQ(s[0].area, 4.0);
  EXPECT_EQ(s[1].area, 9.0);
  EXPECT_EQ(s[2].area, 100.0);
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(s[c].points, curves[c]);
    EXPECT_EQ(s[c].mergedDuplicates, 0u);
    ASSERT_EQ(s[c].lines.size(), 4u);
    EXPECT_EQ(s[c].lines[0], lineOf(curves, c + 1, 1));
  }
}

TEST(CurveValidation, AirfoilInsideCircle) {
  const Curve airfoil = naca(100, 0.12);
  const Curve outer = circle(1000, 10.0, 0.5, 0.0, false);
  const std::vector<CurveSummary> s = validateCurves(makeInput({airfoil, outer}));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_TRUE(s[0].counterClockwise);
  EXPECT_FALSE(s[1].counterClockwise);
  // NACA 0012: area about 0.0822 chord^2.
  EXPECT_NEAR(s[0].area, 0.0822, 0.001);
  EXPECT_NEAR(s[1].area, 500.0 * 100.0 * std::sin(2.0 * kPi / 1000.0), 1e-9);
  EXPECT_EQ(s[0].points.size(), airfoil.size());
}

/// An aerofoil .dat file: a name line, then "x y" lines.
Curve readDat(const std::string& path) {
  std::istringstream in(test::readFile(path));
  std::string name;
  std::getline(in, name);
  Curve c;
  double x, y;
  while (in >> x >> y) c.push_back({x, y});
  return c;
}

std::string pointText(const std::vector<Curve>& curves) {
  std::ostringstream out;
  out.precision(17);
  out << curves.size() << "  ! curves\n";
  for (const Curve& c : curves) {
    out << c.size() << "\n";
    for (const Point2& p : c) out << p.x << " " << p.y << "\n";
  }
  return out.str();
}

TEST(CurveValidation, Nlr7301MainAndFlapInFarField) {
  const Curve main = readDat(test::testDataPath("nlr7301/NLR7301-main.dat"));
  const Curve flap = readDat(test::testDataPath("nlr7301/NLR7301-flap.dat"));
  ASSERT_GT(main.size(), 100u);
  ASSERT_GT(flap.size(), 100u);
  const Curve farField = circle(400, 20.0, 0.5, 0.0);
  // Through the reader, for real line numbers; it drops the repeated closing point of each .dat curve.
  const PointInput input = parsePointText(pointText({main, flap, farField}), "nlr7301.input");
  EXPECT_EQ(input.droppedClosingPoints, 2u);
  const std::vector<CurveSummary> s = validateCurves(input);
  ASSERT_EQ(s.size(), 3u);
  for (std::size_t c = 0; c < 3; ++c) {
    const long double a = shoelace(input.curves[c].points);
    EXPECT_EQ(s[c].counterClockwise, a > 0) << "curve " << c + 1;
    EXPECT_NEAR(s[c].area, std::abs(double(a)), 1e-12 * std::abs(double(a))) << "curve " << c + 1;
    EXPECT_EQ(s[c].points, input.curves[c].points);
    EXPECT_EQ(s[c].lines, input.curves[c].lines);
    EXPECT_EQ(s[c].mergedDuplicates, 0u);
  }
  // Main element about 0.09 chord^2 (thick supercritical section), flap about a tenth of it.
  EXPECT_GT(s[0].area, 0.05);
  EXPECT_LT(s[0].area, 0.15);
  EXPECT_GT(s[1].area, 0.002);
  EXPECT_LT(s[1].area, s[0].area / 3);
  EXPECT_TRUE(s[2].counterClockwise);
  std::cout << "NLR 7301: main " << s[0].points.size() << " points, area " << s[0].area
            << (s[0].counterClockwise ? " ccw" : " cw") << "; flap " << s[1].points.size() << " points, area "
            << s[1].area << (s[1].counterClockwise ? " ccw" : " cw") << "\n";
}

TEST(CurveValidation, ConsecutiveDuplicatesAreMergedAndCounted) {
  const Curve outer{{0, 0}, {0, 0}, {10, 0}, {10, 10}, {10, 10}, {10, 10}, {0, 10}, {0, 0}};
  const std::vector<Curve> curves{square(2, 2, 4, 4), outer};
  const std::vector<CurveSummary> s = validateCurves(makeInput(curves));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].mergedDuplicates, 4u);  // one after point 1, two after point 4, the closing point 8
  EXPECT_EQ(s[1].points, square(0, 0, 10, 10));
  const std::vector<std::size_t> lines{lineOf(curves, 2, 1), lineOf(curves, 2, 3), lineOf(curves, 2, 4),
                                       lineOf(curves, 2, 7)};
  EXPECT_EQ(s[1].lines, lines);
  EXPECT_EQ(s[1].area, 100.0);
  // Point numbers in messages stay those of the file: the curve below repeats its points 1 and 2.
  const Curve eight{{0, 0}, {0, 0}, {2, 2}, {2, 2}, {2, 0}, {0, 2}};
  expectFailure(
      {eight}, lineOf({eight}, 1, 1),
      "curve 1 crosses itself: the segment from point 1 to point 3 meets the segment from point 5 to "
      "point 6");
}

TEST(CurveValidation, SingleCurveAndCollinearVerticesAreValid) {
  // Collinear consecutive vertices (a straight run split in pieces) are fine; so is a curve alone.
  const Curve c{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 3}, {0, 3}, {0, 2}, {0, 1}};
  const std::vector<CurveSummary> s = validateCurves(makeInput({c}));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].area, 9.0);
  EXPECT_TRUE(validateCurves(PointInput{}).empty());
}

// ---------------------------------------------------------------------------------------------------------
// Errors

TEST(CurveValidationErrors, FewerThanThreeDistinctPoints) {
  const std::vector<Curve> curves{{{1, 1}, {2, 1}, {2, 1}, {1, 1}}, square(0, 0, 10, 10)};
  expectFailure(curves, lineOf(curves, 1, 1),
                "curve 1 has only 2 distinct points; a boundary curve needs at least 3");
  const std::vector<Curve> one{square(0, 0, 10, 10), {{5, 5}, {5, 5}, {5, 5}}};
  expectFailure(one, lineOf(one, 2, 1),
                "curve 2 has only 1 distinct point; a boundary curve needs at least 3");
}

TEST(CurveValidationErrors, AllCollinear) {
  const std::vector<Curve> curves{square(1, 1, 2, 2), {{0, 0}, {1, 1}, {3, 3}, {2, 2}}};
  expectFailure(
      curves, lineOf(curves, 2, 1),
      "curve 2 has all its 4 points on one straight line (zero area); a boundary curve must enclose "
      "an area");
}

TEST(CurveValidationErrors, NonFiniteCoordinate) {
  const std::vector<Curve> curves{{{0, 0}, {1, 0}, {1, std::nan("")}}};
  expectFailure(curves, lineOf(curves, 1, 3), "point 3 of curve 1 has a NaN or infinite coordinate");
}

TEST(CurveValidationErrors, FigureEight) {
  const std::vector<Curve> bowTie{{{1, 1}, {3, 3}, {3, 1}, {1, 3}}, square(0, 0, 10, 10)};
  expectFailure(
      bowTie, lineOf(bowTie, 1, 1),
      "curve 1 crosses itself: the segment from point 1 to point 2 meets the segment from point 3 to "
      "point 4");
  // A 40-gon with points 14 and 15 swapped: the chords 13-15 and 14-16 cross.
  Curve c = circle(40, 3.0, 5.0, 5.0);
  std::swap(c[13], c[14]);
  const std::vector<Curve> curves{square(0.5, 0.5, 1, 1), c, square(0, 0, 10, 10)};
  expectFailure(
      curves, lineOf(curves, 2, 13),
      "curve 2 crosses itself: the segment from point 13 to point 14 meets the segment from point 15 "
      "to point 16");
}

TEST(CurveValidationErrors, VertexTouchingItsOwnSegment) {
  // Point 4 lies on the segment from point 1 to point 2: two lobes pinched together.
  const std::vector<Curve> curves{{{0, 0}, {4, 0}, {4, 2}, {2, 0}, {1, 2}, {0, 4}}};
  expectFailure(
      curves, lineOf(curves, 1, 1),
      "curve 1 touches itself at point 4: the segment from point 1 to point 2 meets the segment from "
      "point 4 to point 5");
}

TEST(CurveValidationErrors, RepeatedNonConsecutivePoint) {
  // (2, 2) is point 2 and point 5: two triangles joined at a vertex.
  const std::vector<Curve> curves{{{0, 0}, {2, 2}, {4, 0}, {4, 4}, {2, 2}, {0, 4}}};
  expectFailure(curves, lineOf(curves, 1, 2),
                "curve 1 touches itself at point 2, repeated as point 5: the segment from point 2 to point 3 "
                "meets the segment from point 5 to point 6");
}

TEST(CurveValidationErrors, DoublingBack) {
  // A spike: from point 3 the curve runs back along the segment it came by.
  const std::vector<Curve> curves{{{0, 0}, {4, 0}, {4, 4}, {4, 2}, {0, 4}}};
  expectFailure(
      curves, lineOf(curves, 1, 3),
      "curve 1 doubles back on itself at point 3: the segment from point 2 to point 3 runs along the "
      "segment from point 3 to point 4");
}

TEST(CurveValidationErrors, TwoInnerCurvesCrossing) {
  const std::vector<Curve> curves{square(1, 1, 4, 4), square(3.5, 2, 6, 3), square(0, 0, 10, 10)};
  expectFailure(
      curves, lineOf(curves, 1, 2),
      "curve 1 crosses curve 2: the segment from point 2 to point 3 of curve 1 meets the segment from "
      "point 1 to point 2 of curve 2");
}

TEST(CurveValidationErrors, TwoCurvesTouchingAtAVertex) {
  const std::vector<Curve> curves{square(1, 1, 3, 3), square(3, 3, 5, 5), square(0, 0, 10, 10)};
  expectFailure(curves, lineOf(curves, 1, 3),
                "curve 1 touches curve 2 at point 3 of curve 1 (point 1 of curve 2)");
  // A vertex of an inner curve on a segment of the outer one.
  const std::vector<Curve> onOuter{{{5, 0}, {6, 1}, {4, 1}}, square(0, 0, 10, 10)};
  expectFailure(
      onOuter, lineOf(onOuter, 1, 1),
      "curve 1 touches curve 2 at point 1 of curve 1 (on the segment from point 1 to point 2 of curve "
      "2)");
  // A vertex of the outer curve on a segment of an inner one: the line is the inner segment's first point.
  const std::vector<Curve> outerOnInner{{{1, 1}, {3, 1}, {3, 3}, {1, 3}},
                                        {{0, 0}, {10, 0}, {10, 10}, {2, 10}, {2, 3}, {0, 10}}};
  expectFailure(
      outerOnInner, lineOf(outerOnInner, 1, 3),
      "curve 1 touches curve 2 at point 5 of curve 2 (on the segment from point 3 to point 4 of curve "
      "1)");
}

TEST(CurveValidationErrors, InnerSharingASegmentWithTheOuter) {
  // Partly along an outer segment (collinear overlap without shared vertices).
  const std::vector<Curve> along{square(2, 0, 5, 3), square(0, 0, 10, 10)};
  expectFailure(
      along, lineOf(along, 1, 1),
      "curve 1 overlaps curve 2: the segment from point 1 to point 2 of curve 1 runs along the segment "
      "from point 1 to point 2 of curve 2");
  // Exactly an outer segment (both ends shared).
  const std::vector<Curve> shared{square(3, 0, 6, 3), {{0, 0}, {3, 0}, {6, 0}, {10, 0}, {10, 10}, {0, 10}}};
  expectFailure(
      shared, lineOf(shared, 1, 1),
      "curve 1 overlaps curve 2: the segment from point 1 to point 2 of curve 1 runs along the segment "
      "from point 2 to point 3 of curve 2");
}

TEST(CurveValidationErrors, InnerCurveOutsideTheOuter) {
  const std::vector<Curve> curves{square(1, 1, 2, 2), square(20, 20, 22, 22), square(0, 0, 10, 10)};
  expectFailure(curves, lineOf(curves, 2, 1),
                "curve 2 (line " + std::to_string(lineOf(curves, 2, 1)) +
                    ") is not inside the outer boundary (curve 3)");
  // An "inner" curve around the outer one.
  const std::vector<Curve> around{square(-5, -5, 15, 15), square(0, 0, 10, 10)};
  expectFailure(around, lineOf(around, 1, 1), "curve 1 (line 3) is not inside the outer boundary (curve 2)");
}

TEST(CurveValidationErrors, InnerCurveInsideAnotherInner) {
  const std::vector<Curve> curves{square(1, 1, 9, 9), circle(50, 1.0, 5, 5), square(0, 0, 10, 10)};
  const std::size_t l1 = lineOf(curves, 1, 1), l2 = lineOf(curves, 2, 1);
  expectFailure(curves, l2,
                "curve 2 (line " + std::to_string(l2) + ") lies inside curve 1 (line " + std::to_string(l1) +
                    "); an inner curve inside another inner curve (nested bodies) is not a valid domain");
  // The same with the nested one first in the file, and a clockwise container.
  const std::vector<Curve> first{circle(50, 1.0, 5, 5), square(1, 1, 9, 9, false), square(0, 0, 10, 10)};
  expectFailure(first, lineOf(first, 1, 1),
                "curve 1 (line 3) lies inside curve 2 (line " + std::to_string(lineOf(first, 2, 1)) +
                    "); an inner curve inside another inner curve (nested bodies) is not a valid domain");
}

TEST(CurveValidationErrors, LinesComeFromTheFile) {
  // Comments and blank lines shift the lines; the error names the line the point is on.
  const std::string text =
      "2 ! two curves\n"
      "4\n"
      "1 1\n"
      "3 3 ! crosses\n"
      "\n"
      "3 1\n"
      "1 3\n"
      "! the outer boundary\n"
      "4\n"
      "0 0\n10 0\n10 10\n0 10\n";
  try {
    validateCurves(parsePointText(text, "bowtie.input"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3u);
    EXPECT_STREQ(
        e.what(),
        "bowtie.input:3: curve 1 crosses itself: the segment from point 1 to point 2 meets the segment "
        "from point 3 to point 4");
  }
}

// ---------------------------------------------------------------------------------------------------------
// Exactness

/// Inner curve 1: a triangle below the segment from (0.875, 0.625) to (0.125, 0.375) (its points 3 and 1),
/// whose exact midpoint is (0.5, 0.5). Inner curve 2: a triangle above it with its lowest vertex at `tip`.
std::vector<Curve> nearlyTouching(Point2 tip) {
  return {
      {{0.125, 0.375}, {0.875, 0.125}, {0.875, 0.625}}, {tip, {0.6, 0.9}, {0.4, 0.9}}, square(-1, -1, 2, 2)};
}

TEST(CurveValidationExact, NearTouchingIsValidExactTouchingIsNot) {
  const Point2 mid{0.5, 0.5};
  ASSERT_EQ(orient2d({0.875, 0.625}, {0.125, 0.375}, mid), 0);
  EXPECT_NO_THROW(validateCurves(makeInput(nearlyTouching({0.5, 0.5 + 1e-15}))));
  EXPECT_NO_THROW(validateCurves(makeInput(nearlyTouching({0.5, std::nextafter(0.5, 1.0)}))));  // 1 ulp
  const std::vector<Curve> touching = nearlyTouching(mid);
  expectFailure(
      touching, lineOf(touching, 1, 3),
      "curve 1 touches curve 2 at point 1 of curve 2 (on the segment from point 3 to point 1 of curve "
      "1)");
  // 1e-15 on the wrong side: the tip pokes into the first triangle.
  const std::vector<Curve> poking = nearlyTouching({0.5, 0.5 - 1e-15});
  expectFailure(
      poking, lineOf(poking, 1, 3),
      "curve 1 crosses curve 2: the segment from point 3 to point 1 of curve 1 meets the segment from "
      "point 3 to point 1 of curve 2");
}

TEST(CurveValidationExact, SlantedEdgesAtRoundingDistance) {
  // Segments with inexact decimal ends: a point one step off the line (per orient2d) is valid, whichever
  // side.
  const Point2 a{0.1, 0.2}, b{0.7, 0.4};
  Point2 m{0.4, 0.3};
  // Step m up until it is strictly above the line a->b (left of it), then build the curves around it.
  while (orient2d(a, b, m) <= 0) m.y = std::nextafter(m.y, 1.0);
  const Curve lower{a, {0.7, 0.0}, b};             // below the line; its segment 3 -> 1 is b -> a
  const Curve upper{m, {0.45, 0.9}, {0.35, 0.9}};  // above, tip at m
  EXPECT_NO_THROW(validateCurves(makeInput({lower, upper, square(-1, -1, 2, 2)})));
  std::cout << "tip " << (m.y - 0.3) << " above the nominal midpoint\n";
}

// ---------------------------------------------------------------------------------------------------------
// Growth: the sweep's work (orient2d evaluations, counted by validateCurves) on 10^5-point curves, including
// layouts that defeat grids, against the same layout 16 times smaller. O(n log n) work per n log2 n stays
// flat from n to 16 n; O(n^2) work would grow about 12 times on these sizes. Counting, not timing: the
// answer does not depend on the machine or its load.

/// validateCurves' orient2d evaluations per n log2 n for `curves` (n: all their points).
double workPerNLogN(const std::vector<Curve>& curves) {
  std::size_t n = 0;
  for (const Curve& c : curves) n += c.size();
  std::size_t work = 0;
  validateCurves(makeInput(curves), &work);
  return double(work) / (double(n) * std::log2(double(n)));
}

/// `layout(16)` and `layout(1)` make the same valid domain with 16 times more or fewer points. Expects the
/// work per n log2 n of the large one within 25% of the small one's, and under 8 (at most about 4 today).
/// Records both as properties `name`_small and `name`_large.
void expectNLogNGrowth(const std::string& name,
                       const std::function<std::vector<Curve>(std::size_t)>& layout) {
  const double small = workPerNLogN(layout(1));
  const double large = workPerNLogN(layout(16));
  ::testing::Test::RecordProperty(name + "_small", std::to_string(small));
  ::testing::Test::RecordProperty(name + "_large", std::to_string(large));
  EXPECT_LT(large, 1.25 * small) << name << ": orient2d evaluations per n log2 n: " << small << " at n, "
                                 << large << " at 16 n";
  EXPECT_LT(large, 8.0) << name << ": orient2d evaluations per n log2 n";
}

/// A circle of 6250 * scale points round ten circles of 625 * scale points (every other one clockwise).
std::vector<Curve> circleWithTenInnerCurves(std::size_t scale) {
  std::vector<Curve> curves;
  for (int k = 0; k < 10; ++k) {
    const double t = 2.0 * kPi * k / 10.0;
    curves.push_back(circle(625 * scale, 5.0, 50.0 * std::cos(t), 50.0 * std::sin(t), k % 2 == 0));
  }
  curves.push_back(circle(6250 * scale, 100.0));
  return curves;
}

/// A fine airfoil of about 6250 * scale points far inside a coarse far field: the layout that crowds a
/// bounding-box grid into one cell.
std::vector<Curve> crowdedAirfoil(std::size_t scale) {
  return {naca(3125 * scale, 0.12), circle(200, 1000.0)};
}

/// A band 0.5 wide wound 50 times, 6250 * scale points: out along r = 1 + t / 2pi, back along
/// r = 1.5 + t / 2pi.
Curve spiralBand(std::size_t scale) {
  const std::size_t half = 3125 * scale;
  const double turns = 50.0;
  Curve c;
  for (std::size_t i = 0; i < half; ++i) {
    const double t = 2.0 * kPi * turns * double(i) / double(half - 1);
    const double r = 1.0 + t / (2.0 * kPi);
    c.push_back({r * std::cos(t), r * std::sin(t)});
  }
  for (std::size_t i = half; i-- > 0;) {
    const double t = 2.0 * kPi * turns * double(i) / double(half - 1);
    const double r = 1.5 + t / (2.0 * kPi);
    c.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return c;
}

/// 3125 * scale long, nearly vertical teeth 0.001 apart, closed below: every segment's bounding box spans
/// the height, the layout no grid cell size can separate, and the sweep status holds thousands of segments.
Curve accordion(std::size_t scale) {
  Curve c;
  const std::size_t teeth = 3125 * scale;
  for (std::size_t k = 0; k < teeth; ++k) {
    c.push_back({1e-3 * double(k), 0.0});
    c.push_back({1e-3 * (double(k) + 0.5), 1000.0});
  }
  c.push_back({1e-3 * double(teeth), 0.0});
  c.push_back({1e-3 * double(teeth), -1.0});
  c.push_back({0.0, -1.0});
  return c;
}

TEST(CurveValidationGrowth, LargeCircleWithTenInnerCurves) {
  const std::vector<CurveSummary> s = validateCurves(makeInput(circleWithTenInnerCurves(16)));
  ASSERT_EQ(s.size(), 11u);
  EXPECT_NEAR(s[10].area, kPi * 1e4, 1e-3);
  expectNLogNGrowth("circles", circleWithTenInnerCurves);
}

TEST(CurveValidationGrowth, FineAirfoilInACoarseFarField) {
  EXPECT_EQ(validateCurves(makeInput(crowdedAirfoil(16))).size(), 2u);
  expectNLogNGrowth("airfoil", crowdedAirfoil);
}

TEST(CurveValidationGrowth, LongThinSpiral) {
  const Curve c = spiralBand(16);
  const std::vector<CurveSummary> s = validateCurves(makeInput({c}));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].area, double(std::abs(shoelace(c))), 1e-6 * s[0].area);
  expectNLogNGrowth("spiral", [](std::size_t scale) { return std::vector<Curve>{spiralBand(scale)}; });
  // Now pinch it: one point of the return pass pushed out across the outgoing pass one turn further out.
  const std::size_t half = c.size() / 2;
  const double turns = 50.0;
  Curve bad = c;
  const std::size_t i = half + half / 2;
  const double t = 2.0 * kPi * turns * double(2 * half - 1 - i) / double(half - 1);
  const double r = 2.1 + t / (2.0 * kPi);
  bad[i] = {r * std::cos(t), r * std::sin(t)};
  const std::optional<Failure> f = failureOf(makeInput({bad}));
  ASSERT_TRUE(f.has_value());
  EXPECT_NE(f->what.find("curve 1 crosses itself"), std::string::npos) << f->what;
}

/// `c` mirrored in the line y = x.
Curve transposed(Curve c) {
  for (Point2& p : c) std::swap(p.x, p.y);
  return c;
}

TEST(CurveValidationGrowth, AccordionOfLongParallelSegments) {
  EXPECT_EQ(validateCurves(makeInput({accordion(16)})).size(), 1u);
  expectNLogNGrowth("standing", [](std::size_t scale) { return std::vector<Curve>{accordion(scale)}; });
  // Lying down, the teeth run along the sweep: the sweep line crosses all of them at once, so the status
  // holds every segment, and any step linear in the status would make the work quadratic.
  EXPECT_EQ(validateCurves(makeInput({transposed(accordion(16))})).size(), 1u);
  expectNLogNGrowth("lying",
                    [](std::size_t scale) { return std::vector<Curve>{transposed(accordion(scale))}; });
}

// ---------------------------------------------------------------------------------------------------------
// Randomised comparison with a brute-force exact oracle

bool lexLess(const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

bool onSegment(const Point2& p, const Point2& a, const Point2& b) {
  if (orient2d(a, b, p) != 0) return false;
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

bool segmentsMeet(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int d1 = orient2d(a, b, c), d2 = orient2d(a, b, d), d3 = orient2d(c, d, a), d4 = orient2d(c, d, b);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return onSegment(c, a, b) || onSegment(d, a, b) || onSegment(a, c, d) || onSegment(b, c, d);
}

enum class Verdict { kValid, kShape, kMeet, kOutside, kNested };

Verdict verdictOf(const std::string& message) {
  auto has = [&](const char* s) { return message.find(s) != std::string::npos; };
  if (has("distinct point") || has("straight line")) return Verdict::kShape;
  if (has("not inside the outer")) return Verdict::kOutside;
  if (has("lies inside")) return Verdict::kNested;
  if (has("crosses") || has("touches") || has("overlaps") || has("doubles back")) return Verdict::kMeet;
  return Verdict::kValid;
}

/// The O(n^2) reference, checking in the documented order: every curve's shape, then all meetings, then
/// every inner curve inside the outer one, then no inner curve inside another.
Verdict bruteForce(const std::vector<Curve>& raw, std::vector<Curve>& cleaned) {
  cleaned.clear();
  for (const Curve& r : raw) {
    Curve c;
    for (const Point2& p : r)
      if (c.empty() || !(c.back() == p)) c.push_back(p);
    while (c.size() > 1 && c.back() == c.front()) c.pop_back();
    if (c.size() < 3) return Verdict::kShape;
    bool collinear = true;
    for (std::size_t i = 2; i < c.size(); ++i) collinear = collinear && orient2d(c[0], c[1], c[i]) == 0;
    if (collinear) return Verdict::kShape;
    cleaned.push_back(c);
  }
  struct Seg {
    std::size_t curve, i, n;
    Point2 a, b;
  };
  std::vector<Seg> segs;
  for (std::size_t k = 0; k < cleaned.size(); ++k)
    for (std::size_t i = 0; i < cleaned[k].size(); ++i)
      segs.push_back({k, i, cleaned[k].size(), cleaned[k][i], cleaned[k][(i + 1) % cleaned[k].size()]});
  for (std::size_t x = 0; x < segs.size(); ++x)
    for (std::size_t y = x + 1; y < segs.size(); ++y) {
      const Seg& s = segs[x];
      const Seg& t = segs[y];
      const bool adjacent = s.curve == t.curve && ((s.i + 1) % s.n == t.i || (t.i + 1) % t.n == s.i);
      if (adjacent) {
        // Sharing their common end only: bad if collinear and overlapping.
        const Point2& common = (s.i + 1) % s.n == t.i ? s.b : s.a;
        const Point2& p = common == s.a ? s.b : s.a;
        const Point2& q = common == t.a ? t.b : t.a;
        if (orient2d(p, common, q) == 0 && lexLess(p, common) == lexLess(q, common)) return Verdict::kMeet;
        continue;
      }
      if (segmentsMeet(s.a, s.b, t.a, t.b)) return Verdict::kMeet;
    }
  const std::size_t outer = cleaned.size() - 1;
  for (std::size_t k = 0; k < outer; ++k)
    if (!pointInPolygon(cleaned[k][0], cleaned[outer])) return Verdict::kOutside;
  for (std::size_t k = 0; k < outer; ++k)
    for (std::size_t j = 0; j < outer; ++j)
      if (j != k && pointInPolygon(cleaned[k][0], cleaned[j])) return Verdict::kNested;
  return Verdict::kValid;
}

TEST(CurveValidationOracle, RandomSmallCurvesAgreeWithBruteForce) {
  std::mt19937_64 rng(20240611);
  std::size_t counts[5] = {};
  for (int trial = 0; trial < 40000; ++trial) {
    const int mode = trial % 5;
    std::vector<std::array<int, 4>> boxes;     // mode 4: the rectangles drawn so far
    const int grid = trial % 3 == 0 ? 4 : 12;  // small grids: many collinear, touching and repeated points
    std::uniform_int_distribution<int> coord(0, grid), curveCount(1, 5), size(2, 7);
    std::vector<Curve> curves;
    const int k = curveCount(rng);
    for (int c = 0; c < k; ++c) {
      Curve curve;
      const int n = size(rng);
      if (mode == 0) {
        // Star-shaped around a random centre inside a large square: often simple, so valid domains occur.
        const double cx = coord(rng), cy = coord(rng);
        const double r = 1.0 + double(coord(rng) % 4);
        std::vector<double> angles;
        for (int i = 0; i < n; ++i) angles.push_back(std::uniform_real_distribution<double>(0, 2 * kPi)(rng));
        std::sort(angles.begin(), angles.end());
        for (double a : angles)
          curve.push_back({std::round(cx + r * std::cos(a)), std::round(cy + r * std::sin(a))});
        if (c == k - 1) curve = square(-2.0 * grid, -2.0 * grid, 3.0 * grid, 3.0 * grid, rng() % 2 == 0);
      } else if (mode == 1) {
        for (int i = 0; i < n; ++i) curve.push_back({double(coord(rng)), double(coord(rng))});
      } else if (mode == 4) {
        // Chains of rectangles drawn inside the previous one (nested unless it is the outer), or anywhere.
        std::array<int, 4> b{coord(rng), coord(rng), 0, 0};
        b[2] = b[0] + 1 + coord(rng) % (grid - 1);
        b[3] = b[1] + 1 + coord(rng) % (grid - 1);
        if (!boxes.empty() && rng() % 3 != 0) {
          const std::array<int, 4>& p = boxes.back();
          if (p[2] - p[0] >= 3 && p[3] - p[1] >= 3)
            b = {p[0] + 1, p[1] + 1, p[2] - 1 - int(rng() % 2), p[3] - 1};
        }
        boxes.push_back(b);
        curve = square(b[0], b[1], b[2], b[3], rng() % 2 == 0);
        if (c == k - 1 && rng() % 2 == 0) curve = square(-1, -1, 2 * grid, 2 * grid);
        if (rng() % 4 == 0) curve.erase(curve.begin() + int(rng() % 4));
      } else {
        // Rectangles or triangles of all sizes, the outer one too: nested, disjoint, touching, outside.
        const int x0 = coord(rng), y0 = coord(rng);
        int x1 = x0 + 1 + coord(rng) % (grid - 1), y1 = y0 + 1 + coord(rng) % (grid - 1);
        curve = square(x0, y0, x1, y1, rng() % 2 == 0);
        if (c == k - 1 && mode == 2) curve = square(-1, -1, 2 * grid, 2 * grid, rng() % 2 == 0);
        if (mode == 3 && c != k - 1) curve.erase(curve.begin() + int(rng() % 4));
      }
      curves.push_back(curve);
    }
    std::vector<Curve> cleaned;
    const Verdict expected = bruteForce(curves, cleaned);
    const std::optional<Failure> f = failureOf(makeInput(curves));
    const Verdict got = f ? verdictOf(f->what) : Verdict::kValid;
    ASSERT_EQ(int(got), int(expected)) << "trial " << trial << ": " << (f ? f->what : "accepted") << "\n"
                                       << pointText(curves);
    ++counts[int(expected)];
    if (expected == Verdict::kValid) {
      const std::vector<CurveSummary> s = validateCurves(makeInput(curves));
      for (std::size_t c = 0; c < s.size(); ++c) {
        EXPECT_EQ(s[c].points, cleaned[c]);
        const long double area = shoelace(cleaned[c]);
        EXPECT_EQ(s[c].counterClockwise, area > 0);
        EXPECT_EQ(s[c].area, double(std::abs(area)));
      }
    }
  }
  std::cout << "random domains agreeing with the oracle: " << counts[0] << " valid, " << counts[1]
            << " bad shape, " << counts[2] << " meeting, " << counts[3] << " outside, " << counts[4]
            << " nested\n";
  for (int v = 0; v < 5; ++v) EXPECT_GT(counts[v], 200u) << "verdict " << v;
}

TEST(CurveValidationOracle, LargerStarPolygonsAgreeWithBruteForce) {
  // 2 to 4 star polygons of 10 to 60 vertices on a 1/8 grid (exact coordinates, many collinear triples),
  // inside a square that sometimes cuts them: bigger sweep statuses than the small cases.
  std::mt19937_64 rng(77);
  std::size_t counts[5] = {};
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<Curve> curves;
    const int k = 1 + int(rng() % 3);
    for (int c = 0; c < k; ++c) {
      const double cx = std::round(unit(rng) * 80) / 8, cy = std::round(unit(rng) * 80) / 8;
      const double r = 0.5 + 3.0 * unit(rng);
      const int n = 10 + int(rng() % 51);
      Curve curve;
      for (int i = 0; i < n; ++i) {
        const double a = 2 * kPi * (i + 0.5 * unit(rng)) / n;
        const double rr = r * (0.6 + 0.4 * unit(rng));
        curve.push_back(
            {std::round((cx + rr * std::cos(a)) * 8) / 8, std::round((cy + rr * std::sin(a)) * 8) / 8});
      }
      if (rng() % 2) std::reverse(curve.begin(), curve.end());
      curves.push_back(curve);
    }
    const double lo = -1.0 - (rng() % 4), hi = 11.0 + (rng() % 4);
    curves.push_back(square(lo, lo, hi, hi, rng() % 2 == 0));
    std::vector<Curve> cleaned;
    const Verdict expected = bruteForce(curves, cleaned);
    const std::optional<Failure> f = failureOf(makeInput(curves));
    const Verdict got = f ? verdictOf(f->what) : Verdict::kValid;
    ASSERT_EQ(int(got), int(expected)) << "trial " << trial << ": " << (f ? f->what : "accepted") << "\n"
                                       << pointText(curves);
    ++counts[int(expected)];
  }
  std::cout << "larger random domains agreeing with the oracle: " << counts[0] << " valid, " << counts[1]
            << " bad shape, " << counts[2] << " meeting, " << counts[3] << " outside, " << counts[4]
            << " nested\n";
  EXPECT_GT(counts[0], 100u);
  EXPECT_GT(counts[2], 100u);
}

}  // namespace
}  // namespace harley
