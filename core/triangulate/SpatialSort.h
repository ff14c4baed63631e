#pragma once
/// \file SpatialSort.h
/// Insertion orders that keep the walk from one inserted point to the next short.

#include <cstdint>
#include <span>
#include <vector>

#include "geometry/Point.h"

namespace harley {

/// Sorts `indices` (into `points`) along a Hilbert curve on a fixed grid over the points' bounding box (one
/// radix sort of the cells' keys); the points that crowd into one grid cell (a cluster inside a huge spread)
/// are then ordered among themselves by a median-split Hilbert recursion, which adapts to any distribution.
void hilbertSort(std::span<const Point2> points, std::span<std::uint32_t> indices);

/// A biased randomised insertion order (BRIO): each point draws its round at random (the last round with
/// probability 7/8, each earlier one 1/8 as likely as the next), and the rounds follow one another, each in
/// the order of the Hilbert grid's cells. Randomness between rounds protects against adversarial orders;
/// the curve within a round keeps walks short. Deterministic for a given seed.
std::vector<std::uint32_t> brioOrder(std::span<const Point2> points, std::uint64_t seed = 0x5eed);

}  // namespace harley
