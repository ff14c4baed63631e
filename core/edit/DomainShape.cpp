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
  if (dx != 0.0) tries.push_back({q.x, a.y + (q.x - a.x) * dy / dx});
  if (dy != 0.0) tries.push_back({a.x + (q.y - a.y) * dx / dy, q.y});
  const std::size_t base = tries.size();
  for (std::size_t i = 0; i < base; ++i) {
    // The representable neighbours of each try, a few ulps either way in the coordinate that was solved.
    Point2 up = tries[i], down = tries[i];
    for (int step = 0; step < 4; ++step) {
      up = {std::nextafter(up.x, HUGE_VAL), up.y};
      down = {std::nextafter(down.x, -HUGE_VAL), down.y};
      tries.push_back(up);
      tries.push_back(down);
    }
    up = down = tries[i];
    for (int step = 0; step < 4; ++step) {
      up = {up.x, std::nextafter(up.y, HUGE_VAL)};
      down = {down.x, std::nextafter(down.y, -HUGE_VAL)};
      tries.push_back(up);
      tries.push_back(down);
    }
  }
  for (const Point2& t : tries)
    if (std::isfinite(t.x) && std::isfinite(t.y) && strictlyInside(a, b, t)) return t;
  return std::nullopt;
}

}  // namespace harley
