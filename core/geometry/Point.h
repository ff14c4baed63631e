#pragma once
/// \file Point.h
/// The 2-D point type used throughout the engine.

namespace harley {

/// A point of the plane. Plain aggregate: the engine stores millions of them in flat arrays.
struct Point2 {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Point2&, const Point2&) = default;
};

}  // namespace harley
