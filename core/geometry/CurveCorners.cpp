#include "geometry/CurveCorners.h"

#include <cmath>
#include <numbers>

namespace harley {

double domainAngle(const Point2& u, const Point2& v, const Point2& w) {
  double angle = std::atan2(u.y - v.y, u.x - v.x) - std::atan2(w.y - v.y, w.x - v.x);
  while (angle <= 0) angle += 2 * std::numbers::pi;
  while (angle > 2 * std::numbers::pi) angle -= 2 * std::numbers::pi;
  return angle * 180.0 / std::numbers::pi;
}

std::vector<double> turningAngles(const std::vector<Point2>& curve) {
  const std::size_t n = curve.size();
  std::vector<double> turning(n, 0.0);
  for (std::size_t i = 0; i < n && n >= 3; ++i)
    turning[i] = std::abs(180.0 - domainAngle(curve[(i + n - 1) % n], curve[i], curve[(i + 1) % n]));
  return turning;
}

std::vector<bool> findCorners(const std::vector<Point2>& curve, double cornerAngle) {
  const std::vector<double> turning = turningAngles(curve);
  std::vector<bool> corner(turning.size());
  for (std::size_t i = 0; i < turning.size(); ++i) corner[i] = turning[i] > cornerAngle;
  return corner;
}

}  // namespace harley
