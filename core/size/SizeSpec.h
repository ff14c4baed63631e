#pragma once
/// \file SizeSpec.h
/// A size field as the user gives it (harley's --size-max, --size-min, --attractor, --size-box, --size-disc,
/// --size-expr, --grading; the studio's Size panel): plain data, its parts combined by minimum.
/// buildSizeField (BuildSizeField.h) turns it into the graded field refinement reads.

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

/// `size` inside the disc of `radius` about (x, y), growing linearly to the field's maximum over `width`
/// outside it.
struct SizeDisc {
  double x = 0.0, y = 0.0, radius = 0.0;
  double size = 0.0, width = 0.0;
};

/// Triangle's maximum area per region (a .poly input's region list, `x y attribute maximum-area`): the
/// region holding `at` gets cells of at most `maxArea`. The rule: a triangle whose longest edge is L has an
/// area of at most sqrt(3)/4 L^2 (the equilateral one's), and refinement leaves every longest edge at most
/// 1.4 h at the centroid (refine/SizeMeasure.h), so h = sqrt(4 maxArea / sqrt(3)) / 1.4 in the region
/// bounds the area of every cell whose centroid is in it. The region is the part of the domain the curves
/// enclose round `at`; as every HARLEY curve bounds the domain (the inside of an inner curve is a hole),
/// that is the whole domain, so the part caps h everywhere.
struct SizeRegion {
  Point2 at;
  double maxArea = 0.0;
  std::string file;  ///< the .poly file it came from, and its line, for messages
  std::size_t line = 0;
};

/// The size h that bounds the cells' area by `maxArea` (SizeRegion's rule).
double sizeForArea(double maxArea);

inline constexpr double kDefaultGrading = 1.2;

/// The most sweeps --size-smoothing takes (each costs about a refinement's third at 10^6 cells).
inline constexpr int kMaxSizeSmoothingSweeps = 100;

struct SizeSpec {
  std::optional<double> sizeMax;  ///< --size-max (default: the longer side of the domain's bounding box)
  std::optional<double> sizeMin;  ///< --size-min: no size below it, whatever the parts say
  std::vector<SizeAttractor> attractors;
  std::vector<SizeBox> boxes;
  std::vector<SizeDisc> discs;
  /// From a .poly input's regions (not a flag or a size-field file's part).
  std::vector<SizeRegion> areaRegions;
  std::vector<std::string> expressions;  ///< muParser expressions of x and y
  double grading = kDefaultGrading;      ///< the ratio R: |h(p) - h(q)| <= (R - 1) |p - q|
  bool gradingGiven = false;
  /// --size-smoothing N: the sweeps of the size smoothing after refinement (refine/SizeSmoothing.h; 0: none);
  /// not given: its default. A setting of the refinement, not a part of the field, so not counted by empty().
  std::optional<int> smoothingSweeps;
  /// --curve-spacing: curves resampled before they are triangulated (CurveSpacing.h); not part of the field
  /// refinement reads, so not counted by empty().
  std::vector<CurveSpacing> curveSpacing;

  /// Whether any part was given (a grading alone is no field).
  bool empty() const {
    return !sizeMax && !sizeMin && attractors.empty() && boxes.empty() && discs.empty() &&
           areaRegions.empty() && expressions.empty();
  }
};

/// Throws ImpossibleRequest, naming the option, for a size <= 0, a negative distance or width, distMax below
/// distMin, an empty box, a disc's radius below 0, a region's area <= 0, a minimum above the maximum or a
/// grading ratio below 1 (or not finite).
void validateSizeSpec(const SizeSpec& spec);

/// Throws ImpossibleRequest, naming the option and the curve, for an attractor on a curve beyond
/// `curveCount` ("--attractor curve:3:...: there is no curve 3 (the input has 1 curves)").
void validateSizeSpecCurves(const SizeSpec& spec, std::size_t curveCount);

/// "X,Y,R:H:W", as --size-disc takes it, for messages.
std::string discText(const SizeDisc& d);

/// "K:H" or "K:curvature:N", as --curve-spacing takes it, for messages.
std::string curveSpacingText(const CurveSpacing& c);

/// "curve:K:HMIN:D1:HMAX:D2" or "point:X,Y:HMIN:D1:HMAX:D2", as --attractor takes it, for messages.
std::string attractorText(const SizeAttractor& a);

}  // namespace harley
