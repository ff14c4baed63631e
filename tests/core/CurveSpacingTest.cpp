// Per-curve spacing (size/CurveSpacing.h, --curve-spacing): corners kept, the new points on the input
// polygon, equal pieces of arc length between corners, about N points per radian of turning, and bad values
// refused with the option named. Checked by the test's own distances and counts.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/CurveCorners.h"
#include "size/CurveSpacing.h"
#include "support/Generators.h"
#include "support/TestData.h"
#include "util/Errors.h"

namespace harley {
namespace {

using Curve = std::vector<Point2>;

double toPolygon(const Point2& p, const Curve& c) {
  double best = INFINITY;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const Point2 a = c[k], b = c[(k + 1) % c.size()];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy));
  }
  return best;
}

CurveSpacing uniform(double h) {
  CurveSpacing s;
  s.curve = 1;
  s.spacing = h;
  return s;
}

CurveSpacing curvature(double n) {
  CurveSpacing s;
  s.curve = 1;
  s.kind = CurveSpacing::Kind::Curvature;
  s.pointsPerRadian = n;
  return s;
}

TEST(CurveSpacing, UniformOnASquareKeepsItsCornersAndCutsEachSideEqually) {
  const Curve square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const Curve out = resampleCurve(square, uniform(0.25));
  ASSERT_EQ(out.size(), 16u);
  for (std::size_t k = 0; k < out.size(); ++k) {
    const Point2 a = out[k], b = out[(k + 1) % out.size()];
    EXPECT_NEAR(std::hypot(b.x - a.x, b.y - a.y), 0.25, 1e-15) << k;
    EXPECT_LT(toPolygon(a, square), 1e-15);
  }
  for (const Point2& corner : square) EXPECT_NE(std::find(out.begin(), out.end(), corner), out.end());
}

TEST(CurveSpacing, UniformOnTheNlr7301PutsItsPointsOnTheAirfoilAndKeepsItsCorners) {
  const Curve main = test::readAirfoil("NLR7301-main.dat");
  const std::vector<bool> corner = findCorners(main);
  for (double h : {0.002, 0.01, 0.05}) {
    const Curve out = resampleCurve(main, uniform(h));
    double perimeter = 0;
    for (std::size_t k = 0; k < main.size(); ++k)
      perimeter +=
          std::hypot(main[(k + 1) % main.size()].x - main[k].x, main[(k + 1) % main.size()].y - main[k].y);
    EXPECT_NEAR(double(out.size()), perimeter / h, 2.0 + 0.02 * perimeter / h) << h;
    for (const Point2& p : out) ASSERT_LT(toPolygon(p, main), 1e-14) << h;
    for (std::size_t k = 0; k < main.size(); ++k)
      if (corner[k]) {
        EXPECT_NE(std::find(out.begin(), out.end(), main[k]), out.end()) << "corner " << k;
      }
    // Chords of equal arc length: none longer than h (a chord is at most its arc), most close to it.
    std::size_t close = 0;
    for (std::size_t k = 0; k < out.size(); ++k) {
      const double len =
          std::hypot(out[(k + 1) % out.size()].x - out[k].x, out[(k + 1) % out.size()].y - out[k].y);
      EXPECT_LE(len, 1.5 * h) << k;
      close += len > 0.9 * h;
    }
    EXPECT_GT(close, out.size() * 9 / 10) << h;
  }
}

TEST(CurveSpacing, ByCurvatureAboutNPointsPerRadian) {
  const Curve circle = test::circleCurve(0, 0, 1, 360);  // turns by 1 degree at every point
  for (double n : {2.0, 10.0, 100.0}) {
    const Curve out = resampleCurve(circle, curvature(n));
    // The whole circle is one run from its first point, which carries no turning of its own: 359 degrees.
    const std::size_t expected = static_cast<std::size_t>(std::ceil(n * 359 * std::numbers::pi / 180));
    EXPECT_EQ(out.size(), expected) << n;
    for (const Point2& p : out) ASSERT_LT(toPolygon(p, circle), 1e-14);
  }
  // A polygon turns only at its corners, which are kept: nothing is added on its straight sides.
  const Curve square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_EQ(resampleCurve(square, curvature(50)), square);
}

TEST(CurveSpacing, BadValuesNameTheOption) {
  const Curve square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  try {
    resampleCurve(square, uniform(0));
    ADD_FAILURE() << "no error";
  } catch (const ImpossibleRequest& e) {
    EXPECT_STREQ(e.what(), "--curve-spacing 1:0: the spacing must be a positive number");
  }
  try {
    resampleCurve(square, curvature(-3));
    ADD_FAILURE() << "no error";
  } catch (const ImpossibleRequest& e) {
    EXPECT_STREQ(e.what(),
                 "--curve-spacing 1:curvature:-3: the number of points per radian must be positive");
  }
}

TEST(CurveSpacing, AbsurdlyFineIsRefusedNotAllocated) {
  const Curve square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  try {
    resampleCurve(square, uniform(1e-300));
    ADD_FAILURE() << "no error";
  } catch (const ImpossibleRequest& e) {
    EXPECT_STREQ(e.what(), "--curve-spacing 1:1e-300: more than 10^7 points between two corners of curve 1");
  }
}

TEST(CurveSpacing, TooCoarseStillLeavesThreePoints) {
  const Curve circle = test::circleCurve(0, 0, 1, 50);
  const Curve out = resampleCurve(circle, uniform(100));
  EXPECT_EQ(out.size(), 3u);
}

}  // namespace
}  // namespace harley
