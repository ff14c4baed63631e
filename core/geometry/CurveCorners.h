#pragma once
/// \file CurveCorners.h
/// Where a boundary curve has corners. Refinement puts new boundary points on the curve's spline only
/// along smooth runs (an airfoil's points); at a corner and on a segment between corners the boundary is
/// the polygon's own segment, so a polygon stays a polygon and a jagged curve gains no new small angles.

#include <vector>

#include "geometry/Point.h"

namespace harley {

/// The default corner threshold, in degrees: a curve point where the boundary turns by more than this is a
/// corner. 30 degrees is the usual feature angle of mesh and CAD tools (VTK's and ParaView's feature edges);
/// the points of a well-sampled airfoil turn by a few degrees (the NLR 7301 main element by at most 3.6
/// away from its trailing edge, which turns by 175), a coarse 80-point NACA section by at most 26 at its
/// leading edge.
inline constexpr double kDefaultCornerAngle = 30.0;

/// The domain's angle at v between its curve neighbours u (before) and w (after), the domain lying on the
/// left of u -> v -> w: in degrees in (0, 360], from the outgoing direction counter-clockwise to the
/// incoming one (under 180 at a convex corner, over 180 at a reflex one).
double domainAngle(const Point2& u, const Point2& v, const Point2& w);

/// The turning angle at each point of a closed curve (no repeated first point), in degrees in [0, 180]: the
/// angle between the incoming and the outgoing segment's directions, 0 where the curve goes straight on.
std::vector<double> turningAngles(const std::vector<Point2>& closedCurve);

/// corner[i] is true where the curve turns by more than `cornerAngle` degrees at point i.
std::vector<bool> findCorners(const std::vector<Point2>& closedCurve,
                              double cornerAngle = kDefaultCornerAngle);

}  // namespace harley
