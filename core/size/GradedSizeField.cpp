#include "size/GradedSizeField.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace harley {

namespace {

// In place along one line of n values `stride` apart: v_k = min over l of (v_l + c |k - l|), exactly
// (forward, each value at most its predecessor's + c; backward, at most its successor's + c).
void sweepLine(double* v, int n, std::ptrdiff_t stride, double c) {
  for (int k = 1; k < n; ++k) v[k * stride] = std::min(v[k * stride], v[(k - 1) * stride] + c);
  for (int k = n - 2; k >= 0; --k) v[k * stride] = std::min(v[k * stride], v[(k + 1) * stride] + c);
}

}  // namespace

void gradeNodeSizes(const SizeGrid& grid, double ratio, std::vector<double>& sizes) {
  if (sizes.size() != grid.nodeCount()) throw std::logic_error("gradeNodeSizes: one size per node");
  const double c = (ratio - 1.0) * grid.spacing / std::sqrt(2.0);
  for (int j = 0; j < grid.ny; ++j) sweepLine(sizes.data() + std::size_t(j) * grid.nx, grid.nx, 1, c);
  for (int i = 0; i < grid.nx; ++i) sweepLine(sizes.data() + i, grid.ny, grid.nx, c);
}

GradedSizeField::GradedSizeField(const SizeGrid& grid, std::vector<double> nodeSizes, double ratio)
    : grid_(grid), sizes_(std::move(nodeSizes)), ratio_(ratio) {
  if (grid_.nx < 2 || grid_.ny < 2 || !(grid_.spacing > 0.0))
    throw std::logic_error("GradedSizeField: a grid of at least 2 x 2 nodes");
  gradeNodeSizes(grid_, ratio_, sizes_);
  const auto [lo, hi] = std::minmax_element(sizes_.begin(), sizes_.end());
  smallest_ = *lo;
  largest_ = *hi;
}

double GradedSizeField::sizeAt(const Point2& p) const {
  // Into the grid rectangle (the nearest point of it), then the triangle of the square holding the point.
  const double fx = std::clamp((p.x - grid_.x0) / grid_.spacing, 0.0, double(grid_.nx - 1));
  const double fy = std::clamp((p.y - grid_.y0) / grid_.spacing, 0.0, double(grid_.ny - 1));
  const int i = std::min(static_cast<int>(fx), grid_.nx - 2);
  const int j = std::min(static_cast<int>(fy), grid_.ny - 2);
  const double u = fx - i, v = fy - j;
  const double* row = sizes_.data() + std::size_t(j) * grid_.nx + i;
  const double h00 = row[0], h10 = row[1], h01 = row[grid_.nx], h11 = row[grid_.nx + 1];
  if (u + v <= 1.0) return h00 + u * (h10 - h00) + v * (h01 - h00);
  return h11 + (1.0 - u) * (h01 - h11) + (1.0 - v) * (h10 - h11);
}

}  // namespace harley
