#include "geometry/AnglePredicates.h"

#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "geometry/Expansion.h"
#include "geometry/Predicates.h"

// Two stages, as in Predicates.cpp.
//
// 1. Filter. Every rounded operation errs by at most eps = 2^-53 times its result, or, if the result is
//    subnormal, by at most eta = 2^-1075 absolutely (additions and subtractions of doubles are exact there).
//    Write gamma_k for the relative error of k chained roundings (k eps to first order).
//
//    Squared lengths. l = ex^2 + ey^2 with ex, ey rounded coordinate differences: 4 roundings in every term
//    of a sum of nonnegative terms, so l = L (1 + gamma_4) (+ 2 eta). The difference l0 - l1 then errs by at
//    most gamma_4 (L0 + L1) + eps |l0 - l1| <= 5 eps (l0 + l1) to first order, plus 4 eta from subnormal
//    squares. The filter uses 8 eps (l0 + l1) + 2^-1070, which also covers the second-order terms and the
//    rounding of the bound itself.
//
//    Angles. At the apex, d = u.w from rounded differences has |d - D| <= gamma_4 P with
//    P = |ux wx| + |uy wy| <= |u| |w| (Cauchy-Schwarz). s = d |d| (one rounding) then errs by at most
//    (|d| + |D|) gamma_4 P + eps d^2 <= 9 eps P^2, and a = lu lw by gamma_9 relatively. In
//    f = s1 a2 - s2 a1 each product errs by at most 9 eps P1^2 A2 + 10 eps S1 A2 <= 19 eps P1^2 A2 (as
//    |S1| = D1^2 <= P1^2), and the subtraction adds eps |f|, so |f - F| <= 20 eps (P1^2 A2 + P2^2 A1)
//    <= 40 eps A1 A2. The filter uses 48 eps a1 a2: the margin covers every second-order term and the two
//    roundings of the bound. Underflow: the filter runs only when every squared side is at most 2^198, so
//    every coordinate difference is below 2^100, d below 2^200, a below 2^398 and s below 2^400; an eta
//    introduced anywhere reaches f multiplied by at most 2^599 (the largest partial derivative, e.g.
//    d f / d d1 = 2 |d1| a2), and fewer than 20 roundings can underflow, so together they stay below 2^-471.
//    The filter adds 2^-460. Overflow cannot happen in that range; a triangle outside it goes exact.
//    If |f| exceeds the bound, the sign of f is the exact sign of F = S1 A2 - S2 A1, which is positive
//    exactly when the first angle is the smaller (s |s| is the signed squared cosine times A, and the
//    cosine decreases on [0, pi]), so the signs of the dot products need no separate test here.
//
// 2. Exact. The coordinate differences are recomputed exactly as two-component expansions. For an angle,
//    the ratio d^2 / A is unchanged when either leg is scaled, so each leg whose largest component is not
//    in [1/2, 2^60) is scaled by a power of two (exact) into [1/2, 1): nothing can overflow (every value of
//    degree 8 stays below 2^500), and the legs' magnitudes no longer matter. Then the signs of the dot
//    products decide if they differ; otherwise d1^2 A2 - d2^2 A1 is formed exactly (degree 8: at most 2 * 512
//    * 512 components in theory, so those two products use heap buffers; in practice they are a few
//    components long).
//
//    Range of the exact stage: every component of a leg's differences is an integer multiple of the
//    smallest ulp of the leg's nonzero coordinates, at least Xmin 2^-53; the largest component, at most
//    2 Xmax (1 + eps), ends at least 1/2, so the grain ends at least about 2^-55 Xmin / Xmax.
//    Every product formed in a degree-8 term is then a multiple of the product of 8 grains, and all of it is
//    exact (no rounding error falls below 2^-1074) as long as that product is at least 2^-1074, that is Xmin
//    / Xmax >= 2^-79.2 for every leg: the header's 2^78. For squared lengths (degree 2, one common scale for
//    both segments) the same argument gives 2^-482.

namespace harley {

namespace {

constexpr double kEps = 0x1p-53;
constexpr double kLengthBound = 8.0 * kEps;
constexpr double kLengthSlack = 0x1p-1070;
constexpr double kAngleBound = 48.0 * kEps;
constexpr double kAngleSlack = 0x1p-460;
// Largest squared side for which the angle filter's underflow and overflow analysis holds.
constexpr double kAngleRange = 0x1p198;

std::atomic<unsigned long long> lengthExactCount{0};
std::atomic<unsigned long long> angleExactCount{0};

inline int signOf(double x) { return (x > 0.0) - (x < 0.0); }

// The exact difference vector p - q.
struct ExactVector {
  Expansion<2> x, y;
};

inline double largestComponent(const Expansion<2>& e) {
  return e.length > 0 ? std::abs(e.c[e.length - 1]) : 0.0;  // the head is the largest
}

// Multiplies every component of the vectors by one power of two so that the largest lies in [1/2, 2^60):
// left alone when it already does (the common case), else scaled into [1/2, 1) by a multiplier built from
// its exponent bits (exact and cheap; std::ldexp only beyond 2^+-1000). The range keeps every degree-8 value
// below 2^500 and every grain as large as with the largest component at 1/2 (see the file comment).
inline void normalise(ExactVector* v, int count) {
  double big = 0.0;
  for (int k = 0; k < count; ++k) {
    big = std::max(big, largestComponent(v[k].x));
    big = std::max(big, largestComponent(v[k].y));
  }
  if (big == 0.0 || (big >= 0.5 && big < 0x1p60)) return;
  const int e =
      static_cast<int>((std::bit_cast<std::uint64_t>(big) >> 52) & 0x7ff) - 1022;  // big in [2^(e-1), 2^e)
  const bool bits = e > -1000 && e < 1000;
  const double multiplier = bits ? std::bit_cast<double>(static_cast<std::uint64_t>(1023 - e) << 52) : 0.0;
  for (int k = 0; k < count; ++k) {
    Expansion<2>& x = v[k].x;
    Expansion<2>& y = v[k].y;
    for (int i = 0; i < x.length; ++i) x.c[i] = bits ? x.c[i] * multiplier : std::ldexp(x.c[i], -e);
    for (int i = 0; i < y.length; ++i) y.c[i] = bits ? y.c[i] * multiplier : std::ldexp(y.c[i], -e);
  }
}

inline ExactVector exactVector(const Point2& p, const Point2& q) {
  return {exactDiff(p.x, q.x), exactDiff(p.y, q.y)};
}

// u.w exactly.
inline Expansion<16> exactDot(const ExactVector& u, const ExactVector& w) { return u.x * w.x + u.y * w.y; }

// Integer coordinates (lattices) are where ties, and so the exact stage, are common; they get a shortcut.
// x is an integer below 2^51 in magnitude (adding and removing 1.5 * 2^52 rounds to an integer there), so
// differences of such coordinates are exact.
inline bool integral(double x) { return std::abs(x) < 0x1p51 && (x + 0x1.8p52) - 0x1.8p52 == x; }
inline bool integral(const Point2& p) { return integral(p.x) && integral(p.y); }

// The exact sign of (p - q).(r - q) when it needs no expansion, else 2: when one of its two products has a
// factor that is exactly zero (a rounded difference is zero only for equal coordinates, and always has the
// exact difference's sign), or when the coordinates are integers whose differences are below 2^25, so that
// the differences, the products and their sum are exact in double.
inline int quickDotSign(const Point2& p, const Point2& q, const Point2& r) {
  const double ux = p.x - q.x, uy = p.y - q.y, wx = r.x - q.x, wy = r.y - q.y;
  const bool xZero = ux == 0.0 || wx == 0.0, yZero = uy == 0.0 || wy == 0.0;
  if (xZero) return yZero ? 0 : signOf(uy) * signOf(wy);
  if (yZero) return signOf(ux) * signOf(wx);
  constexpr double kSmall = 0x1p25;
  if (integral(p) && integral(q) && integral(r) && std::abs(ux) < kSmall && std::abs(uy) < kSmall &&
      std::abs(wx) < kSmall && std::abs(wy) < kSmall)
    return signOf(ux * wx + uy * wy);
  return 2;
}

__extension__ typedef __int128 Int128;

// The whole angle comparison in integers when the coordinates are integers and the differences below
// 2^12: d and A are then below 2^25 and 2^50, and d |d| A' below 2^100. Returns 2 when that is not so.
inline int integerAngleComparison(const Point2& p1, const Point2& q1, const Point2& r1, const Point2& p2,
                                  const Point2& q2, const Point2& r2) {
  const Point2* pts[6] = {&p1, &q1, &r1, &p2, &q2, &r2};
  for (const Point2* p : pts)
    if (!integral(*p)) return 2;
  const double v[8] = {p1.x - q1.x, p1.y - q1.y, r1.x - q1.x, r1.y - q1.y,
                       p2.x - q2.x, p2.y - q2.y, r2.x - q2.x, r2.y - q2.y};
  std::int64_t n[8];
  for (int i = 0; i < 8; ++i) {
    if (!(std::abs(v[i]) < 0x1p12)) return 2;
    n[i] = static_cast<std::int64_t>(v[i]);
  }
  const std::int64_t d1 = n[0] * n[2] + n[1] * n[3], d2 = n[4] * n[6] + n[5] * n[7];
  const std::int64_t a1 = (n[0] * n[0] + n[1] * n[1]) * (n[2] * n[2] + n[3] * n[3]);
  const std::int64_t a2 = (n[4] * n[4] + n[5] * n[5]) * (n[6] * n[6] + n[7] * n[7]);
  const std::int64_t s1 = d1 * (d1 < 0 ? -d1 : d1), s2 = d2 * (d2 < 0 ? -d2 : d2);
  const Int128 f = Int128(s1) * a2 - Int128(s2) * a1;  // > 0: the first angle is the smaller
  return f > 0 ? -1 : f < 0 ? 1 : 0;
}

[[gnu::noinline, gnu::cold]] int compareSquaredLengthsExact(const Point2& a, const Point2& b, const Point2& c,
                                                            const Point2& d) {
  lengthExactCount.fetch_add(1, std::memory_order_relaxed);
  // Integer coordinates with differences below 2^25: the squared lengths are exact in double.
  const double abx = a.x - b.x, aby = a.y - b.y, cdx = c.x - d.x, cdy = c.y - d.y;
  constexpr double kSmall = 0x1p25;
  if (integral(a) && integral(b) && integral(c) && integral(d) && std::abs(abx) < kSmall &&
      std::abs(aby) < kSmall && std::abs(cdx) < kSmall && std::abs(cdy) < kSmall)
    return signOf((abx * abx + aby * aby) - (cdx * cdx + cdy * cdy));
  ExactVector v[2] = {exactVector(a, b), exactVector(c, d)};
  normalise(v, 2);  // one common scale: the comparison is homogeneous of degree 2
  const Expansion<16> ab = exactDot(v[0], v[0]);
  const Expansion<16> cd = exactDot(v[1], v[1]);
  return (ab - cd).sign();
}

// Heap buffers for the degree-8 products, whose worst-case length (2 * 512 * 512) is too large for the
// stack; kept per thread and reused, so the exact stage allocates only while they grow.
struct ProductBuffers {
  std::vector<double> t1, t2, diff, next, scaled;
};

// out = e * f exactly: the sum over the shorter factor's components of the longer factor scaled by each.
void multiply(const double* e, int m, const double* f, int n, std::vector<double>& out, ProductBuffers& b) {
  if (m < n) {
    std::swap(e, f);
    std::swap(m, n);
  }
  out.clear();
  if (n == 0) return;
  const std::size_t scaledCapacity = 2 * static_cast<std::size_t>(m);
  if (b.scaled.size() < scaledCapacity) b.scaled.resize(scaledCapacity);
  out.resize(scaledCapacity);
  out.resize(expansion_detail::scaleZeroElim(e, m, f[0], out.data()));
  for (int j = 1; j < n; ++j) {
    const int k = expansion_detail::scaleZeroElim(e, m, f[j], b.scaled.data());
    b.next.resize(out.size() + k);
    b.next.resize(expansion_detail::sumZeroElim(out.data(), static_cast<int>(out.size()), b.scaled.data(), k,
                                                1.0, b.next.data()));
    std::swap(out, b.next);
  }
}

[[gnu::noinline, gnu::cold]] int compareAnglesExact(const Point2& p1, const Point2& q1, const Point2& r1,
                                                    const Point2& p2, const Point2& q2, const Point2& r2) {
  angleExactCount.fetch_add(1, std::memory_order_relaxed);
  // Dot products whose sign needs no expansion (lattices: ties of right angles) first.
  const int axis1 = quickDotSign(p1, q1, r1), axis2 = quickDotSign(p2, q2, r2);
  if (axis1 != 2 && axis2 != 2) {
    if (axis1 != axis2) return axis1 > axis2 ? -1 : 1;
    if (axis1 == 0) return 0;
  }
  const int integer = integerAngleComparison(p1, q1, r1, p2, q2, r2);
  if (integer != 2) return integer;
  // Each leg on its own scale: d^2 / A is homogeneous of degree 0 in each leg.
  ExactVector u1 = exactVector(p1, q1), w1 = exactVector(r1, q1);
  ExactVector u2 = exactVector(p2, q2), w2 = exactVector(r2, q2);
  normalise(&u1, 1);
  normalise(&w1, 1);
  normalise(&u2, 1);
  normalise(&w2, 1);

  // The dot products' signs first: an acute angle is smaller than a right one, which is smaller than an
  // obtuse one.
  const Expansion<16> d1 = exactDot(u1, w1);
  const Expansion<16> d2 = exactDot(u2, w2);
  const int sign1 = d1.sign(), sign2 = d2.sign();
  if (sign1 != sign2) return sign1 > sign2 ? -1 : 1;
  if (sign1 == 0) return 0;  // two right angles

  // Same sign: compare d1^2 A2 with d2^2 A1 (A the product of the legs' squared lengths).
  const Expansion<512> dd1 = d1 * d1, dd2 = d2 * d2;
  const Expansion<512> a1 = exactDot(u1, u1) * exactDot(w1, w1);
  const Expansion<512> a2 = exactDot(u2, u2) * exactDot(w2, w2);
  thread_local ProductBuffers b;
  multiply(dd1.c.data(), dd1.length, a2.c.data(), a2.length, b.t1, b);
  multiply(dd2.c.data(), dd2.length, a1.c.data(), a1.length, b.t2, b);
  b.diff.resize(b.t1.size() + b.t2.size());
  const int k = expansion_detail::sumZeroElim(b.t1.data(), static_cast<int>(b.t1.size()), b.t2.data(),
                                              static_cast<int>(b.t2.size()), -1.0, b.diff.data());
  const int cmp = k > 0 ? (b.diff[k - 1] > 0.0 ? 1 : -1) : 0;  // sign of cos1^2 - cos2^2
  // Acute angles: the larger squared cosine is the smaller angle; obtuse: the larger squared cosine is the
  // larger angle.
  return sign1 > 0 ? -cmp : cmp;
}

// A triangle's largest angle as the filter sees it: the apex q between p and r, s = d |d| and a = lu lw
// (rounded), and whether the triangle is in the filter's range.
struct MaxCorner {
  const Point2 *p, *q, *r;
  double s, a;
  bool inRange;
};

// The rounded squared lengths' comparison, certified by the bound or decided exactly.
inline int compareLengthsFiltered(double li, double lj, const Point2& a, const Point2& b, const Point2& c,
                                  const Point2& d) {
  const double diff = li - lj;
  const double bound = kLengthBound * (li + lj) + kLengthSlack;
  if (std::abs(diff) > bound) [[likely]]
    return signOf(diff);
  return compareSquaredLengthsExact(a, b, c, d);
}

inline MaxCorner maxCornerOf(const Point2& p0, const Point2& p1, const Point2& p2) {
  const Point2* P[3] = {&p0, &p1, &p2};
  // e[k] is the side opposite corner k, from P[k+1] to P[k+2] reversed: e[k] = P[k+1] - P[k+2].
  const double ex[3] = {p1.x - p2.x, p2.x - p0.x, p0.x - p1.x};
  const double ey[3] = {p1.y - p2.y, p2.y - p0.y, p0.y - p1.y};
  const double l[3] = {ex[0] * ex[0] + ey[0] * ey[0], ex[1] * ex[1] + ey[1] * ey[1],
                       ex[2] * ex[2] + ey[2] * ey[2]};
  // A longest side: the computed longest, confirmed against the longer of the other two by the filter (its
  // bound grows with the other length, so that confirms it against the shorter too). Only if that fails is
  // it checked against each (exactly where the filter is unsure) and the choice redone if one is longer
  // after all. Between sides of equal length either will do: their opposite angles are equal. Side k runs
  // from P[k+1] to P[k+2].
  int k = l[1] > l[0] ? 1 : 0;
  if (l[2] > l[k]) k = 2;
  {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const double other = std::max(l[i], l[j]);
    if (!(l[k] - other > kLengthBound * (l[k] + other) + kLengthSlack)) [[unlikely]] {
      const auto side = [&](int s, int end) -> const Point2& { return *P[(s + end) % 3]; };
      const int ci = compareLengthsFiltered(l[k], l[i], side(k, 1), side(k, 2), side(i, 1), side(i, 2));
      const int cj = compareLengthsFiltered(l[k], l[j], side(k, 1), side(k, 2), side(j, 1), side(j, 2));
      if (ci < 0 && cj < 0)
        k = compareLengthsFiltered(l[i], l[j], side(i, 1), side(i, 2), side(j, 1), side(j, 2)) >= 0 ? i : j;
      else if (ci < 0)
        k = i;
      else if (cj < 0)
        k = j;
    }
  }
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  // The legs from the apex P[k] are -e[j] (to P[i]) and e[i] (to P[j]), so d = -(e[i] . e[j]).
  const double d = -(ex[i] * ex[j] + ey[i] * ey[j]);
  return {P[i], P[k], P[j], d * std::abs(d), l[j] * l[i], l[k] <= kAngleRange};
}

// -1, 0, +1 as the first corner's angle is smaller, equal, larger.
inline int compareCorners(const MaxCorner& x, const MaxCorner& y) {
  if (x.inRange && y.inRange) [[likely]] {
    const double f = x.s * y.a - y.s * x.a;
    const double bound = kAngleBound * x.a * y.a + kAngleSlack;
    if (f > bound) return -1;
    if (-f > bound) return 1;
  }
  return compareAnglesExact(*x.p, *x.q, *x.r, *y.p, *y.q, *y.r);
}

}  // namespace

int compareSquaredLengths(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double abx = a.x - b.x, aby = a.y - b.y, cdx = c.x - d.x, cdy = c.y - d.y;
  return compareLengthsFiltered(abx * abx + aby * aby, cdx * cdx + cdy * cdy, a, b, c, d);
}

int compareAngles(const Point2& p1, const Point2& q1, const Point2& r1, const Point2& p2, const Point2& q2,
                  const Point2& r2) {
  const auto corner = [](const Point2& p, const Point2& q, const Point2& r) {
    const double ux = p.x - q.x, uy = p.y - q.y, wx = r.x - q.x, wy = r.y - q.y;
    const double lu = ux * ux + uy * uy, lw = wx * wx + wy * wy;
    const double d = ux * wx + uy * wy;
    return MaxCorner{&p, &q, &r, d * std::abs(d), lu * lw, lu <= kAngleRange && lw <= kAngleRange};
  };
  return compareCorners(corner(p1, q1, r1), corner(p2, q2, r2));
}

int maxAngleCorner(const Point2& p0, const Point2& p1, const Point2& p2) {
  const MaxCorner m = maxCornerOf(p0, p1, p2);
  return m.q == &p0 ? 0 : m.q == &p1 ? 1 : 2;
}

int compareMaxAngles(const Point2& a0, const Point2& a1, const Point2& a2, const Point2& b0, const Point2& b1,
                     const Point2& b2) {
  return compareCorners(maxCornerOf(a0, a1, a2), maxCornerOf(b0, b1, b2));
}

bool minMaxSwapImproves(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  // Only a strictly convex quadrilateral can take the other diagonal (a and d are already on opposite
  // sides of b-c; b and c must be strictly on opposite sides of a-d).
  if (orient2d(a, b, d) <= 0 || orient2d(a, d, c) <= 0) return false;
  const MaxCorner abc = maxCornerOf(a, b, c), dcb = maxCornerOf(d, c, b);
  const MaxCorner& before = compareCorners(abc, dcb) >= 0 ? abc : dcb;
  // max(after) < before exactly when both new triangles' largest angles are below it.
  return compareCorners(maxCornerOf(a, b, d), before) < 0 && compareCorners(maxCornerOf(a, d, c), before) < 0;
}

AnglePredicateStats anglePredicateStats() {
  AnglePredicateStats s;
  s.lengthExact = lengthExactCount.load(std::memory_order_relaxed);
  s.angleExact = angleExactCount.load(std::memory_order_relaxed);
  return s;
}

void resetAnglePredicateStats() {
  lengthExactCount.store(0, std::memory_order_relaxed);
  angleExactCount.store(0, std::memory_order_relaxed);
}

}  // namespace harley
