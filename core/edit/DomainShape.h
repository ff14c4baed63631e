#pragma once
/// \file DomainShape.h
/// Whether an edit of a boundary vertex keeps the domain's shape, decided exactly (orient2d): a curve
/// vertex is a corner unless it lies on the straight segment joining its two curve neighbours; deleting a
/// corner or moving one changes the domain, and so does moving any curve vertex to a point off that
/// segment. The editor refuses such edits unless they are forced (EditRefusal::ChangesDomain).

#include <optional>

#include "geometry/Point.h"

namespace harley {

/// True unless p lies exactly on the line through its curve neighbours a and b (a simple curve then has p
/// between them): removing p from the curve, or moving it, changes the domain's polygon.
bool isCurveCorner(const Point2& a, const Point2& p, const Point2& b);

/// How far the boundary turns at p, in degrees (0 on a straight run), for messages.
double turningDegrees(const Point2& a, const Point2& p, const Point2& b);

/// A point near q that lies exactly on the open segment a-b (orient2d zero, strictly between the ends): q
/// itself, or one of the doubles within a few ulps of q's x (or y) with the other coordinate computed from
/// the segment's line. Found on axis-parallel sides and on slopes of small denominators; nullopt otherwise
/// (a generic slanted segment passes through almost no representable point but its ends).
std::optional<Point2> pointOnSegmentNear(const Point2& a, const Point2& b, const Point2& q);

}  // namespace harley
