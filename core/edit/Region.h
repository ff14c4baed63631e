#pragma once
/// \file Region.h
/// The region an edit of many cells works on (refinement or smoothing of a region): an axis-aligned box or
/// a lasso polygon, in the model's coordinates.

#include <string>
#include <vector>

#include "geometry/Point.h"
#include "mesh/Mesh.h"

namespace harley {

class Region {
 public:
  /// The closed box [lo.x, hi.x] x [lo.y, hi.y].
  static Region box(const Point2& lo, const Point2& hi);
  /// The inside of a closed polygon (a lasso), its points in order (either orientation, not repeated at the
  /// end). It need not be simple: a point is inside when a ray from it crosses the polygon an odd number of
  /// times (exact orientation tests); points on the polygon itself may count either way.
  static Region polygon(std::vector<Point2> points);

  bool isBox() const { return box_; }
  const std::vector<Point2>& points() const { return points_; }  ///< the box's two corners, or the lasso

  /// Empty when the region is usable; else what is wrong with it, for the user.
  std::string problem() const;
  bool contains(const Point2& p) const;
  /// A cell is in the region when its centroid is.
  bool containsCell(const Mesh& mesh, TriangleId t) const;

 private:
  bool box_ = true;
  std::vector<Point2> points_;
  Point2 lo_, hi_;  // bounding box
};

}  // namespace harley
