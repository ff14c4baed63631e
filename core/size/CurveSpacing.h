#pragma once
/// \file CurveSpacing.h
/// Per-curve spacing (--curve-spacing, issue 19): a boundary curve resampled before it is triangulated. Its
/// corners (points where it turns by more than the corner angle, CurveCorners.h) are kept; each run between
/// two corners (the whole curve from its first point when it has none) is resampled on the polygon's own
/// segments, so the new points lie on the input curve:
///  * uniform: the run's length L in n = max(1, round(L / spacing)) equal pieces of arc length;
///  * by curvature: the run's turning spread over the segments (each point's turning shared between the
///    halves of its two segments), cut into n = max(1, ceil(N * turning in radians)) equal parts: about N
///    points per radian, none on a straight run, and an input point kept wherever the turning it carries
///    falls on a cut.
/// A closed curve keeps at least 3 points.

#include <cstddef>
#include <vector>

#include "geometry/CurveCorners.h"
#include "geometry/Point.h"

namespace harley {

struct CurveSpacing {
  enum class Kind { Uniform, Curvature } kind = Kind::Uniform;
  std::size_t curve = 0;         ///< 1-based, in the input's curve order
  double spacing = 0.0;          ///< Uniform: the wanted segment length
  double pointsPerRadian = 0.0;  ///< Curvature: N
};

/// `closedCurve` (no repeated first point) resampled as `spacing` says. Throws ImpossibleRequest naming
/// --curve-spacing for a spacing or N that is not positive.
std::vector<Point2> resampleCurve(const std::vector<Point2>& closedCurve, const CurveSpacing& spacing,
                                  double cornerAngle = kDefaultCornerAngle);

}  // namespace harley
