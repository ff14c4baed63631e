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

void validateSizeSpecCurves(const SizeSpec& spec, std::size_t curveCount) {
  for (const SizeAttractor& a : spec.attractors)
    if (a.kind == SizeAttractor::Kind::Curve && a.curve > curveCount)
      throw ImpossibleRequest("--attractor " + attractorText(a) + ": there is no curve " +
                              std::to_string(a.curve) + " (the input has " + std::to_string(curveCount) +
                              " curves)");
}

std::string curveSpacingText(const CurveSpacing& c) {
  std::ostringstream s;
  s << c.curve << ":";
  if (c.kind == CurveSpacing::Kind::Uniform)
    s << c.spacing;
  else
    s << "curvature:" << c.pointsPerRadian;
  return s.str();
}

double sizeForArea(double maxArea) { return std::sqrt(4.0 * maxArea / std::sqrt(3.0)) / 1.4; }

std::string discText(const SizeDisc& d) {
  std::ostringstream s;
  s << d.x << "," << d.y << "," << d.radius << ":" << d.size << ":" << d.width;
  return s.str();
}

void validateSizeSpec(const SizeSpec& spec) {
  if (spec.sizeMax) requirePositive(*spec.sizeMax, "--size-max");
  if (spec.sizeMin) requirePositive(*spec.sizeMin, "--size-min");
  if (spec.sizeMax && spec.sizeMin && *spec.sizeMin > *spec.sizeMax)
    throw ImpossibleRequest("--size-min " + number(*spec.sizeMin) + " is above --size-max " +
                            number(*spec.sizeMax));
  if (spec.smoothingSweeps && (*spec.smoothingSweeps < 0 || *spec.smoothingSweeps > kMaxSizeSmoothingSweeps))
    throw ImpossibleRequest("--size-smoothing " + std::to_string(*spec.smoothingSweeps) +
                            ": the sweeps are a whole number from 0 (none) to " +
                            std::to_string(kMaxSizeSmoothingSweeps));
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
  for (const SizeRegion& r : spec.areaRegions)
    if (!(r.maxArea > 0.0) || !std::isfinite(r.maxArea))
      throw InputError(r.file, r.line,
                       "a region's maximum area must be a positive number, not " + number(r.maxArea));
  for (const SizeDisc& d : spec.discs) {
    const std::string what = "--size-disc " + discText(d);
    requirePositive(d.size, what);
    if (!(d.radius >= 0.0) || !std::isfinite(d.radius))
      throw ImpossibleRequest(what + ": the radius R must be 0 or more");
    if (!(d.width >= 0.0) || !std::isfinite(d.width))
      throw ImpossibleRequest(what + ": the transition width must be 0 or more");
  }
}

}  // namespace harley
