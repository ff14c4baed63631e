#pragma once
/// \file SegmentDistance.h
/// The distance from a point to the nearest of a set of segments (a point is a segment of length 0), for the
/// size field's attractors (SizeParts.h). The segments are kept in a uniform grid of buckets over their
/// bounding box; a query looks at the buckets in rings round the point, nearest first, and stops as soon as
/// the ring is farther than the best distance found or than the caller's limit. So a query costs the
/// segments near the point, not all of them, and a point beyond the limit (the attractor's DistMax, where its
/// size no longer changes) costs the buckets within the limit at most.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/Point.h"

namespace harley {

class SegmentDistance {
 public:
  struct Segment {
    Point2 a, b;
  };
  /// `queryScale`: the distance up to which queries are usually asked (their limit), or 0. Buckets are at
  /// least an eighth of it wide, so that a query costs at most a few hundred buckets, whatever the segments'
  /// lengths.
  explicit SegmentDistance(std::vector<Segment> segments, double queryScale = 0.0);

  /// min(distance from p to the nearest segment, limit); +infinity without segments and limit.
  double distance(const Point2& p, double limit) const;
  std::size_t segmentCount() const { return segments_.size(); }

 private:
  double squaredToSegment(const Point2& p, const Segment& s) const;
  std::vector<Segment> segments_;
  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_;  // per bucket, its first entry in items_ (CSR), nx_*ny_ + 1
  std::vector<std::uint32_t> items_;  // segment ids, bucket by bucket
};

}  // namespace harley
