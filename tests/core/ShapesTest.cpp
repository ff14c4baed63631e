// The generated test shapes of tests/support/Shapes.h are what they claim: valid HARLEY domains (simple,
// non-crossing, holes inside the outer curve and not nested, checked by the project's exact validator),
// oriented outer counter-clockwise and inner clockwise, with no point merged, deterministic, and as sharp,
// thin or close as their description says.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "domain/CurveValidation.h"
#include "support/Generators.h"
#include "support/Shapes.h"

namespace harley {
namespace {

using test::Shape;

/// The interior angle at each corner of a counter-clockwise polygon, in degrees.
std::vector<double> cornerAngles(const std::vector<Point2>& c) {
  std::vector<double> angles;
  const std::size_t n = c.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 a = c[(i + n - 1) % n], b = c[i], d = c[(i + 1) % n];
    const double t1 = std::atan2(a.y - b.y, a.x - b.x), t2 = std::atan2(d.y - b.y, d.x - b.x);
    double t = t1 - t2;  // from the outgoing to the incoming edge, counter-clockwise
    while (t < 0) t += 2 * std::numbers::pi;
    while (t >= 2 * std::numbers::pi) t -= 2 * std::numbers::pi;
    angles.push_back(t * 180 / std::numbers::pi);
  }
  return angles;
}

void expectValidDomain(const Shape& s) {
  SCOPED_TRACE(s.name);
  ASSERT_FALSE(s.curves.empty());
  std::vector<CurveSummary> v;
  ASSERT_NO_THROW(v = validateCurves(test::toPointInput(s)));
  ASSERT_EQ(v.size(), s.curves.size());
  const std::vector<bool> ccw = test::orientations(s);
  for (std::size_t k = 0; k < v.size(); ++k) {
    EXPECT_EQ(v[k].points.size(), s.curves[k].size()) << "curve " << k + 1 << " had points merged";
    EXPECT_EQ(v[k].mergedDuplicates, 0u);
    const bool outer = k + 1 == v.size();
    EXPECT_EQ(v[k].counterClockwise, outer) << "curve " << k + 1;
    EXPECT_EQ(ccw[k], outer) << "curve " << k + 1;
  }
}

TEST(Shapes, SpikyPolygonsAreSimpleStarsWithManySharpCorners) {
  for (std::size_t n : {3u, 10u, 100u, 1000u, 10000u})
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const Shape s = test::spikyPolygon(n, seed);
      expectValidDomain(s);
      ASSERT_EQ(s.curves.size(), 1u);
      ASSERT_EQ(s.curves[0].size(), n);
      for (const Point2& p : s.curves[0]) {
        const double r = std::hypot(p.x, p.y);
        EXPECT_GE(r, 0.05 - 1e-12);
        EXPECT_LE(r, 1.0 + 1e-12);
      }
      if (n >= 1000) {
        std::size_t sharp = 0;
        for (double a : cornerAngles(s.curves[0])) sharp += a < 10.0;
        EXPECT_GT(sharp, n / 10) << n << " corners, " << sharp << " under 10 degrees";
      }
    }
  EXPECT_EQ(test::spikyPolygon(500, 7).curves, test::spikyPolygon(500, 7).curves);
  EXPECT_NE(test::spikyPolygon(500, 7).curves, test::spikyPolygon(500, 8).curves);
}

TEST(Shapes, SlitIsAThinCutIntoTheSquare) {
  for (double w : {1e-3, 1e-6}) {
    const Shape s = test::slitDomain(w);
    expectValidDomain(s);
    EXPECT_NEAR(test::signedArea(s.curves[0]), 1.0 - 0.5 * w, 1e-12);
  }
}

TEST(Shapes, NestedHolesAreSeparateHolesInsideTheSquare) {
  for (int rings = 1; rings <= 3; ++rings) {
    const Shape s = test::nestedHoles(rings);
    expectValidDomain(s);
    EXPECT_EQ(s.curves.size(), 4u + 3u * rings * (rings + 1));
  }
}

TEST(Shapes, CoastlinesAreSimpleAndJagged) {
  for (int levels : {0, 3, 6, 9})
    for (std::uint64_t seed : {1u, 2u}) {
      const Shape s = test::coastline(levels, seed);
      expectValidDomain(s);
      ASSERT_EQ(s.curves[0].size(), 6u << levels);
    }
  EXPECT_EQ(test::coastline(6, 5).curves, test::coastline(6, 5).curves);
}

TEST(Shapes, GlyphsArePolygonsWithTheirCounters) {
  const Shape a = test::glyph('A'), e = test::glyph('E'), o = test::glyph('O');
  for (const Shape* s : {&a, &e, &o}) expectValidDomain(*s);
  EXPECT_EQ(a.curves.size(), 2u);
  EXPECT_EQ(a.curves[0].size(), 3u);
  EXPECT_EQ(e.curves.size(), 1u);
  EXPECT_EQ(o.curves.size(), 2u);
  EXPECT_THROW(test::glyph('?'), std::invalid_argument);
}

}  // namespace
}  // namespace harley
