#pragma once
// Generated boundary shapes for stress and regression tests: random spiky star polygons, a slit, a square
// with rings of holes, a coastline-like fractal curve and capital-letter glyphs. Every shape is a set of
// closed curves ready for validateCurves / triangulateDomain: the outer curve LAST, counter-clockwise,
// inner curves clockwise (the grid file's convention, which triangulateDomain also produces), no closing
// repeated point, and no interior points unless said so.
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/Point.h"
#include "io/PointFile.h"

namespace harley::test {

struct Shape {
  std::string name;                         ///< short, usable in a test name and a file name
  std::vector<std::vector<Point2>> curves;  ///< outer curve last
  std::vector<Point2> interior;             ///< interior points (usually none)
};

/// A random simple star-shaped polygon of `n` >= 3 corners: strictly increasing random angles round the
/// origin (every gap under 0.9 pi, so the origin is in its kernel) at random radii in [0.05, 1]. Many corners
/// are sharp (ShapesTest checks that over 10% are under 10 degrees). Deterministic in `seed`.
Shape spikyPolygon(std::size_t n, std::uint64_t seed);

/// The unit square with a thin rectangular cut from the middle of its bottom side up to its centre; the
/// cut's width is `width` (relative to the square's side, 1e-3 by default). One curve.
Shape slitDomain(double width = 1e-3);

/// The square [-1, 1]^2 with `rings` concentric rings of small polygonal holes (ring k has 6 (k + 1) holes
/// with 5 to 12 sides), plus two square holes 1e-3 apart at the centre and one square hole 1e-3 from the
/// outer corner. 1 <= rings <= 3. No hole is inside another.
Shape nestedHoles(int rings = 3);

/// A coastline-like closed curve: a hexagon refined `levels` times by midpoint displacement (each segment's
/// midpoint moved along its normal by up to `roughness` times the segment's length), so 6 * 2^levels points.
/// A level whose displacement would make the curve non-simple (checked with validateCurves) is drawn again,
/// with less roughness after repeated failures. Deterministic in `seed`.
Shape coastline(int levels, std::uint64_t seed, double roughness = 0.3);

/// A capital letter as polygons in the unit em box: 'A' (its triangular counter an inner curve), 'E' (one
/// polygon), 'O' (two ellipses of 48 points, the counter an inner curve). Throws std::invalid_argument for
/// any other letter.
Shape glyph(char letter);

/// Whether each curve is counter-clockwise as stored (for triangulateDomain's `counterClockwise`).
std::vector<bool> orientations(const Shape& shape);
/// The shape as a point input laid out as writePointFile prints it (line numbers for messages).
PointInput toPointInput(const Shape& shape);

}  // namespace harley::test
