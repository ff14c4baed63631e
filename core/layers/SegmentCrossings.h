#pragma once
/// \file SegmentCrossings.h
/// Which of a set of segments cross or touch (closed segments, decided by exact orient2d), for the layer's
/// collision rule (LayerPlanning.h). Segments are bucketed on a uniform grid over the owned segments'
/// bounding box (segments with no owner, the curves, only where they reach it); pairs sharing an endpoint
/// (by key), pairs of one owner and pairs of unowned segments are not asked.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "geometry/Point.h"

namespace harley {

inline constexpr std::uint32_t kNoOwner = std::numeric_limits<std::uint32_t>::max();

struct CrossingSegment {
  Point2 a, b;
  std::uint64_t keyA = 0, keyB = 0;  ///< the endpoints' identities
  std::uint32_t owner = kNoOwner;
};

/// Whether the closed segments p-q and r-s have a point in common (exact).
bool segmentsMeet(const Point2& p, const Point2& q, const Point2& r, const Point2& s);

/// The pairs (i < j) of segments that meet, at least one of them owned.
std::vector<std::pair<std::size_t, std::size_t>> crossingPairs(const std::vector<CrossingSegment>& segments);

}  // namespace harley
