#pragma once
/// \file SpatialSort.h
/// Insertion orders that keep the walk from one inserted point to the next short.

#include <cstdint>
#include <span>
#include <vector>

#include "geometry/Point.h"

namespace harley {

/// Sorts `indices` (into `points`) along a Hilbert curve whose cells are split at the median of the points
/// they hold, not at fixed coordinates, so it adapts to any distribution (clusters, 1e-12..1e12 spreads).
void hilbertSort(std::span<const Point2> points, std::span<std::uint32_t> indices);

/// A biased randomised insertion order (BRIO): the indices are shuffled, split into rounds of geometrically
/// growing size (each round 1/ratio times the previous), and each round is Hilbert-sorted. Randomness
/// between rounds protects against adversarial orders; the sort within a round keeps walks short.
/// Deterministic for a given seed.
std::vector<std::uint32_t> brioOrder(std::span<const Point2> points, std::uint64_t seed = 0x5eed);

}  // namespace harley
