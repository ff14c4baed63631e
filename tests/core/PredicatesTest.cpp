// Exact predicates (core/geometry/Predicates.h) and the expansion arithmetic under them
// (core/geometry/Expansion.h), checked against an exact rational oracle (GMP).
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/Expansion.h"
#include "geometry/Predicates.h"
#include "support/Generators.h"

namespace harley {
namespace {

// ---- The oracle -------------------------------------------------------------------------------------------

// mpq_class(double) is exact: every finite double is a dyadic rational.
mpq_class exact(double x) { return mpq_class(x); }

int orientOracle(const Point2& a, const Point2& b, const Point2& c) {
  const mpq_class acx = exact(a.x) - exact(c.x), acy = exact(a.y) - exact(c.y);
  const mpq_class bcx = exact(b.x) - exact(c.x), bcy = exact(b.y) - exact(c.y);
  return sgn(mpq_class(acx * bcy - acy * bcx));
}

int incircleOracle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const mpq_class adx = exact(a.x) - exact(d.x), ady = exact(a.y) - exact(d.y);
  const mpq_class bdx = exact(b.x) - exact(d.x), bdy = exact(b.y) - exact(d.y);
  const mpq_class cdx = exact(c.x) - exact(d.x), cdy = exact(c.y) - exact(d.y);
  const mpq_class det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                        (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                        (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  return sgn(det);
}

int signOf(double x) { return (x > 0.0) - (x < 0.0); }

/// x moved by `steps` ulps (negative: downwards).
double ulps(double x, int steps) {
  const double towards =
      steps >= 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  for (int i = 0; i < std::abs(steps); ++i) x = std::nextafter(x, towards);
  return x;
}

Point2 operator+(Point2 p, Point2 q) { return {p.x + q.x, p.y + q.y}; }
Point2 scaled(Point2 p, double s) { return {p.x * s, p.y * s}; }

/// A double of random sign with a log-uniform magnitude in [10^lo, 10^hi].
double logUniform(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> e(lo, hi);
  std::bernoulli_distribution negative(0.5);
  const double v = std::pow(10.0, e(rng));
  return negative(rng) ? -v : v;
}

// ---- Expansion arithmetic -----------------------------------------------------------------------------

template <std::size_t N>
mpq_class valueOf(const Expansion<N>& e) {
  mpq_class s = 0;
  for (int i = 0; i < e.length; ++i) s += exact(e.c[i]);
  return s;
}

// Lowest and highest set bit of a nonzero double, as powers of two (exponents).
int lowBit(double x) {
  int exp = 0;
  double m = std::frexp(std::abs(x), &exp);  // x = m * 2^exp, 0.5 <= m < 1
  auto mant = static_cast<std::uint64_t>(std::ldexp(m, 53));
  int low = exp - 53;
  while ((mant & 1) == 0) {
    mant >>= 1;
    ++low;
  }
  return low;
}
int highBit(double x) {
  int exp = 0;
  std::frexp(std::abs(x), &exp);
  return exp - 1;
}

/// The invariants every expansion is promised to keep: no zeros, increasing and nonoverlapping.
template <std::size_t N>
::testing::AssertionResult wellFormed(const Expansion<N>& e) {
  if (e.length < 0 || static_cast<std::size_t>(e.length) > N)
    return ::testing::AssertionFailure() << "length";
  for (int i = 0; i < e.length; ++i) {
    if (e.c[i] == 0.0) return ::testing::AssertionFailure() << "zero component at " << i;
    if (i > 0 && highBit(e.c[i - 1]) >= lowBit(e.c[i]))
      return ::testing::AssertionFailure() << "components " << i - 1 << " and " << i << " overlap";
  }
  return ::testing::AssertionSuccess();
}

TEST(ExpansionTest, TwoSumTwoDiffTwoProductAreErrorFree) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 20000; ++i) {
    const double a = logUniform(rng, -30, 30), b = logUniform(rng, -30, 30);
    const TwoTerm s = twoSum(a, b);
    ASSERT_EQ(exact(s.head) + exact(s.tail), exact(a) + exact(b));
    ASSERT_EQ(s.head, a + b);
    const TwoTerm d = twoDiff(a, b);
    ASSERT_EQ(exact(d.head) + exact(d.tail), exact(a) - exact(b));
    const TwoTerm p = twoProduct(a, b);
    ASSERT_EQ(exact(p.head) + exact(p.tail), exact(a) * exact(b));
    ASSERT_EQ(p.head, a * b);
#if !defined(__FP_FAST_FMA)  // the split exists only where the product uses it
    const TwoTerm sp = split(a);
    ASSERT_EQ(sp.head + sp.tail, a);
    // Both halves have at most 26 significant bits, so products of halves are exact.
    if (sp.head != 0.0) {
      ASSERT_LE(highBit(sp.head) - lowBit(sp.head), 25);
    }
    if (sp.tail != 0.0) {
      ASSERT_LE(highBit(sp.tail) - lowBit(sp.tail), 25);
    }
#endif
  }
  // Classic cancellation: the tail carries everything.
  const TwoTerm s = twoSum(1.0, 0x1p-60);
  EXPECT_EQ(s.head, 1.0);
  EXPECT_EQ(s.tail, 0x1p-60);
  const TwoTerm p = twoProduct(1.0 + 0x1p-52, 1.0 - 0x1p-52);  // exact 1 - 2^-104
  EXPECT_EQ(p.head, 1.0);
  EXPECT_EQ(p.tail, -0x1p-104);
}

TEST(ExpansionTest, SumScaleAndProductAreExactAndWellFormed) {
  std::mt19937_64 rng(2);
  for (int iter = 0; iter < 2000; ++iter) {
    // Build two expansions as exact sums of doubles spread over a wide range, with cancellation.
    Expansion<8> e = makeExpansion(0.0) + makeExpansion(0.0) + makeExpansion(0.0) + makeExpansion(0.0) +
                     makeExpansion(0.0) + makeExpansion(0.0) + makeExpansion(0.0) + makeExpansion(0.0);
    EXPECT_EQ(e.length, 0);
    EXPECT_EQ(e.sign(), 0);
    Expansion<4> f = exactDiff(logUniform(rng, -20, 20), logUniform(rng, -20, 20)) +
                     exactProduct(logUniform(rng, -20, 20), logUniform(rng, -20, 20));
    const double x = logUniform(rng, -40, 40);
    e = (exactDiff(x, -x * 0x1p-50) + exactDiff(logUniform(rng, -40, 40), x)) +
        (exactProduct(logUniform(rng, -20, 20), logUniform(rng, -20, 20)) + exactDiff(x, x * (1 + 0x1p-52)));
    ASSERT_TRUE(wellFormed(e));
    ASSERT_TRUE(wellFormed(f));
    const mpq_class ev = valueOf(e), fv = valueOf(f);

    const Expansion<12> sum = e + f;
    ASSERT_TRUE(wellFormed(sum));
    ASSERT_EQ(valueOf(sum), ev + fv);
    ASSERT_EQ(sum.sign(), sgn(mpq_class(ev + fv)));
    const Expansion<12> diff = e - f;
    ASSERT_TRUE(wellFormed(diff));
    ASSERT_EQ(valueOf(diff), ev - fv);
    const Expansion<8> neg = -e;
    ASSERT_EQ(valueOf(neg), -ev);
    ASSERT_EQ(valueOf(e - e), 0);
    ASSERT_EQ((e - e).length, 0);  // zero elimination: exact cancellation leaves nothing

    const double b = logUniform(rng, -20, 20);
    const Expansion<16> sc = e * b;
    ASSERT_TRUE(wellFormed(sc));
    ASSERT_EQ(valueOf(sc), ev * exact(b));
    EXPECT_EQ((e * 0.0).length, 0);

    const Expansion<64> prod = e * f;
    ASSERT_TRUE(wellFormed(prod));
    ASSERT_EQ(valueOf(prod), ev * fv);
    const Expansion<64> prod2 = f * e;
    ASSERT_EQ(valueOf(prod2), ev * fv);
    ASSERT_EQ(prod.sign(), sgn(mpq_class(ev * fv)));
  }
}

TEST(ExpansionTest, ShortInputsStayShort) {
  // Exact differences have no tail; products of small integers no error term.
  EXPECT_EQ(exactDiff(7.0, 3.0).length, 1);
  EXPECT_EQ(exactDiff(3.0, 3.0).length, 0);
  EXPECT_EQ(exactDiff(1.0, 0x1p-60).length, 2);
  const Expansion<8> sq = exactDiff(7.0, 3.0) * exactDiff(7.0, 3.0);
  EXPECT_EQ(sq.length, 1);
  EXPECT_EQ(sq.c[0], 16.0);
  const Expansion<16> lift = sq + exactDiff(5.0, 2.0) * exactDiff(5.0, 2.0);
  EXPECT_EQ(lift.length, 1);
  EXPECT_EQ(lift.c[0], 25.0);
}

// ---- Random input against the oracle ------------------------------------------------------------------

void expectOrientMatches(const std::vector<Point2>& p, const char* what) {
  int mismatches = 0;
  for (std::size_t i = 0; i + 2 < p.size(); i += 3) {
    if (orient2d(p[i], p[i + 1], p[i + 2]) != orientOracle(p[i], p[i + 1], p[i + 2])) ++mismatches;
  }
  EXPECT_EQ(mismatches, 0) << what;
}

void expectIncircleMatches(const std::vector<Point2>& p, const char* what) {
  int mismatches = 0;
  for (std::size_t i = 0; i + 3 < p.size(); i += 4) {
    if (incircle(p[i], p[i + 1], p[i + 2], p[i + 3]) != incircleOracle(p[i], p[i + 1], p[i + 2], p[i + 3]))
      ++mismatches;
  }
  EXPECT_EQ(mismatches, 0) << what;
}

TEST(PredicatesTest, RandomOrientMatchesOracle) {
  expectOrientMatches(test::uniformPoints(30000, 11), "uniform");
  expectOrientMatches(test::gaussianClusters(15000, 5, 1e-9, 12), "tight clusters");
  expectOrientMatches(test::logSpreadPoints(15000, 13), "log spread 1e-12..1e12");
  expectOrientMatches(test::offsetPoints(15000, 1e9, 14), "offset 1e9");
  expectOrientMatches(test::withDuplicates(3000, 3, 15), "duplicates");

  // Near-collinear: c is a rounded point of the segment ab, so the exact sign is almost never decided by
  // the filter. Mixed magnitudes per coordinate.
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> t(-2.0, 3.0);
  std::vector<Point2> near;
  for (int i = 0; i < 5000; ++i) {
    const Point2 a{logUniform(rng, -12, 12), logUniform(rng, -12, 12)};
    const Point2 b{logUniform(rng, -12, 12), logUniform(rng, -12, 12)};
    const double s = t(rng);
    near.insert(near.end(), {a, b, Point2{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)}});
  }
  expectOrientMatches(near, "near-collinear, mixed magnitudes");
  near.clear();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 5000; ++i) {
    const Point2 a{1e9 + u(rng), 1e9 + u(rng)}, b{1e9 + u(rng), 1e9 + u(rng)};
    const double s = t(rng);
    near.insert(near.end(), {a, b, Point2{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)}});
  }
  expectOrientMatches(near, "near-collinear, offset 1e9");
}

TEST(PredicatesTest, RandomIncircleMatchesOracle) {
  expectIncircleMatches(test::uniformPoints(40000, 21), "uniform");
  expectIncircleMatches(test::gaussianClusters(12000, 3, 1e-9, 22), "tight clusters");
  expectIncircleMatches(test::logSpreadPoints(12000, 23), "log spread 1e-12..1e12");
  expectIncircleMatches(test::offsetPoints(12000, 1e9, 24), "offset 1e9");
  expectIncircleMatches(test::withDuplicates(3000, 4, 25), "duplicates");

  // Near-cocircular: four points of a random circle, rounded to double.
  std::mt19937_64 rng(26);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  std::vector<Point2> near;
  for (int i = 0; i < 4000; ++i) {
    const Point2 centre{logUniform(rng, -12, 12), logUniform(rng, -12, 12)};
    const double r = std::abs(logUniform(rng, -12, 12));
    for (int k = 0; k < 4; ++k) {
      const double th = angle(rng);
      near.push_back({centre.x + r * std::cos(th), centre.y + r * std::sin(th)});
    }
  }
  expectIncircleMatches(near, "near-cocircular, mixed magnitudes");
  near.clear();
  for (int i = 0; i < 4000; ++i) {
    for (int k = 0; k < 4; ++k) {
      const double th = angle(rng);
      near.push_back({1e9 + 0.5 * std::cos(th), 1e9 + 0.5 * std::sin(th)});
    }
  }
  expectIncircleMatches(near, "near-cocircular, offset 1e9");
}

// ---- Near-degenerate ulp grids ------------------------------------------------------------------------

// The classic experiment (Kettner et al., "Classroom examples of robustness problems"): three collinear
// points, the first moved over a 256 x 256 grid of ulps (centred on it here). Plain double evaluation gets a
// scatter of wrong signs here; the predicate must get every one right.
TEST(PredicatesTest, OrientUlpGridAroundCollinearPoints) {
  struct Config {
    Point2 p, q, r;
  };
  // The third line is not y = x; its first point is a rounded point of it, next to it but not on it.
  const Point2 q3{17.300000000000001, 17.300000000000001}, r3{24.00000000000005, 24.0000000000000053};
  const Point2 p3{q3.x - 2.5 * (r3.x - q3.x), q3.y - 2.5 * (r3.y - q3.y)};
  const Config configs[] = {
      {{0.5, 0.5}, {12.0, 12.0}, {24.0, 24.0}},
      {{0.5, 0.5}, {8.8000000000000007, 8.8000000000000007}, {12.1, 12.1}},
      {p3, q3, r3},
  };
  int approxWrong = 0;
  for (const Config& cfg : configs) {
    int counts[3] = {0, 0, 0};
    int mismatches = 0;
    double y = ulps(cfg.p.y, -128);
    for (int j = 0; j < 256; ++j, y = std::nextafter(y, 1e300)) {
      double x = ulps(cfg.p.x, -128);
      for (int i = 0; i < 256; ++i, x = std::nextafter(x, 1e300)) {
        const Point2 p{x, y};
        const int expected = orientOracle(p, cfg.q, cfg.r);
        const int got = orient2d(p, cfg.q, cfg.r);
        if (got != expected) ++mismatches;
        // The same question asked in the other argument orders.
        if (orient2d(cfg.q, cfg.r, p) != expected || orient2d(cfg.r, p, cfg.q) != expected ||
            orient2d(cfg.q, p, cfg.r) != -expected)
          ++mismatches;
        ++counts[expected + 1];
        if (signOf(orient2dApprox(p, cfg.q, cfg.r)) != expected) ++approxWrong;
      }
    }
    EXPECT_EQ(mismatches, 0) << "p = " << cfg.p.x << ", " << cfg.p.y;
    // The grid straddles the line: both sides occur.
    EXPECT_GT(counts[0], 0) << "p = " << cfg.p.x << ", " << cfg.p.y;
    EXPECT_GT(counts[2], 0) << "p = " << cfg.p.x << ", " << cfg.p.y;
  }
  EXPECT_EQ(orientOracle({0.5, 0.5}, {12, 12}, {24, 24}), 0);
  EXPECT_EQ(orient2d({0.5, 0.5}, {12, 12}, {24, 24}), 0);
  // Sanity of the experiment itself: the plain evaluation does fail on it.
  EXPECT_GT(approxWrong, 0);
}

// Four points of a circle rounded to double, the fourth then nudged over a grid of ulps.
TEST(PredicatesTest, IncircleUlpGridAroundCocircularPoints) {
  struct Circle {
    Point2 centre;
    double r;
  };
  const Circle circles[] = {
      {{0.0, 0.0}, 1.0}, {{3.7, -2.1}, 10.0}, {{1e9, 1e9}, 0.5}, {{1e-12, 0}, 1e-12}, {{0.0, 0.0}, 1e12}};
  const double angles[] = {0.3, 1.9, 4.1, 5.5};
  int approxWrong = 0;
  for (const Circle& circle : circles) {
    Point2 v[4];
    for (int k = 0; k < 4; ++k)
      v[k] = {circle.centre.x + circle.r * std::cos(angles[k]),
              circle.centre.y + circle.r * std::sin(angles[k])};
    int counts[3] = {0, 0, 0};
    int mismatches = 0;
    for (int j = -32; j < 32; ++j) {
      for (int i = -32; i < 32; ++i) {
        const Point2 d{ulps(v[3].x, i), ulps(v[3].y, j)};
        const int expected = incircleOracle(v[0], v[1], v[2], d);
        if (incircle(v[0], v[1], v[2], d) != expected) ++mismatches;
        if (incircle(v[1], v[2], v[0], d) != expected || incircle(v[1], v[0], v[2], d) != -expected)
          ++mismatches;
        ++counts[expected + 1];
        if (signOf(incircleApprox(v[0], v[1], v[2], d)) != expected) ++approxWrong;
      }
    }
    EXPECT_EQ(mismatches, 0) << "circle of radius " << circle.r;
    EXPECT_GT(counts[0], 0) << "circle of radius " << circle.r;
    EXPECT_GT(counts[2], 0) << "circle of radius " << circle.r;
  }
  EXPECT_GT(approxWrong, 0);
}

// ---- Exact degeneracies -------------------------------------------------------------------------------

TEST(PredicatesTest, CollinearIntegerPointsGiveZero) {
  std::mt19937_64 rng(31);
  std::uniform_int_distribution<int> coord(-1000000, 1000000), step(-1000, 1000);
  for (int i = 0; i < 5000; ++i) {
    const Point2 a{double(coord(rng)), double(coord(rng))};
    const Point2 dir{double(step(rng)), double(step(rng))};
    const double s = step(rng), t = step(rng);
    const Point2 b = a + scaled(dir, s), c = a + scaled(dir, t);
    ASSERT_EQ(orient2d(a, b, c), 0);
    ASSERT_EQ(orient2d(c, a, b), 0);
    // Integers offset by 1e9 are still exact.
    const Point2 off{1e9, -1e9};
    ASSERT_EQ(orient2d(a + off, b + off, c + off), 0);
    // One unit off the line: right whichever side (zero only if b == a).
    const Point2 c1{c.x + 1, c.y};
    ASSERT_EQ(orient2d(a, b, c1), orientOracle(a, b, c1));
  }
  // Points sharing a coordinate, and repeated points.
  EXPECT_EQ(orient2d({3, 1}, {3, 7}, {3, -5}), 0);
  EXPECT_EQ(orient2d({1, 2}, {1, 2}, {5, 9}), 0);
  EXPECT_EQ(orient2d({1, 2}, {1, 2}, {1, 2}), 0);
  EXPECT_EQ(orient2d({0, 0}, {1, 0}, {0, 1}), 1);
  EXPECT_EQ(orient2d({0, 0}, {0, 1}, {1, 0}), -1);
}

TEST(PredicatesTest, CollinearPointsWithInexactDifferencesGiveZero) {
  // Points (2^k t, t) lie exactly on the line x = 2^k y for any doubles t; their differences are generally
  // not representable, so the exact stage runs with full two-component differences.
  std::mt19937_64 rng(32);
  std::uniform_int_distribution<int> k(-20, 20);
  for (int i = 0; i < 3000; ++i) {
    const double s = std::ldexp(1.0, k(rng));
    const double t1 = logUniform(rng, -12, 12), t2 = logUniform(rng, -12, 12), t3 = logUniform(rng, -12, 12);
    const Point2 a{s * t1, t1}, b{s * t2, t2}, c{s * t3, t3};
    ASSERT_EQ(orient2d(a, b, c), 0) << t1 << " " << t2 << " " << t3;
    // One ulp off the line: must match the oracle (and is never zero).
    const Point2 c1{c.x, ulps(c.y, 1)};
    const int expected = orientOracle(a, b, c1);
    ASSERT_EQ(orient2d(a, b, c1), expected);
    if (a != b) {
      ASSERT_NE(expected, 0);
    }
  }
}

TEST(PredicatesTest, LatticeSquareCornersAreCocircular) {
  const std::size_t side = 40;
  const std::vector<Point2> lattice = test::squareLattice(side);
  const Point2 offsets[] = {{0, 0}, {1e9, 1e9}, {-1e9, 3e9}};
  for (const Point2& off : offsets) {
    for (std::size_t i = 0; i + 1 < side; ++i) {
      for (std::size_t j = 0; j + 1 < side; ++j) {
        const Point2 p00 = lattice[i * side + j] + off, p10 = lattice[(i + 1) * side + j] + off;
        const Point2 p11 = lattice[(i + 1) * side + j + 1] + off, p01 = lattice[i * side + j + 1] + off;
        ASSERT_EQ(incircle(p00, p10, p11, p01), 0);
        ASSERT_EQ(incircle(p10, p11, p01, p00), 0);
        ASSERT_EQ(incircle(p01, p00, p10, p11), 0);
        // Corners of a rectangle two cells wide, too.
        if (i + 2 < side) {
          const Point2 p20 = lattice[(i + 2) * side + j] + off, p21 = lattice[(i + 2) * side + j + 1] + off;
          ASSERT_EQ(incircle(p00, p20, p21, p01), 0);
          // And the lattice point in the middle of its long side lies inside (for CCW p00, p20, p21).
          ASSERT_EQ(incircle(p00, p20, p21, p10), 1);
        }
      }
    }
  }
}

TEST(PredicatesTest, PythagoreanPointsAreCocircular) {
  std::vector<Point2> pts = test::exactCocircularPoints();
  ASSERT_EQ(pts.back(), (Point2{0, 0}));  // the centre
  pts.pop_back();
  for (const Point2& p : pts) ASSERT_EQ(p.x * p.x + p.y * p.y, 625.0);
  // Translated by a large integer, scaled by 2^40 (~1e12) and 2^-40 (~1e-12): all exact.
  struct Transform {
    double scale;
    Point2 shift;
  };
  const Transform transforms[] = {{1.0, {0, 0}},       {1.0, {1e9, -1e9}},    {0x1p40, {0, 0}},
                                  {0x1p-40, {0, 0}},   {0x1p-40, {1.0, 1.0}}, {0x1p40, {-0x1p60, 0x1p50}},
                                  {0x1p-40, {1e-3, 0}}};
  for (const Transform& tr : transforms) {
    std::vector<Point2> q;
    for (const Point2& p : pts) q.push_back(scaled(p, tr.scale) + tr.shift);
    // Sanity: the transform is exact on these points.
    for (std::size_t i = 0; i < q.size(); ++i) {
      ASSERT_EQ(exact(q[i].x), exact(pts[i].x) * exact(tr.scale) + exact(tr.shift.x));
      ASSERT_EQ(exact(q[i].y), exact(pts[i].y) * exact(tr.scale) + exact(tr.shift.y));
    }
    const std::size_t n = q.size();
    int checked = 0;
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b)
        for (std::size_t c = b + 1; c < n; ++c)
          for (std::size_t d = c + 1; d < n; ++d) {
            ASSERT_EQ(incircleOracle(q[a], q[b], q[c], q[d]), 0);
            ASSERT_EQ(incircle(q[a], q[b], q[c], q[d]), 0) << "scale " << tr.scale << " shift " << tr.shift.x;
            ++checked;
          }
    EXPECT_EQ(checked, 4845);  // C(20, 4)
    // The centre lies inside, a point beyond the rim outside (for CCW a, b, c).
    const Point2 centre = scaled({0, 0}, tr.scale) + tr.shift;
    const Point2 a = scaled({25, 0}, tr.scale) + tr.shift, b = scaled({0, 25}, tr.scale) + tr.shift;
    const Point2 c = scaled({-25, 0}, tr.scale) + tr.shift, far = scaled({18, 18}, tr.scale) + tr.shift;
    EXPECT_EQ(incircle(a, b, c, centre), 1);
    EXPECT_EQ(incircle(a, b, c, far), incircleOracle(a, b, c, far));
    EXPECT_EQ(incircle(a, b, c, far), -1);  // 18^2 + 18^2 = 648 > 625
  }
}

TEST(PredicatesTest, RectanglesAndTrapezoidsOfArbitraryDoublesAreCocircular) {
  // (x1,y1), (x2,y1), (x2,y2), (x1,y2) are exactly cocircular for any doubles, and so are the isosceles
  // trapezoids (-x1,y1), (x1,y1), (x2,y2), (-x2,y2). With random coordinates the differences and lifts are
  // all inexact in double, so this exercises the longest expansions.
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 3000; ++i) {
    const bool offset = i % 2 == 1;
    auto coord = [&] { return offset ? 1e9 + u(rng) : logUniform(rng, -12, 12); };
    const double x1 = coord(), x2 = coord(), y1 = coord(), y2 = coord();
    const Point2 r[4] = {{x1, y1}, {x2, y1}, {x2, y2}, {x1, y2}};
    ASSERT_EQ(incircle(r[0], r[1], r[2], r[3]), 0);
    ASSERT_EQ(incircle(r[3], r[1], r[0], r[2]), 0);
    const Point2 t[4] = {{-x1, y1}, {x1, y1}, {x2, y2}, {-x2, y2}};
    ASSERT_EQ(incircle(t[0], t[1], t[2], t[3]), 0);
    ASSERT_EQ(incircle(t[2], t[0], t[3], t[1]), 0);
    // Nudged by one ulp: nonzero, and right.
    const Point2 nudged{ulps(r[3].x, 1), r[3].y};
    ASSERT_EQ(incircle(r[0], r[1], r[2], nudged), incircleOracle(r[0], r[1], r[2], nudged));
    const Point2 nudgedT{t[3].x, ulps(t[3].y, -1)};
    ASSERT_EQ(incircle(t[0], t[1], t[2], nudgedT), incircleOracle(t[0], t[1], t[2], nudgedT));
  }
  // The extreme mixed case: a 2e12 x 2e-12 rectangle (the lifts 4e24 + 4e-24 do not fit a double).
  const Point2 a{1e12, 1e-12}, b{-1e12, 1e-12}, c{-1e12, -1e-12}, d{1e12, -1e-12};
  EXPECT_EQ(incircle(a, b, c, d), 0);
  EXPECT_EQ(incircle(a, b, c, {1e12, ulps(-1e-12, 1)}), 1);
  EXPECT_EQ(incircle(a, b, c, {1e12, ulps(-1e-12, -1)}), -1);
  EXPECT_EQ(incircle(a, b, c, {ulps(1e12, 1), -1e-12}), -1);
}

TEST(PredicatesTest, LargeOffsetWithTinyPerturbations) {
  const double o = 1e9;
  const double u = ulps(o, 1) - o;  // ulp(1e9) = 2^-23
  EXPECT_EQ(u, 0x1p-23);
  EXPECT_EQ(orient2d({o, o}, {o + 1, o + 1}, {o + 2, o + 2}), 0);
  for (int k = -8; k <= 8; ++k) {
    const Point2 a{o, o}, b{o + 1, o + 1}, c{o + 2, ulps(o + 2, k)};
    const int expected = orientOracle(a, b, c);
    EXPECT_EQ(expected, (k > 0) - (k < 0));
    EXPECT_EQ(orient2d(a, b, c), expected);
    // A point one ulp off a long line through the offset region, in every argument position.
    const Point2 m{ulps(o + 0.5, k), o + 0.5};
    EXPECT_EQ(orient2d(a, c, m), orientOracle(a, c, m));
    EXPECT_EQ(orient2d(m, a, c), orientOracle(a, c, m));
  }
  // Unit square at 1e9, corners cocircular; the fourth corner nudged by single ulps.
  const Point2 p{o, o}, q{o + 1, o}, r{o + 1, o + 1};
  EXPECT_EQ(incircle(p, q, r, {o, o + 1}), 0);
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) {
      const Point2 s{ulps(o, i), ulps(o + 1, j)};
      EXPECT_EQ(incircle(p, q, r, s), incircleOracle(p, q, r, s)) << i << " " << j;
    }
  EXPECT_EQ(incircle(p, q, r, {ulps(o, 1), o + 1}), 1);
  EXPECT_EQ(incircle(p, q, r, {ulps(o, -1), o + 1}), -1);
}

TEST(PredicatesTest, MixedMagnitudes) {
  // Collinear on y = x with coordinates from 1e-12 to 1e12.
  const Point2 tiny{1e-12, 1e-12}, huge{1e12, 1e12}, mid{-7.3e5, -7.3e5};
  EXPECT_EQ(orient2d(tiny, huge, mid), 0);
  EXPECT_EQ(orient2d(huge, tiny, {0, 0}), 0);
  EXPECT_EQ(orient2d(tiny, huge, {ulps(1e-12, 1), 1e-12}), orientOracle(tiny, huge, {ulps(1e-12, 1), 1e-12}));
  EXPECT_EQ(orient2d(tiny, huge, {ulps(1e-12, 1), 1e-12}), -1);
  EXPECT_EQ(orient2d({0, 0}, huge, {ulps(1e-12, -1), 1e-12}), 1);
  // A tiny triangle next to a huge one: orientation of the tiny one must not be swamped.
  EXPECT_EQ(orient2d({1e12, 1e12}, {1e12 + 1e-3, 1e12}, {1e12, ulps(1e12, 1)}), 1);

  // Each coordinate of its own magnitude.
  std::mt19937_64 rng(51);
  int mismatches = 0;
  for (int i = 0; i < 20000; ++i) {
    Point2 v[4];
    for (Point2& p : v) p = {logUniform(rng, -12, 12), logUniform(rng, -12, 12)};
    if (orient2d(v[0], v[1], v[2]) != orientOracle(v[0], v[1], v[2])) ++mismatches;
    if (incircle(v[0], v[1], v[2], v[3]) != incircleOracle(v[0], v[1], v[2], v[3])) ++mismatches;
  }
  EXPECT_EQ(mismatches, 0);
  // Tiny and huge points on one circle: (±r, 0), (0, ±r) with r = 1e12, nudged points at 1e-12 from them.
  const double r = 1e12;
  EXPECT_EQ(incircle({r, 0}, {0, r}, {-r, 0}, {0, -r}), 0);
  const Point2 in{0, ulps(-r, 1)}, out{1e-12, -r};
  EXPECT_EQ(incircle({r, 0}, {0, r}, {-r, 0}, in), 1);
  EXPECT_EQ(incircle({r, 0}, {0, r}, {-r, 0}, out), -1);
  EXPECT_EQ(incircleOracle({r, 0}, {0, r}, {-r, 0}, out), -1);
}

// ---- Symmetries ---------------------------------------------------------------------------------------

TEST(PredicatesTest, Symmetries) {
  std::vector<Point2> pts = test::uniformPoints(8000, 61);
  const std::vector<Point2> lattice = test::squareLattice(6);  // many degenerate triples and quadruples
  std::mt19937_64 rng(62);
  std::uniform_int_distribution<std::size_t> pick(0, lattice.size() - 1);
  for (int i = 0; i < 8000; ++i) pts.push_back(lattice[pick(rng)]);
  const std::vector<Point2> spread = test::logSpreadPoints(8000, 63);
  pts.insert(pts.end(), spread.begin(), spread.end());

  int zeros = 0;
  for (std::size_t i = 0; i + 3 < pts.size(); i += 4) {
    const Point2 &a = pts[i], &b = pts[i + 1], &c = pts[i + 2], &d = pts[i + 3];
    const int o = orient2d(a, b, c);
    ASSERT_EQ(orient2d(b, c, a), o);
    ASSERT_EQ(orient2d(c, a, b), o);
    ASSERT_EQ(orient2d(b, a, c), -o);
    ASSERT_EQ(orient2d(a, c, b), -o);
    ASSERT_EQ(orient2d(c, b, a), -o);

    const int s = incircle(a, b, c, d);
    zeros += s == 0;
    ASSERT_EQ(incircle(b, c, a, d), s);
    ASSERT_EQ(incircle(c, a, b, d), s);
    ASSERT_EQ(incircle(b, a, c, d), -s);
    ASSERT_EQ(incircle(a, c, b, d), -s);
    ASSERT_EQ(incircle(c, b, a, d), -s);
    // The determinant is alternating in all four points.
    ASSERT_EQ(incircle(a, b, d, c), -s);
    ASSERT_EQ(incircle(d, b, c, a), -s);

    // d on a vertex: on the circle.
    ASSERT_EQ(incircle(a, b, c, a), 0);
    ASSERT_EQ(incircle(a, b, c, b), 0);
    ASSERT_EQ(incircle(a, b, c, c), 0);
  }
  EXPECT_GT(zeros, 0);  // the lattice part did produce cocircular quadruples
}

// ---- The exact-stage counters and the approximate values ----------------------------------------------

TEST(PredicatesTest, ExactStageCounter) {
  resetPredicateStats();
  EXPECT_EQ(predicateStats().orientExact, 0u);
  EXPECT_EQ(predicateStats().incircleExact, 0u);
  // Well separated: random points of the unit square, moderate size. The filter decides all of them.
  const std::vector<Point2> pts = test::uniformPoints(20000, 71);
  int zeros = 0;
  for (std::size_t i = 0; i + 3 < pts.size(); i += 4) {
    zeros += orient2d(pts[i], pts[i + 1], pts[i + 2]) == 0;
    zeros += incircle(pts[i], pts[i + 1], pts[i + 2], pts[i + 3]) == 0;
  }
  EXPECT_EQ(zeros, 0);
  EXPECT_EQ(predicateStats().orientExact, 0u);
  EXPECT_EQ(predicateStats().incircleExact, 0u);

  // Degenerate: the filter cannot certify a zero, so the exact stage runs once per call.
  EXPECT_EQ(orient2d({0, 0}, {1, 1}, {2, 2}), 0);
  EXPECT_EQ(predicateStats().orientExact, 1u);
  EXPECT_EQ(incircle({0, 0}, {1, 0}, {1, 1}, {0, 1}), 0);
  EXPECT_EQ(predicateStats().incircleExact, 1u);
  EXPECT_EQ(orient2d({0.5, 0.5}, {12, 12}, {24, 24}), 0);
  EXPECT_EQ(predicateStats().orientExact, 2u);

  resetPredicateStats();
  EXPECT_EQ(predicateStats().orientExact, 0u);
  EXPECT_EQ(predicateStats().incircleExact, 0u);
}

TEST(PredicatesTest, ApproxValues) {
  EXPECT_EQ(orient2dApprox({0, 0}, {1, 0}, {0, 1}), 1.0);
  EXPECT_EQ(orient2dApprox({0, 0}, {2, 0}, {0, 3}), 6.0);  // twice the signed area
  EXPECT_EQ(orient2dApprox({0, 0}, {0, 3}, {2, 0}), -6.0);
  EXPECT_EQ(orient2dApprox({0, 0}, {1, 1}, {2, 2}), 0.0);
  // Unit circle through (1,0), (0,1), (-1,0); the centre: determinant 2 (= r^2 times twice the area).
  EXPECT_EQ(incircleApprox({1, 0}, {0, 1}, {-1, 0}, {0, 0}), 2.0);
  EXPECT_EQ(incircleApprox({1, 0}, {0, 1}, {-1, 0}, {0, -1}), 0.0);
  EXPECT_LT(incircleApprox({1, 0}, {0, 1}, {-1, 0}, {3, 3}), 0.0);
  // On random input the approximation agrees with the exact sign and is close to the exact value.
  const std::vector<Point2> pts = test::uniformPoints(4000, 81);
  for (std::size_t i = 0; i + 3 < pts.size(); i += 4) {
    EXPECT_EQ(signOf(orient2dApprox(pts[i], pts[i + 1], pts[i + 2])),
              orient2d(pts[i], pts[i + 1], pts[i + 2]));
    EXPECT_EQ(signOf(incircleApprox(pts[i], pts[i + 1], pts[i + 2], pts[i + 3])),
              incircle(pts[i], pts[i + 1], pts[i + 2], pts[i + 3]));
  }
}

}  // namespace
}  // namespace harley
