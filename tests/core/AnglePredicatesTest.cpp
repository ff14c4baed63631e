// The exact angle and length predicates and the MinMax decision (core/geometry/AnglePredicates.h), checked
// against the rational oracle of tests/support/MeshChecks (GMP: signed squared cosines, no side lengths) on
// random and near-degenerate inputs: points 5e-17 apart, ulp grids, 1e9 offsets, near-collinear and
// cocircular configurations, exact ties by symmetry, and coordinates far outside the filter's range.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "geometry/AnglePredicates.h"
#include "geometry/Predicates.h"
#include "support/MeshChecks.h"

namespace harley {
namespace {

using test::maxAngleKey;
using test::minMaxSwapImprovesExact;
using test::signedSquaredCosine;

int sgn3(const mpq_class& x) { return sgn(x) > 0 ? 1 : sgn(x) < 0 ? -1 : 0; }

// The oracles. A larger signed squared cosine is a smaller angle, a larger key a smaller maximum angle.
int angleOracle(const Point2& p1, const Point2& q1, const Point2& r1, const Point2& p2, const Point2& q2,
                const Point2& r2) {
  return sgn3(signedSquaredCosine(p2, q2, r2) - signedSquaredCosine(p1, q1, r1));
}
int maxAngleOracle(const Point2& a0, const Point2& a1, const Point2& a2, const Point2& b0, const Point2& b1,
                   const Point2& b2) {
  return sgn3(maxAngleKey(b0, b1, b2) - maxAngleKey(a0, a1, a2));
}
int lengthOracle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const mpq_class abx = mpq_class(a.x) - mpq_class(b.x), aby = mpq_class(a.y) - mpq_class(b.y);
  const mpq_class cdx = mpq_class(c.x) - mpq_class(d.x), cdy = mpq_class(c.y) - mpq_class(d.y);
  return sgn3(abx * abx + aby * aby - cdx * cdx - cdy * cdy);
}

double ulps(double x, int steps) {
  const double to =
      steps >= 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  for (int i = 0; i < std::abs(steps); ++i) x = std::nextafter(x, to);
  return x;
}

// A source of point sets of one family; each call gives `count` points.
using Family = std::function<std::vector<Point2>(std::mt19937_64&, int count)>;

struct NamedFamily {
  const char* name;
  Family make;
};

std::vector<NamedFamily> families() {
  std::vector<NamedFamily> f;
  f.push_back({"uniform", [](std::mt19937_64& rng, int n) {
                 std::uniform_real_distribution<double> u(0.0, 1.0);
                 std::vector<Point2> p;
                 for (int k = 0; k < n; ++k) p.push_back({u(rng), u(rng)});
                 return p;
               }});
  // Points 5e-17 apart (about one ulp at 0.3) around a few centres: the robustness2 situation.
  f.push_back({"near_duplicates_5e-17", [](std::mt19937_64& rng, int n) {
                 std::uniform_real_distribution<double> u(0.25, 0.45);
                 std::uniform_int_distribution<int> k(-2, 2), pick(0, 2);
                 const Point2 centre[3] = {{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
                 std::vector<Point2> p;
                 for (int i = 0; i < n; ++i) {
                   const Point2& c = centre[pick(rng)];
                   p.push_back({c.x + 5e-17 * k(rng), c.y + 5e-17 * k(rng)});
                 }
                 return p;
               }});
  // A 7 x 7 grid of consecutive doubles around a random point.
  f.push_back({"ulp_grid", [](std::mt19937_64& rng, int n) {
                 std::uniform_real_distribution<double> u(-1.0, 1.0);
                 std::uniform_int_distribution<int> k(-3, 3);
                 const Point2 c{u(rng), u(rng)};
                 std::vector<Point2> p;
                 for (int i = 0; i < n; ++i) p.push_back({ulps(c.x, k(rng)), ulps(c.y, k(rng))});
                 return p;
               }});
  // Unit-square points translated by 1e9 (most mantissa bits lost), and ulp grids there.
  f.push_back({"offset_1e9", [](std::mt19937_64& rng, int n) {
                 std::uniform_real_distribution<double> u(0.0, 1.0);
                 std::vector<Point2> p;
                 for (int i = 0; i < n; ++i) p.push_back({1e9 + u(rng), 1e9 + u(rng)});
                 return p;
               }});
  f.push_back({"ulp_grid_1e9", [](std::mt19937_64& rng, int n) {
                 std::uniform_int_distribution<int> k(-4, 4);
                 std::vector<Point2> p;
                 for (int i = 0; i < n; ++i) p.push_back({ulps(1e9, k(rng)), ulps(-1e9, k(rng))});
                 return p;
               }});
  // Points on one line through two random points, rounded, some moved by an ulp: angles near 0 and pi.
  f.push_back({"near_collinear", [](std::mt19937_64& rng, int n) {
                 std::uniform_real_distribution<double> u(-1.0, 1.0), t(-2.0, 3.0);
                 std::uniform_int_distribution<int> k(-1, 1);
                 const Point2 a{u(rng), u(rng)}, b{u(rng), u(rng)};
                 std::vector<Point2> p;
                 for (int i = 0; i < n; ++i) {
                   const double s = t(rng);
                   p.push_back({ulps(a.x + s * (b.x - a.x), k(rng)), ulps(a.y + s * (b.y - a.y), k(rng))});
                 }
                 return p;
               }});
  // Exactly cocircular points (integer points on the circle of radius 65, scaled by a power of two): every
  // inscribed angle on the same chord is equal, so ties abound.
  f.push_back({"exact_cocircular", [](std::mt19937_64& rng, int n) {
                 static const int pts[][2] = {{65, 0},  {63, 16}, {60, 25}, {56, 33}, {52, 39},
                                              {39, 52}, {33, 56}, {25, 60}, {16, 63}, {0, 65}};
                 std::uniform_int_distribution<int> pick(0, 9), sign(0, 1);
                 const double scale = std::ldexp(1.0, std::uniform_int_distribution<int>(-40, 40)(rng));
                 std::vector<Point2> p;
                 for (int i = 0; i < n; ++i) {
                   const int* q = pts[pick(rng)];
                   const double x = sign(rng) ? -q[0] : q[0], y = sign(rng) ? -q[1] : q[1];
                   p.push_back(sign(rng) ? Point2{x * scale, y * scale} : Point2{y * scale, x * scale});
                 }
                 return p;
               }});
  // Rounded points of a circle: near-ties of inscribed angles.
  f.push_back({"rounded_circle", [](std::mt19937_64& rng, int n) {
                 std::uniform_int_distribution<int> k(0, 359);
                 std::vector<Point2> p;
                 for (int i = 0; i < n; ++i) {
                   const double a = k(rng) * 3.14159265358979323846 / 180.0;
                   p.push_back({std::cos(a), std::sin(a)});
                 }
                 return p;
               }});
  // A small integer lattice: right angles and 45-degree ties.
  f.push_back({"lattice", [](std::mt19937_64& rng, int n) {
                 std::uniform_int_distribution<int> k(0, 3);
                 std::vector<Point2> p;
                 for (int i = 0; i < n; ++i) p.push_back({double(k(rng)), double(k(rng))});
                 return p;
               }});
  // Integers with small differences far from the origin, and integers spread up to 2^30 (the exact stage's
  // integer shortcuts on either side of their limits).
  f.push_back({"integer_offset", [](std::mt19937_64& rng, int n) {
                 std::uniform_int_distribution<int> k(0, 5);
                 std::vector<Point2> p;
                 for (int i = 0; i < n; ++i) p.push_back({0x1p40 + k(rng), -0x1p40 + k(rng)});
                 return p;
               }});
  f.push_back({"integer_spread", [](std::mt19937_64& rng, int n) {
                 std::uniform_int_distribution<int> e(0, 30), sign(0, 1);
                 std::vector<Point2> p;
                 const auto v = [&] { return (sign(rng) ? -1.0 : 1.0) * std::ldexp(1.0, e(rng)); };
                 for (int i = 0; i < n; ++i) p.push_back({v(), v()});
                 return p;
               }});
  // Far outside the filter's range (squared lengths beyond 2^198, or in the underflow region), each set of
  // one magnitude so the exact stage's range holds.
  f.push_back({"huge_1e100", [](std::mt19937_64& rng, int n) {
                 std::uniform_real_distribution<double> u(-1.0, 1.0);
                 std::vector<Point2> p;
                 for (int i = 0; i < n; ++i) p.push_back({1e100 * u(rng), 1e100 * u(rng)});
                 return p;
               }});
  f.push_back({"tiny_1e-150", [](std::mt19937_64& rng, int n) {
                 std::uniform_real_distribution<double> u(1.0, 2.0);
                 std::uniform_int_distribution<int> k(-2, 2);
                 std::vector<Point2> p;
                 const Point2 c{1e-150 * u(rng), 1e-150 * u(rng)};
                 for (int i = 0; i < n; ++i)
                   p.push_back(i % 2 ? Point2{1e-150 * u(rng), 1e-150 * u(rng)}
                                     : Point2{ulps(c.x, k(rng)), ulps(c.y, k(rng))});
                 return p;
               }});
  return f;
}

bool distinct(const Point2& a, const Point2& b) { return !(a == b); }

TEST(AnglePredicates, AnglesAndLengthsAgreeWithTheRationalOracle) {
  std::mt19937_64 rng(101);
  for (const NamedFamily& family : families()) {
    SCOPED_TRACE(family.name);
    resetAnglePredicateStats();
    int checked = 0;
    for (int iter = 0; iter < 3000; ++iter) {
      const std::vector<Point2> p = family.make(rng, 6);
      ASSERT_EQ(compareSquaredLengths(p[0], p[1], p[2], p[3]), lengthOracle(p[0], p[1], p[2], p[3]));
      if (!distinct(p[0], p[1]) || !distinct(p[2], p[1]) || !distinct(p[3], p[4]) || !distinct(p[5], p[4]))
        continue;
      const int expected = angleOracle(p[0], p[1], p[2], p[3], p[4], p[5]);
      ASSERT_EQ(compareAngles(p[0], p[1], p[2], p[3], p[4], p[5]), expected) << "iteration " << iter;
      ASSERT_EQ(compareAngles(p[3], p[4], p[5], p[0], p[1], p[2]), -expected);
      ASSERT_EQ(compareAngles(p[2], p[1], p[0], p[0], p[1], p[2]), 0);  // the same angle, legs swapped
      ++checked;
    }
    EXPECT_GT(checked, 1000);
    // The near-degenerate families and those beyond the filter's range must reach the exact stage (else
    // this test would only have checked the filter); ties of lengths come with the near-degenerate ones.
    const std::string name = family.name;
    const bool nearDegenerate = name == "near_duplicates_5e-17" || name == "ulp_grid" ||
                                name == "exact_cocircular" || name == "lattice";
    if (nearDegenerate || name == "huge_1e100" || name == "tiny_1e-150") {
      EXPECT_GT(anglePredicateStats().angleExact, 0u);
    }
    if (nearDegenerate) {
      EXPECT_GT(anglePredicateStats().lengthExact, 0u);
    }
  }
}

TEST(AnglePredicates, ExactTiesAreEqual) {
  // Mirror images, exact translations and power-of-two scalings of one angle are equal angles with
  // different coordinates; the filter cannot certify them, the exact stage must say 0.
  std::mt19937_64 rng(102);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // Coordinates on a 2^-40 grid in [-1, 1], so that the translation by (8, -4) below is exact.
  const auto v = [&] { return std::ldexp(std::round(std::ldexp(u(rng), 40)), -40); };
  for (int iter = 0; iter < 2000; ++iter) {
    const Point2 p{v(), v()}, q{v(), v()}, r{v(), v()};
    const auto mirror = [](const Point2& a) { return Point2{-a.x, a.y}; };
    const auto swapXY = [](const Point2& a) { return Point2{a.y, a.x}; };
    const auto moved = [](const Point2& a) { return Point2{a.x + 8.0, a.y - 4.0}; };
    const auto scaled = [](const Point2& a) { return Point2{std::ldexp(a.x, -30), std::ldexp(a.y, -30)}; };
    ASSERT_EQ(compareAngles(p, q, r, mirror(p), mirror(q), mirror(r)), 0);
    ASSERT_EQ(compareAngles(p, q, r, swapXY(r), swapXY(q), swapXY(p)), 0);
    ASSERT_EQ(compareAngles(p, q, r, moved(p), moved(q), moved(r)), 0);
    ASSERT_EQ(compareAngles(p, q, r, scaled(p), scaled(q), scaled(r)), 0);
    ASSERT_EQ(compareMaxAngles(p, q, r, mirror(r), mirror(q), mirror(p)), 0);
    // One ulp off a tie is no tie, and the oracle says which way.
    const Point2 r1{ulps(r.x, 1), r.y};
    ASSERT_EQ(compareAngles(p, q, r1, mirror(p), mirror(q), mirror(r)),
              angleOracle(p, q, r1, mirror(p), mirror(q), mirror(r)));
  }
  // Right angles, straight angles and zero angles.
  EXPECT_EQ(compareAngles({1, 0}, {0, 0}, {0, 1}, {0, 3}, {0, 0}, {-7, 0}), 0);
  EXPECT_EQ(compareAngles({1, 0}, {0, 0}, {-1, 0}, {0, 3}, {0, 0}, {0, -1e-300}), 0);
  EXPECT_EQ(compareAngles({1, 0}, {0, 0}, {2, 0}, {0, 3}, {0, 0}, {0, 1e300}), 0);
  EXPECT_EQ(compareAngles({1, 0}, {0, 0}, {2, 0}, {1, 0}, {0, 0}, {1, 1e-20}), -1);
}

TEST(AnglePredicates, MaxAngleCornerIsOppositeALongestSide) {
  std::mt19937_64 rng(103);
  for (const NamedFamily& family : families()) {
    SCOPED_TRACE(family.name);
    for (int iter = 0; iter < 2000; ++iter) {
      const std::vector<Point2> p = family.make(rng, 6);
      if (!distinct(p[0], p[1]) || !distinct(p[1], p[2]) || !distinct(p[0], p[2])) continue;
      const int k = maxAngleCorner(p[0], p[1], p[2]);
      ASSERT_GE(k, 0);
      ASSERT_LE(k, 2);
      // The angle at k is the largest (by the oracle, which never looks at side lengths).
      ASSERT_EQ(signedSquaredCosine(p[(k + 1) % 3], p[k], p[(k + 2) % 3]), maxAngleKey(p[0], p[1], p[2]));
      if (!distinct(p[3], p[4]) || !distinct(p[4], p[5]) || !distinct(p[3], p[5])) continue;
      ASSERT_EQ(compareMaxAngles(p[0], p[1], p[2], p[3], p[4], p[5]),
                maxAngleOracle(p[0], p[1], p[2], p[3], p[4], p[5]));
      ASSERT_EQ(compareMaxAngles(p[0], p[1], p[2], p[2], p[0], p[1]), 0);  // rotation
      ASSERT_EQ(compareMaxAngles(p[0], p[1], p[2], p[2], p[1], p[0]), 0);  // reflection
    }
  }
}

TEST(AnglePredicates, MinMaxDecisionAgreesWithTheRationalOracle) {
  std::mt19937_64 rng(104);
  for (const NamedFamily& family : families()) {
    SCOPED_TRACE(family.name);
    int quads = 0, swaps = 0;
    for (int iter = 0; iter < 4000; ++iter) {
      std::vector<Point2> p = family.make(rng, 4);
      Point2 a = p[0], b = p[1], c = p[2], d = p[3];
      // Triangles (a, b, c) and (d, c, b), both strictly counter-clockwise.
      const int o = orient2d(a, b, c);
      if (o == 0) continue;
      if (o < 0) std::swap(b, c);
      if (orient2d(d, c, b) <= 0) continue;
      ++quads;
      const bool expected = minMaxSwapImprovesExact(a, b, c, d);
      ASSERT_EQ(minMaxSwapImproves(a, b, c, d), expected) << "iteration " << iter;
      swaps += expected;
      // The same quadrilateral seen from the other triangle: (d, c, b) and (a, b, c).
      ASSERT_EQ(minMaxSwapImproves(d, c, b, a), expected);
      // After the swap the quadrilateral is (a, b, d) and (c, d, b) across a-d... its decision never swaps
      // back (strict decrease).
      if (expected) {
        ASSERT_FALSE(minMaxSwapImproves(b, d, a, c));
      }
    }
    EXPECT_GT(quads, 200);
    if (std::string(family.name) == "uniform") {
      EXPECT_GT(swaps, 50);
    }
  }
}

TEST(AnglePredicates, TheFilterDecidesRandomInputsAndTiesGoExact) {
  std::mt19937_64 rng(105);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  resetAnglePredicateStats();
  int quads = 0;
  while (quads < 100000) {
    Point2 a{u(rng), u(rng)}, b{u(rng), u(rng)}, c{u(rng), u(rng)}, d{u(rng), u(rng)};
    if (orient2d(a, b, c) < 0) std::swap(b, c);
    if (orient2d(d, c, b) <= 0) continue;
    ++quads;
    minMaxSwapImproves(a, b, c, d);
  }
  const AnglePredicateStats random = anglePredicateStats();
  EXPECT_EQ(random.angleExact, 0u);
  EXPECT_EQ(random.lengthExact, 0u);
  // A square: the two diagonals give the same largest angle (90 degrees), so no swap, decided exactly.
  resetAnglePredicateStats();
  EXPECT_FALSE(minMaxSwapImproves({0, 0}, {1, 0}, {0, 1}, {1, 1}));
  EXPECT_GT(anglePredicateStats().angleExact + anglePredicateStats().lengthExact, 0u);
}

}  // namespace
}  // namespace harley
