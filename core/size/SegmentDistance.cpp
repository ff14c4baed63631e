#include "size/SegmentDistance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace harley {

SegmentDistance::SegmentDistance(std::vector<Segment> segments, double queryScale)
    : segments_(std::move(segments)) {
  if (segments_.empty()) return;
  double x1 = -std::numeric_limits<double>::infinity(), y1 = x1;
  x0_ = y0_ = std::numeric_limits<double>::infinity();
  double total = 0.0;
  for (const Segment& s : segments_) {
    x0_ = std::min({x0_, s.a.x, s.b.x});
    y0_ = std::min({y0_, s.a.y, s.b.y});
    x1 = std::max({x1, s.a.x, s.b.x});
    y1 = std::max({y1, s.a.y, s.b.y});
    total += std::hypot(s.b.x - s.a.x, s.b.y - s.a.y);
  }
  // Buckets about as wide as the mean segment, at most about 4 per segment over the box: each segment
  // then touches a few buckets, and the buckets along a curve hold a few segments each.
  const double w = x1 - x0_, h = y1 - y0_;
  const double n = static_cast<double>(segments_.size());
  cell_ = std::max({total / n, std::sqrt(w * h / (4.0 * n)), queryScale / 8.0, 1e-300});
  if (!(cell_ * 4096.0 > std::max(w, h))) cell_ = std::max(w, h) / 4096.0;
  nx_ = std::max(1, static_cast<int>(std::ceil(w / cell_)) + 1);
  ny_ = std::max(1, static_cast<int>(std::ceil(h / cell_)) + 1);
  const auto bucketRange = [&](const Segment& s, int& i0, int& i1, int& j0, int& j1) {
    i0 = std::clamp(static_cast<int>((std::min(s.a.x, s.b.x) - x0_) / cell_), 0, nx_ - 1);
    i1 = std::clamp(static_cast<int>((std::max(s.a.x, s.b.x) - x0_) / cell_), 0, nx_ - 1);
    j0 = std::clamp(static_cast<int>((std::min(s.a.y, s.b.y) - y0_) / cell_), 0, ny_ - 1);
    j1 = std::clamp(static_cast<int>((std::max(s.a.y, s.b.y) - y0_) / cell_), 0, ny_ - 1);
  };
  // Each segment goes in every bucket its bounding box touches (a superset of those it crosses).
  start_.assign(std::size_t(nx_) * ny_ + 1, 0);
  for (const Segment& s : segments_) {
    int i0, i1, j0, j1;
    bucketRange(s, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) ++start_[std::size_t(j) * nx_ + i + 1];
  }
  for (std::size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
  items_.resize(start_.back());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::uint32_t id = 0; id < segments_.size(); ++id) {
    int i0, i1, j0, j1;
    bucketRange(segments_[id], i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) items_[fill[std::size_t(j) * nx_ + i]++] = id;
  }
}

double SegmentDistance::squaredToSegment(const Point2& p, const Segment& s) const {
  const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((p.x - s.a.x) * dx + (p.y - s.a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = p.x - (s.a.x + t * dx), ey = p.y - (s.a.y + t * dy);
  return ex * ex + ey * ey;
}

// Squared distances throughout (the coordinates' range, CoordinateRange.h, keeps the squares finite); one
// square root at the end.
double SegmentDistance::distance(const Point2& p, double limit) const {
  if (segments_.empty()) return limit;
  double best = limit * limit;
  // The bucket of p, clamped into the grid; ring r holds the buckets at Chebyshev index distance r from it.
  // A bucket's gap is the distance from p to its box: no segment in it is nearer than that.
  const double fx = (p.x - x0_) / cell_, fy = (p.y - y0_) / cell_;
  // Clamped as doubles first: a point far outside would overflow an int.
  const int ci = static_cast<int>(std::clamp(std::floor(fx), 0.0, double(nx_ - 1)));
  const int cj = static_cast<int>(std::clamp(std::floor(fy), 0.0, double(ny_ - 1)));
  const auto gapToBucket = [&](int i, int j) {
    const double bx0 = x0_ + i * cell_, by0 = y0_ + j * cell_;
    const double gx = std::max({0.0, bx0 - p.x, p.x - (bx0 + cell_)});
    const double gy = std::max({0.0, by0 - p.y, p.y - (by0 + cell_)});
    return gx * gx + gy * gy;
  };
  const int maxRing = std::max({ci, nx_ - 1 - ci, cj, ny_ - 1 - cj});
  for (int r = 0; r <= maxRing; ++r) {
    double nearestInRing = std::numeric_limits<double>::infinity();
    for (int j = cj - r; j <= cj + r; ++j) {
      if (j < 0 || j >= ny_) continue;
      const bool edgeRow = j == cj - r || j == cj + r;
      for (int i = ci - r; i <= ci + r; i += edgeRow ? 1 : 2 * r) {
        if (i >= 0 && i < nx_) {
          const double gap = gapToBucket(i, j);
          nearestInRing = std::min(nearestInRing, gap);
          if (gap < best) {
            const std::size_t b = std::size_t(j) * nx_ + i;
            for (std::uint32_t k = start_[b]; k < start_[b + 1]; ++k)
              best = std::min(best, squaredToSegment(p, segments_[items_[k]]));
          }
        }
        if (r == 0) break;
      }
    }
    // Every bucket of later rings lies beyond this ring's nearest gap (rings are nested squares round p's
    // bucket), so nothing nearer than `best` can come.
    if (nearestInRing >= best) break;
  }
  return std::min(std::sqrt(best), limit);
}

}  // namespace harley
