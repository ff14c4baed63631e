#include "geometry/Predicates.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "geometry/Expansion.h"

// Two stages per predicate.
//
// 1. Filter: the determinant in plain doubles, plus a forward error bound. Each rounded operation errs by at
//    most eps times its result (eps = 2^-53, no underflow), so the error of the whole evaluation is at most
//    a small multiple of eps times the permanent (the same polynomial with every term taken in absolute
//    value). If |det| exceeds the bound the computed sign is the exact one. The constants are Shewchuk's
//    (Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric Predicates, 1997); their
//    eps^2 parts also absorb the rounding of the bound's own evaluation. (Should the compiler contract the
//    filter into fused multiply-adds, it only removes roundings, so the bounds still hold.)
//
// 2. Exact: only when the filter cannot decide (near-degenerate or degenerate input). The coordinate
//    differences are themselves rounded in stage 1, so they are first recomputed exactly as two-component
//    expansions (head + tail); the determinant is then evaluated from those exactly. For the common
//    degenerate inputs (integer lattices, points sharing a coordinate, small dyadic coordinates) every
//    difference is exact, its tail is zero and zero elimination keeps every expansion at one or two
//    components, so the exact stage is cheap exactly where it runs most.
//
// Range: exact as long as no intermediate underflows or overflows, which holds whenever every coordinate
// is zero or of magnitude in [2^-200, 2^250] (about 6e-61 .. 1.8e75): all quantities are then integer
// multiples of the fourth power of the smallest coordinate ulp, well above the subnormal range.

namespace harley {

namespace {

// Shewchuk's a-priori error-bound coefficients for the first stage.
constexpr double kEps = 0x1p-53;
constexpr double kOrientBound = (3.0 + 16.0 * kEps) * kEps;
constexpr double kIncircleBound = (10.0 + 96.0 * kEps) * kEps;

// Relaxed: they only count; no other memory is ordered by them.
std::atomic<unsigned long long> orientExactCount{0};
std::atomic<unsigned long long> incircleExactCount{0};

inline int signOf(double x) { return (x > 0.0) - (x < 0.0); }

// Exact orientation. Worst-case lengths: each difference 2 components, each product of two differences
// 2*2*2 = 8, the determinant 8 + 8 = 16.
[[gnu::noinline, gnu::cold]] int orient2dExact(const Point2& a, const Point2& b, const Point2& c) {
  orientExactCount.fetch_add(1, std::memory_order_relaxed);
  const Expansion<2> acx = exactDiff(a.x, c.x);
  const Expansion<2> acy = exactDiff(a.y, c.y);
  const Expansion<2> bcx = exactDiff(b.x, c.x);
  const Expansion<2> bcy = exactDiff(b.y, c.y);
  const Expansion<16> det = acx * bcy - acy * bcx;
  return det.sign();
}

// Exact incircle, with d translated to the origin. Worst-case lengths: each difference 2; a square or a
// cross product of two differences 8; a lift (adx^2 + ady^2) and a 2x2 minor (bdx*cdy - cdx*bdy) 16 each;
// lift * minor 2*16*16 = 512; the sum of the three terms 3 * 512 = 1536 components (12 KiB). With the
// intermediates, about 40 KiB of stack at worst; nothing is initialised beyond the components in use.
[[gnu::noinline, gnu::cold]] int incircleExact(const Point2& a, const Point2& b, const Point2& c,
                                               const Point2& d) {
  incircleExactCount.fetch_add(1, std::memory_order_relaxed);
  const Expansion<2> adx = exactDiff(a.x, d.x);
  const Expansion<2> ady = exactDiff(a.y, d.y);
  const Expansion<2> bdx = exactDiff(b.x, d.x);
  const Expansion<2> bdy = exactDiff(b.y, d.y);
  const Expansion<2> cdx = exactDiff(c.x, d.x);
  const Expansion<2> cdy = exactDiff(c.y, d.y);

  const Expansion<16> aLift = adx * adx + ady * ady;
  const Expansion<16> bLift = bdx * bdx + bdy * bdy;
  const Expansion<16> cLift = cdx * cdx + cdy * cdy;
  const Expansion<16> bcMinor = bdx * cdy - cdx * bdy;
  const Expansion<16> caMinor = cdx * ady - adx * cdy;
  const Expansion<16> abMinor = adx * bdy - bdx * ady;

  const Expansion<512> aTerm = aLift * bcMinor;
  const Expansion<512> bTerm = bLift * caMinor;
  const Expansion<512> cTerm = cLift * abMinor;
  const Expansion<1536> det = aTerm + bTerm + cTerm;
  return det.sign();
}

}  // namespace

double orient2dApprox(const Point2& a, const Point2& b, const Point2& c) {
  return (a.x - c.x) * (b.y - c.y) - (a.y - c.y) * (b.x - c.x);
}

int orient2d(const Point2& a, const Point2& b, const Point2& c) {
  const double detLeft = (a.x - c.x) * (b.y - c.y);
  const double detRight = (a.y - c.y) * (b.x - c.x);
  const double det = detLeft - detRight;
  const double bound = kOrientBound * (std::abs(detLeft) + std::abs(detRight));
  if (std::abs(det) > bound) [[likely]]
    return signOf(det);
  return orient2dExact(a, b, c);
}

double incircleApprox(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double adx = a.x - d.x, ady = a.y - d.y;
  const double bdx = b.x - d.x, bdy = b.y - d.y;
  const double cdx = c.x - d.x, cdy = c.y - d.y;
  return (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
         (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
         (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
}

int incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  // Translating d to the origin first makes the error bound relative to the (small) differences rather
  // than to the raw coordinates, which may carry a large common offset.
  const double adx = a.x - d.x, ady = a.y - d.y;
  const double bdx = b.x - d.x, bdy = b.y - d.y;
  const double cdx = c.x - d.x, cdy = c.y - d.y;

  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double aLift = adx * adx + ady * ady;
  const double bLift = bdx * bdx + bdy * bdy;
  const double cLift = cdx * cdx + cdy * cdy;

  const double det = aLift * (bdxcdy - cdxbdy) + bLift * (cdxady - adxcdy) + cLift * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * aLift +
                           (std::abs(cdxady) + std::abs(adxcdy)) * bLift +
                           (std::abs(adxbdy) + std::abs(bdxady)) * cLift;
  if (std::abs(det) > kIncircleBound * permanent) [[likely]]
    return signOf(det);
  return incircleExact(a, b, c, d);
}

PredicateStats predicateStats() {
  PredicateStats s;
  s.orientExact = orientExactCount.load(std::memory_order_relaxed);
  s.incircleExact = incircleExactCount.load(std::memory_order_relaxed);
  return s;
}

void resetPredicateStats() {
  orientExactCount.store(0, std::memory_order_relaxed);
  incircleExactCount.store(0, std::memory_order_relaxed);
}

bool closedSegmentsMeet(const Point2& p, const Point2& q, const Point2& r, const Point2& s) {
  const int o1 = orient2d(p, q, r), o2 = orient2d(p, q, s), o3 = orient2d(r, s, p), o4 = orient2d(r, s, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  const auto within = [](const Point2& a, const Point2& b, const Point2& x) {
    return std::min(a.x, b.x) <= x.x && x.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= x.y &&
           x.y <= std::max(a.y, b.y);
  };
  return (o1 == 0 && within(p, q, r)) || (o2 == 0 && within(p, q, s)) || (o3 == 0 && within(r, s, p)) ||
         (o4 == 0 && within(r, s, q));
}

}  // namespace harley
