#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "quality/CellQuality.h"
#include "refine/RefinementMeasure.h"
#include "util/Errors.h"

namespace harley {

double AspectRatioMeasure::badness(const Mesh& mesh, TriangleId t) const {
  const Triangle& T = mesh.triangle(t);
  return aspectRatio(mesh.point(T.v[0]), mesh.point(T.v[1]), mesh.point(T.v[2]));
}

double AspectRatioMeasure::threshold() const {
  return target_ > 0.0 ? target_ : -std::numeric_limits<double>::infinity();
}

void AspectRatioMeasure::validate() const {
  if (target_ > 0.0 && target_ < 1.0)
    throw ImpossibleRequest("an aspect ratio below 1 is impossible (1 is the equilateral triangle)");
}

double MinAngleMeasure::badness(const Mesh& mesh, TriangleId t) const {
  const Triangle& T = mesh.triangle(t);
  const Point2 &a = mesh.point(T.v[0]), &b = mesh.point(T.v[1]), &c = mesh.point(T.v[2]);
  const double la = (b.x - c.x) * (b.x - c.x) + (b.y - c.y) * (b.y - c.y);
  const double lb = (c.x - a.x) * (c.x - a.x) + (c.y - a.y) * (c.y - a.y);
  const double lc = (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y);
  const double twiceArea = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if (!(twiceArea > 0.0)) return std::numeric_limits<double>::infinity();
  // R^2 = la lb lc / (16 K^2) = la lb lc / (4 twiceArea^2); divided by the shortest squared side.
  const double shortest = std::min({la, lb, lc});
  return la * lb * lc / (4.0 * twiceArea * twiceArea * shortest);
}

double MinAngleMeasure::threshold() const {
  if (!(target_ > 0.0)) return -std::numeric_limits<double>::infinity();
  const double s = std::sin(target_ * std::numbers::pi / 180.0);
  return 1.0 / (4.0 * s * s);
}

double MinAngleMeasure::displayValue(double badness) const {
  return std::asin(std::min(1.0, 1.0 / (2.0 * std::sqrt(badness)))) * 180.0 / std::numbers::pi;
}

void MinAngleMeasure::validate() const {
  if (target_ >= 60.0) throw ImpossibleRequest("a minimum angle of 60 degrees or more is impossible");
}

}  // namespace harley
