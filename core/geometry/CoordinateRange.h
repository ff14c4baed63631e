#pragma once
/// \file CoordinateRange.h
/// The coordinates the engine decides exactly. The predicates (orient2d, incircle) are exact only while
/// no product in their expansions overflows or underflows; incircle is of degree 4 in coordinate
/// differences, and a difference of two coordinates can be as small as one unit in the last place of the
/// smaller. Keeping every coordinate 0 or between 1e-40 and 1e40 in magnitude keeps every such product
/// and its rounding error between about 1e-240 and 1e165, far from both ends of double precision (the
/// angle predicates scale their legs and need no more). Far beyond any real geometry: the readers refuse
/// a coordinate outside it with a message, rather than let a predicate answer wrongly.

#include <cmath>

namespace harley {

inline constexpr double kLargestCoordinate = 1e40;
inline constexpr double kSmallestCoordinate = 1e-40;

/// 0, or a finite value whose magnitude lies in [kSmallestCoordinate, kLargestCoordinate].
inline bool isDecidableCoordinate(double v) {
  const double a = std::abs(v);
  return a == 0.0 || (a >= kSmallestCoordinate && a <= kLargestCoordinate);
}

}  // namespace harley
