#pragma once
/// \file SizeSpec.h
/// A size field as the user gives it (harley's --size-max, --size-min, --attractor, --size-box, --size-expr,
/// --grading; the studio's Size panel later): plain data, its parts combined by minimum. buildSizeField
/// (BuildSizeField.h) turns it into the graded field refinement reads.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "geometry/Point.h"
#include "size/CurveSpacing.h"

namespace harley {

/// Gmsh's Threshold: sizeMin within distMin of the curve (or point), sizeMax beyond distMax, linear between.
struct SizeAttractor {
  enum class Kind { Curve, Point } kind = Kind::Curve;
  std::size_t curve = 0;  ///< 1-based, in the input's curve order (Kind::Curve)
  Point2 point;           ///< Kind::Point
  double sizeMin = 0.0, distMin = 0.0, sizeMax = 0.0, distMax = 0.0;
};

/// `size` inside the box [x0, x1] x [y0, y1], growing linearly to the field's maximum over `width` outside
/// it.
struct SizeBox {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  double size = 0.0, width = 0.0;
};

inline constexpr double kDefaultGrading = 1.2;

struct SizeSpec {
  std::optional<double> sizeMax;  ///< --size-max (default: the longer side of the domain's bounding box)
  std::optional<double> sizeMin;  ///< --size-min: no size below it, whatever the parts say
  std::vector<SizeAttractor> attractors;
  std::vector<SizeBox> boxes;
  std::vector<std::string> expressions;  ///< muParser expressions of x and y
  double grading = kDefaultGrading;      ///< the ratio R: |h(p) - h(q)| <= (R - 1) |p - q|
  bool gradingGiven = false;
  /// --curve-spacing: curves resampled before they are triangulated (CurveSpacing.h); not part of the field
  /// refinement reads, so not counted by empty().
  std::vector<CurveSpacing> curveSpacing;

  /// Whether any part was given (a grading alone is no field).
  bool empty() const {
    return !sizeMax && !sizeMin && attractors.empty() && boxes.empty() && expressions.empty();
  }
};

/// Throws ImpossibleRequest, naming the option, for a size <= 0, a negative distance or width, distMax below
/// distMin, an empty box, a minimum above the maximum or a grading ratio below 1 (or not finite).
void validateSizeSpec(const SizeSpec& spec);

/// "curve:K:HMIN:D1:HMAX:D2" or "point:X,Y:HMIN:D1:HMAX:D2", as --attractor takes it, for messages.
std::string attractorText(const SizeAttractor& a);

}  // namespace harley
