#pragma once
/// \file CurveSpline.h
/// The smooth curve HARLEY refines boundaries on (manual 2.1.5: new boundary points are placed on "monotone
/// cubic Hermite spline interpolants of bounding curves"), so that refinement follows the true shape of,
/// say, an airfoil rather than the polygon of its input points.

#include <cstddef>
#include <vector>

#include "geometry/Point.h"

namespace harley {

/// A closed, piecewise-cubic curve through a boundary curve's points. x(s) and y(s) are separate monotone
/// cubic Hermite interpolants of the points against cumulative chord length s, periodic (the last point
/// connects to the first).
///
/// The slope at each point is, per coordinate, the derivative of the parabola through it and its two
/// neighbours, limited in Fritsch–Carlson's way: zero where that coordinate has a local extremum (or a flat
/// neighbouring piece) and at most three times the smaller neighbouring secant slope otherwise. Hence:
///  - every piece is monotone in x and in y, so it stays inside the bounding box of its two end points (no
///    overshoot; no loop within a piece, even at a sharp trailing edge);
///  - the curve is C1 in s at the data points (one slope per point, shared by both pieces);
///  - a run of collinear points gives straight pieces: a piece whose two end points and two outer
///    neighbours are collinear (and in order) lies on their line, up to rounding;
///  - away from extrema the slopes are second-order accurate, so smooth shapes are reproduced to high
///    order. At a coordinate's extremum between two points the curve is flattened to the data (that is the
///    price of never overshooting).
/// Note that the construction is per coordinate, so it is not rotation invariant: a corner whose sides are
/// axis-parallel stays sharp and its sides straight, but the pieces next to a tilted corner bow (inside
/// their bounding boxes).
///
/// Pieces are numbered by their first point: piece i runs from point i to point (i + 1) mod n, with a local
/// parameter t in [0, 1] (t = 0 and t = 1 are the data points exactly).
class CurveSpline {
 public:
  /// \param closedCurve the curve's points in order, without repeating the first at the end. Throws
  ///        std::invalid_argument for fewer than 3 points, a non-finite coordinate, or two consecutive
  ///        equal points (the last and the first count as consecutive).
  explicit CurveSpline(std::vector<Point2> closedCurve);

  /// The number of pieces, which (the curve being closed) is the number of points.
  std::size_t segmentCount() const { return points_.size(); }
  /// The curve's points, as given.
  const std::vector<Point2>& points() const { return points_; }

  /// The point at parameter t of piece `segment` (from point `segment` to point `segment + 1` mod n).
  /// Throws std::out_of_range if segment >= segmentCount() or t is not in [0, 1].
  Point2 pointOn(std::size_t segment, double t) const;

  /// The parameter in [t0, t1] of piece `segment` at which the chords to pointOn(segment, t0) and
  /// pointOn(segment, t1) are equally long (found by bisection; an approximation to the arc-length middle).
  /// Refinement that splits a piece repeatedly keeps these parameters, so that every split point lies on
  /// the same cubic. Throws std::out_of_range unless 0 <= t0 <= t1 <= 1 (and segment is valid).
  double splitParameter(std::size_t segment, double t0, double t1) const;

  /// pointOn(segment, splitParameter(segment, t0, t1)): the point that splits the sub-piece [t0, t1].
  Point2 pointOnSubsegment(std::size_t segment, double t0, double t1) const;

  /// The point that splits the whole piece in the middle: pointOnSubsegment(segment, 0, 1). This is what
  /// refinement puts on the boundary when it splits a boundary segment.
  Point2 midpoint(std::size_t segment) const { return pointOnSubsegment(segment, 0.0, 1.0); }

 private:
  std::vector<Point2> points_;
  std::vector<double> chord_;  ///< chord_[i] = |points_[i+1] - points_[i]|: the length of piece i in s.
  std::vector<Point2> slope_;  ///< slope_[i] = (dx/ds, dy/ds) at points_[i], shared by pieces i-1 and i.
};

}  // namespace harley
