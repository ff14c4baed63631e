#include "size/SizeSpec.h"

#include <cmath>
#include <sstream>

#include "util/Errors.h"

namespace harley {

namespace {

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

void requirePositive(double x, const std::string& what) {
  if (!(x > 0.0) || !std::isfinite(x))
    throw ImpossibleRequest(what + ": a size must be a positive number, not " + number(x));
}

}  // namespace

std::string attractorText(const SizeAttractor& a) {
  std::ostringstream s;
  if (a.kind == SizeAttractor::Kind::Curve)
    s << "curve:" << a.curve;
  else
    s << "point:" << a.point.x << "," << a.point.y;
  s << ":" << a.sizeMin << ":" << a.distMin << ":" << a.sizeMax << ":" << a.distMax;
  return s.str();
}

void validateSizeSpec(const SizeSpec& spec) {
  if (spec.sizeMax) requirePositive(*spec.sizeMax, "--size-max");
  if (spec.sizeMin) requirePositive(*spec.sizeMin, "--size-min");
  if (spec.sizeMax && spec.sizeMin && *spec.sizeMin > *spec.sizeMax)
    throw ImpossibleRequest("--size-min " + number(*spec.sizeMin) + " is above --size-max " +
                            number(*spec.sizeMax));
  if (!(spec.grading >= 1.0) || !std::isfinite(spec.grading))
    throw ImpossibleRequest("--grading " + number(spec.grading) +
                            ": the ratio must be at least 1 (1 keeps the size constant)");
  for (const SizeAttractor& a : spec.attractors) {
    const std::string what = "--attractor " + attractorText(a);
    requirePositive(a.sizeMin, what + " (HMIN)");
    requirePositive(a.sizeMax, what + " (HMAX)");
    if (!(a.distMin >= 0.0) || !std::isfinite(a.distMin))
      throw ImpossibleRequest(what + ": the distance D1 must be 0 or more");
    if (!(a.distMax >= a.distMin) || !std::isfinite(a.distMax))
      throw ImpossibleRequest(what + ": the distance D2 must be at least D1");
    if (a.kind == SizeAttractor::Kind::Curve && a.curve == 0)
      throw ImpossibleRequest(what + ": curves are numbered from 1");
  }
  for (const SizeBox& b : spec.boxes) {
    std::ostringstream s;
    s << "--size-box " << b.x0 << "," << b.y0 << "," << b.x1 << "," << b.y1 << ":" << b.size << ":"
      << b.width;
    requirePositive(b.size, s.str());
    if (!(b.x1 > b.x0) || !(b.y1 > b.y0))
      throw ImpossibleRequest(s.str() + ": the box needs X0 < X1 and Y0 < Y1");
    if (!(b.width >= 0.0) || !std::isfinite(b.width))
      throw ImpossibleRequest(s.str() + ": the transition width must be 0 or more");
  }
}

}  // namespace harley
