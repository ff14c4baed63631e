#include "edit/DomainShape.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "geometry/Predicates.h"

namespace harley {

bool isCurveCorner(const Point2& a, const Point2& p, const Point2& b) { return orient2d(a, p, b) != 0; }

double turningDegrees(const Point2& a, const Point2& p, const Point2& b) {
  const double ux = p.x - a.x, uy = p.y - a.y, vx = b.x - p.x, vy = b.y - p.y;
  return std::abs(std::atan2(ux * vy - uy * vx, ux * vx + uy * vy)) * 180.0 / std::numbers::pi;
}

namespace {

bool strictlyInside(const Point2& a, const Point2& b, const Point2& q) {
  if (orient2d(a, b, q) != 0 || q == a || q == b) return false;
  return std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= q.y &&
         q.y <= std::max(a.y, b.y);
}

}  // namespace

std::optional<Point2> pointOnSegmentNear(const Point2& a, const Point2& b, const Point2& q) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  std::vector<Point2> tries{q};
  // The doubles next to q's x (or y), each with the other coordinate solved from the segment's line: on a
  // side whose slope has a small denominator (axis-parallel, 1:1, 1:3, ...) one of them is on it exactly.
  // A generic slanted segment passes through almost no representable point but its ends.
  constexpr int kSteps = 16;
  if (dx != 0.0) {
    double up = q.x, down = q.x;
    tries.push_back({q.x, a.y + (q.x - a.x) * dy / dx});
    for (int step = 0; step < kSteps; ++step) {
      up = std::nextafter(up, HUGE_VAL);
      down = std::nextafter(down, -HUGE_VAL);
      tries.push_back({up, a.y + (up - a.x) * dy / dx});
      tries.push_back({down, a.y + (down - a.x) * dy / dx});
    }
  }
  if (dy != 0.0) {
    double up = q.y, down = q.y;
    tries.push_back({a.x + (q.y - a.y) * dx / dy, q.y});
    for (int step = 0; step < kSteps; ++step) {
      up = std::nextafter(up, HUGE_VAL);
      down = std::nextafter(down, -HUGE_VAL);
      tries.push_back({a.x + (up - a.y) * dx / dy, up});
      tries.push_back({a.x + (down - a.y) * dx / dy, down});
    }
  }
  for (const Point2& t : tries)
    if (std::isfinite(t.x) && std::isfinite(t.y) && strictlyInside(a, b, t)) return t;
  return std::nullopt;
}

}  // namespace harley
