#include "geometry/CurveCorners.h"

#include <cmath>
#include <numbers>

namespace harley {

std::vector<double> turningAngles(const std::vector<Point2>& curve) {
  const std::size_t n = curve.size();
  std::vector<double> turning(n, 0.0);
  for (std::size_t i = 0; i < n && n >= 3; ++i) {
    const Point2& u = curve[(i + n - 1) % n];
    const Point2& v = curve[i];
    const Point2& w = curve[(i + 1) % n];
    const double ix = v.x - u.x, iy = v.y - u.y, ox = w.x - v.x, oy = w.y - v.y;
    // atan2(|cross|, dot) is accurate at both ends of the range, unlike an arccos.
    turning[i] = std::atan2(std::abs(ix * oy - iy * ox), ix * ox + iy * oy) * 180.0 / std::numbers::pi;
  }
  return turning;
}

std::vector<bool> findCorners(const std::vector<Point2>& curve, double cornerAngle) {
  const std::vector<double> turning = turningAngles(curve);
  std::vector<bool> corner(turning.size());
  for (std::size_t i = 0; i < turning.size(); ++i) corner[i] = turning[i] > cornerAngle;
  return corner;
}

}  // namespace harley
