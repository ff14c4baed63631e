#pragma once
/// \file AnglePredicates.h
/// Exact comparisons of lengths and angles, and the MinMax swap decision built on them (manual 2.1.3.2).
///
/// Like orient2d and incircle (Predicates.h), each answer is the exact one for the given doubles: a fast
/// floating-point evaluation with a proven error bound decides almost every call, and only when the bound
/// cannot certify the answer is it evaluated exactly with the expansion arithmetic of Expansion.h.
///
/// Angles are compared by their cosines, never computed: the angle at q between p and r has
/// cos = d / sqrt(A) with d = (p - q).(r - q) and A = |p - q|^2 |r - q|^2, so (the cosine being decreasing
/// on [0, pi]) a first angle is smaller than a second exactly when d1 |d1| A2 > d2 |d2| A1: the signs of
/// the dot products first, then the squared cosines cross-multiplied by the other's squared lengths,
/// a polynomial of degree 8 in the coordinate differences.
///
/// Range: exact for every input whose nonzero coordinates are, within each angle's three points, within a
/// factor 2^78 (about 3e23) of each other in magnitude (for lengths alone, within 2^480): see
/// AnglePredicates.cpp. Zero coordinates, large common offsets and points any distance apart are fine.

#include "geometry/Point.h"

namespace harley {

/// Sign of |a - b|^2 - |c - d|^2: -1 if a-b is the shorter segment, 0 if they are equally long, +1 if a-b
/// is longer.
int compareSquaredLengths(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// Compares the angle at q1 between p1 and r1 with the angle at q2 between p2 and r2 (unsigned angles, in
/// [0, pi]): -1 if the first is smaller, 0 if they are equal, +1 if the first is larger. The legs must be
/// nonzero (p != q, r != q); a zero leg counts as a right angle.
int compareAngles(const Point2& p1, const Point2& q1, const Point2& r1, const Point2& p2, const Point2& q2,
                  const Point2& r2);

/// The corner (0, 1 or 2) of the triangle p0, p1, p2 that carries its largest angle: the corner opposite a
/// longest side, found by exact comparison of squared lengths. When several sides are longest their
/// opposite angles are equal, and any of their corners may be returned.
int maxAngleCorner(const Point2& p0, const Point2& p1, const Point2& p2);

/// Compares the largest angle of triangle a0 a1 a2 with the largest angle of triangle b0 b1 b2 (either
/// orientation): -1, 0 or +1 as compareAngles. Triangles must not have two equal corners.
int compareMaxAngles(const Point2& a0, const Point2& a1, const Point2& a2, const Point2& b0, const Point2& b1,
                     const Point2& b2);

/// The MinMax decision for the edge b-c between the counter-clockwise triangles (a, b, c) and (d, c, b):
/// true exactly when the quadrilateral a, b, d, c is strictly convex and the other diagonal a-d strictly
/// lowers the larger maximum angle, max(maxAngle(a b d), maxAngle(a d c)) <
/// max(maxAngle(a b c), maxAngle(d c b)). No tolerance: equal values never swap.
bool minMaxSwapImproves(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// How often the exact stages ran since the last reset (relaxed atomic counters, as predicateStats()).
struct AnglePredicateStats {
  unsigned long long lengthExact = 0;  ///< squared-length comparisons decided exactly
  unsigned long long angleExact = 0;   ///< angle comparisons decided exactly
};
AnglePredicateStats anglePredicateStats();
void resetAnglePredicateStats();

}  // namespace harley
