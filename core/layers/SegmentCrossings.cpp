#include "layers/SegmentCrossings.h"

#include <algorithm>
#include <cmath>

#include "geometry/Predicates.h"

namespace harley {

namespace {

// Collinear p, q, r: whether r lies within p-q's bounding box (so on the closed segment).
bool within(const Point2& p, const Point2& q, const Point2& r) {
  return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
         r.y <= std::max(p.y, q.y);
}

}  // namespace

bool segmentsMeet(const Point2& p, const Point2& q, const Point2& r, const Point2& s) {
  const int o1 = orient2d(p, q, r), o2 = orient2d(p, q, s);
  const int o3 = orient2d(r, s, p), o4 = orient2d(r, s, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within(p, q, r)) || (o2 == 0 && within(p, q, s)) || (o3 == 0 && within(r, s, p)) ||
         (o4 == 0 && within(r, s, q));
}

std::vector<std::pair<std::size_t, std::size_t>> crossingPairs(const std::vector<CrossingSegment>& segments) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  std::size_t owned = 0;
  for (const CrossingSegment& s : segments) {
    if (s.owner == kNoOwner) continue;
    ++owned;
    x0 = std::min({x0, s.a.x, s.b.x});
    x1 = std::max({x1, s.a.x, s.b.x});
    y0 = std::min({y0, s.a.y, s.b.y});
    y1 = std::max({y1, s.a.y, s.b.y});
  }
  if (owned == 0) return {};
  // About one owned segment per bucket, at most 2048 buckets a side.
  const double w = std::max(x1 - x0, 1e-300), h = std::max(y1 - y0, 1e-300);
  const double cell = std::max(std::sqrt(w * h / static_cast<double>(owned)), std::max(w, h) / 2048.0);
  const int nx = std::max(1, static_cast<int>(std::ceil(w / cell))),
            ny = std::max(1, static_cast<int>(std::ceil(h / cell)));
  // Clamped as doubles first: a curve segment reaching the grid may end far beyond it.
  const auto column = [&](double x) {
    return static_cast<int>(std::clamp(std::floor((x - x0) / cell), 0.0, static_cast<double>(nx - 1)));
  };
  const auto row = [&](double y) {
    return static_cast<int>(std::clamp(std::floor((y - y0) / cell), 0.0, static_cast<double>(ny - 1)));
  };
  std::vector<std::vector<std::uint32_t>> buckets(static_cast<std::size_t>(nx) * ny);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const CrossingSegment& s = segments[i];
    if (std::max(s.a.x, s.b.x) < x0 || std::min(s.a.x, s.b.x) > x1 || std::max(s.a.y, s.b.y) < y0 ||
        std::min(s.a.y, s.b.y) > y1)
      continue;  // an unowned segment beyond every owned one
    const int c0 = column(std::min(s.a.x, s.b.x)), c1 = column(std::max(s.a.x, s.b.x));
    const int r0 = row(std::min(s.a.y, s.b.y)), r1 = row(std::max(s.a.y, s.b.y));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        buckets[static_cast<std::size_t>(r) * nx + c].push_back(static_cast<std::uint32_t>(i));
  }
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const std::vector<std::uint32_t>& b : buckets)
    for (std::size_t u = 0; u < b.size(); ++u)
      for (std::size_t v = u + 1; v < b.size(); ++v) {
        const CrossingSegment &s = segments[b[u]], &t = segments[b[v]];
        if (s.owner == t.owner) continue;  // one cell's edges, or two curve segments
        if (s.keyA == t.keyA || s.keyA == t.keyB || s.keyB == t.keyA || s.keyB == t.keyB) continue;
        // Bounding boxes apart (exact comparisons): the segments cannot meet.
        if (std::max(s.a.x, s.b.x) < std::min(t.a.x, t.b.x) ||
            std::max(t.a.x, t.b.x) < std::min(s.a.x, s.b.x) ||
            std::max(s.a.y, s.b.y) < std::min(t.a.y, t.b.y) ||
            std::max(t.a.y, t.b.y) < std::min(s.a.y, s.b.y))
          continue;
        if (segmentsMeet(s.a, s.b, t.a, t.b)) pairs.push_back({std::min(b[u], b[v]), std::max(b[u], b[v])});
      }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

}  // namespace harley
