#pragma once
/// \file Predicates.h
/// Exact geometric predicates. Each returns the exact sign of its determinant for any finite double input:
/// a fast floating-point evaluation with a forward error bound answers almost every call, and only when the
/// bound cannot certify the sign is the determinant evaluated exactly with expansion arithmetic
/// (Expansion.h). The engine's topology decisions are made with these alone.

#include "geometry/Point.h"

namespace harley {

/// Sign of the orientation determinant: +1 if a, b, c turn counter-clockwise, -1 if clockwise, 0 if
/// collinear.
int orient2d(const Point2& a, const Point2& b, const Point2& c);

/// Sign of the incircle determinant for a counter-clockwise triangle a, b, c: +1 if d lies strictly inside
/// its circumcircle, -1 if strictly outside, 0 if the four points are cocircular. (For a clockwise triangle
/// the sign is reversed, as for the determinant itself.)
int incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// Whether the closed segments p-q and r-s share a point (exact; a segment may be a single point).
bool closedSegmentsMeet(const Point2& p, const Point2& q, const Point2& r, const Point2& s);

/// The determinants' approximate values (the filter's first stage), for callers that want a magnitude only;
/// their signs are NOT guaranteed. Exposed for tests and diagnostics.
double orient2dApprox(const Point2& a, const Point2& b, const Point2& c);
double incircleApprox(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// How often the exact stage ran since the last reset (a counter for tests and benchmarks; not thread-safe
/// in its exact value, but never a data race: it is a relaxed atomic).
struct PredicateStats {
  unsigned long long orientExact = 0;
  unsigned long long incircleExact = 0;
};
PredicateStats predicateStats();
void resetPredicateStats();

}  // namespace harley
