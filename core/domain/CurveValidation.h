#pragma once
/// \file CurveValidation.h
/// Checks the boundary curves of a point/curve input (shared/guides/formats.md section 1) before they are
/// triangulated: every curve simple, no two curves meeting, every inner curve directly inside the outer one.

#include <cstddef>
#include <string>
#include <vector>

#include "geometry/Point.h"
#include "io/PointFile.h"
#include "util/Errors.h"

namespace harley {

/// The error validateCurves throws: an InputError (what() is "FILE:LINE: message") that also carries, as
/// data, the curve and the point the message names first, so a caller can show them (the studio draws the
/// curve red) without reading the text.
class CurveError : public InputError {
 public:
  CurveError(std::string file, std::size_t line, const std::string& message, std::size_t curve,
             std::size_t point)
      : InputError(std::move(file), line, message), curve_(curve), point_(point) {}
  /// The curve, 0-based in input order (for two curves meeting: the lower-numbered one).
  std::size_t curve() const { return curve_; }
  /// The point within that curve, 0-based and counted as in the file (merged duplicates keep their place).
  std::size_t point() const { return point_; }

 private:
  std::size_t curve_;
  std::size_t point_;
};

/// One boundary curve after validation.
struct CurveSummary {
  /// The curve's distinct points in file order (consecutive exact duplicates merged, the first kept; the
  /// closing pair, last point equal to the first, counts as consecutive).
  std::vector<Point2> points;
  std::vector<std::size_t> lines;  ///< file line of each kept point
  /// Orientation as given: the exact sign of the enclosed area (orient2d at the lexicographically smallest
  /// vertex, which is convex, so the sign is exact whatever the magnitude of the area).
  bool counterClockwise = true;
  double area = 0.0;                 ///< absolute enclosed area (compensated shoelace sum; not exact)
  std::size_t mergedDuplicates = 0;  ///< consecutive duplicates dropped
};

/// Checks the curves of `input` and returns them cleaned, in input order (the outer curve last). Throws
/// CurveError (an InputError) carrying `input.fileName` and the line of the offending point; the message
/// names the curve number and the point numbers within the curve, 1-based and counted as in the file (merged
/// duplicates keep their numbers), for:
///  - a NaN or infinite coordinate;
///  - a curve with fewer than 3 distinct points, or whose points are all collinear (zero area);
///  - a self-intersection or self-touching of a curve (two non-adjacent segments that share any point, a
///    vertex on a non-adjacent segment, a repeated non-consecutive point, two adjacent segments that double
///    back over each other): the message names both segments;
///  - two curves crossing or touching (any shared point): the message names both curves and points;
///  - an inner curve (all but the last) not inside the outer curve (the last);
///  - an inner curve inside another inner curve (nested bodies are not a valid HARLEY domain).
/// For a pair of segments the line is that of a point of the first segment (lower curve number, then lower
/// point number): the touching point when it is one of its ends, else its first point. For a containment
/// error it is the line of the curve's first point. All decisions are exact (orient2d); the run time is
/// O(n log n) in the total number of points whatever their layout.
///
/// If `work` is given, a successful check stores there the number of orient2d evaluations it made, so tests
/// can check the O(n log n) bound by counting work instead of timing it.
std::vector<CurveSummary> validateCurves(const PointInput& input, std::size_t* work = nullptr);

/// Exact point-in-polygon test by crossing count (orient2d decides every crossing): true if `p` lies strictly
/// inside the closed polygon `polygon` (any orientation, implicitly closed). The answer for a point ON the
/// boundary is unspecified (callers test points known to be off it). O(polygon size).
bool pointInPolygon(const Point2& p, const std::vector<Point2>& polygon);

}  // namespace harley
