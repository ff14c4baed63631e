#include "edit/Region.h"

#include <algorithm>
#include <cmath>

#include "domain/CurveValidation.h"

namespace harley {

Region Region::box(const Point2& lo, const Point2& hi) {
  Region r;
  r.box_ = true;
  r.points_ = {lo, hi};
  r.lo_ = lo;
  r.hi_ = hi;
  return r;
}

Region Region::polygon(std::vector<Point2> points) {
  Region r;
  r.box_ = false;
  r.points_ = std::move(points);
  if (!r.points_.empty()) {
    r.lo_ = r.hi_ = r.points_.front();
    for (const Point2& p : r.points_) {
      r.lo_ = {std::min(r.lo_.x, p.x), std::min(r.lo_.y, p.y)};
      r.hi_ = {std::max(r.hi_.x, p.x), std::max(r.hi_.y, p.y)};
    }
  }
  return r;
}

std::string Region::problem() const {
  for (const Point2& p : points_)
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      return "the region has a coordinate that is not a finite number";
  if (box_) {
    if (!(lo_.x <= hi_.x && lo_.y <= hi_.y))
      return "the box's lower corner is above or right of its upper corner";
    return {};
  }
  if (points_.size() < 3) return "a lasso needs at least 3 points";
  return {};
}

bool Region::contains(const Point2& p) const {
  if (p.x < lo_.x || p.x > hi_.x || p.y < lo_.y || p.y > hi_.y) return false;
  if (box_) return true;
  return pointInPolygon(p, points_);
}

bool Region::containsCell(const Mesh& mesh, TriangleId t) const {
  const Triangle& T = mesh.triangle(t);
  const Point2 &a = mesh.point(T.v[0]), &b = mesh.point(T.v[1]), &c = mesh.point(T.v[2]);
  return contains({(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0});
}

}  // namespace harley
