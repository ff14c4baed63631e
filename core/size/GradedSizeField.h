#pragma once
/// \file GradedSizeField.h
/// The size field refinement reads: sizes at the nodes of a uniform background grid, graded, and
/// interpolated linearly on the grid's triangles (each square cut along its diagonal from (i+1, j) to
/// (i, j+1)); a point outside the grid takes the size at the nearest point of the grid.
///
/// Gradation (the ratio R, g = R - 1). The node sizes v are replaced by
///     w_i = min over nodes j of ( v_j + c * (|I_i - I_j| + |J_i - J_j|) ),   c = g * s / sqrt(2),
/// s the grid spacing, (I, J) a node's indices: the largest node sizes at most v that change by at most c
/// from a node to its neighbour along a row or column. It is computed exactly by four sweeps, forward and
/// backward along every row and then along every column (a minimum of cones in the L1 step metric is
/// separable, and in one dimension the two sweeps give it exactly); so the grading is a Dijkstra-like sweep
/// over the grid in linear time.
///
/// The bound enforced: for ALL points p, q of the plane, |h(q) - h(p)| <= g |p - q| (to rounding: within
/// 1e-12 of the sizes). Proof: on each grid triangle h is linear and its gradient's components are
/// differences of neighbouring node sizes over s, each at most c / s = g / sqrt(2), so |grad h| <= g; h is
/// continuous over the convex grid rectangle, hence g-Lipschitz along any segment in it; outside the grid h
/// is h at the projection onto the rectangle, which is 1-Lipschitz. So cells of size h side by side, at
/// about h apart, differ in size by at most a factor R. Grading only lowers sizes: w <= v at every node.

#include <cstddef>
#include <vector>

#include "size/SizeField.h"

namespace harley {

/// The background grid: nx * ny nodes, node (i, j) at (x0 + i s, y0 + j s), row by row.
struct SizeGrid {
  double x0 = 0.0, y0 = 0.0, spacing = 1.0;
  int nx = 2, ny = 2;
  std::size_t nodeCount() const { return std::size_t(nx) * std::size_t(ny); }
  Point2 node(int i, int j) const { return {x0 + i * spacing, y0 + j * spacing}; }
};

/// Lowers `sizes` (one per node of `grid`, row by row) to the graded sizes w above, for the ratio `ratio`.
void gradeNodeSizes(const SizeGrid& grid, double ratio, std::vector<double>& sizes);

class GradedSizeField final : public SizeField {
 public:
  /// Grades `nodeSizes` (positive, one per node) by `ratio` (>= 1).
  GradedSizeField(const SizeGrid& grid, std::vector<double> nodeSizes, double ratio);

  double sizeAt(const Point2& p) const override;
  double ratio() const { return ratio_; }
  double smallest() const { return smallest_; }
  double largest() const { return largest_; }
  const SizeGrid& grid() const { return grid_; }
  const std::vector<double>& nodeSizes() const { return sizes_; }

 private:
  SizeGrid grid_;
  std::vector<double> sizes_;
  double ratio_;
  double smallest_ = 0.0, largest_ = 0.0;
};

}  // namespace harley
