#pragma once
/// \file AirfoilInput.h
/// A domain's input from airfoil elements and a far field made for them (`harley -i A.dat [-i B.dat ...]
/// --far-field ...`, issue 18): one curve per element in the order given, then the far field as the outer
/// curve. The markers: `airfoil` for a single element, `element_1`, `element_2`, ... for more, all walls;
/// the far field `farfield`, of kind farfield. Lengths of the far field are in chords about the centre of
/// the first element's bounding box, a chord being that box's width in x.

#include <cstddef>
#include <vector>

#include "io/AirfoilFile.h"
#include "io/Markers.h"
#include "io/PointFile.h"

namespace harley::pipeline {

struct FarField {
  enum class Shape { Circle, Rectangle };
  Shape shape = Shape::Circle;
  double radius = 0;                              ///< circle: radius in chords
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;  ///< rectangle: corners in chords from the centre
  /// Circle: its points (at least 3). Rectangle: the points of each side, both corners included (at
  /// least 2), so 4 (points - 1) in all.
  std::size_t points = 0;
};

struct AirfoilDomainInput {
  PointInput input;  ///< the curves, the far field last; no interior points
  std::vector<Marker> markers;
};

/// The far field's points, counter-clockwise, about `element`'s bounding box as above. Throws
/// ImpossibleRequest for a far field of no size or too few points, or an element of no width.
std::vector<Point2> farFieldPoints(const AirfoilElement& first, const FarField& farField);

/// The domain input of `elements` and `farField`. Every element is checked as a curve on its own first, so
/// a self-intersecting element is named by its file and line (CurveError); then all together, where an
/// error about an element names its file too (the far field has no file: the error names the first
/// element's). Throws ImpossibleRequest for no elements or a far field farFieldPoints refuses.
AirfoilDomainInput airfoilInput(const std::vector<AirfoilElement>& elements, const FarField& farField);

}  // namespace harley::pipeline
