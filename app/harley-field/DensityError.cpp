#include "DensityError.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "mesh/GridConversion.h"

namespace harley::fields {

double l1DensityError(const Grid& grid, std::span<const Conserved> values,
                      const std::function<double(Point2)>& exactDensity, int subdivisions) {
  if (values.size() != grid.points.size())
    throw std::invalid_argument("the solution has " + std::to_string(values.size()) + " points, the grid " +
                                std::to_string(grid.points.size()));
  const int n = subdivisions;
  double total = 0.0;
  for (const auto& c : gridCellCorners(grid)) {
    const Point2 a = grid.points[c[0]], b = grid.points[c[1]], d = grid.points[c[2]];
    const double ra = values[c[0]].rho, rb = values[c[1]].rho, rd = values[c[2]].rho;
    const double area = std::abs((b.x - a.x) * (d.y - a.y) - (d.x - a.x) * (b.y - a.y)) / 2;
    // The point of barycentric weights (1 - s - t, s, t) and the interpolated density there.
    const auto error = [&](double s, double t) {
      const Point2 p{a.x + s * (b.x - a.x) + t * (d.x - a.x), a.y + s * (b.y - a.y) + t * (d.y - a.y)};
      return std::abs((1 - s - t) * ra + s * rb + t * rd - exactDensity(p));
    };
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        sum += error((i + 1.0 / 3) / n, (j + 1.0 / 3) / n);  // the sub-triangle pointing as the cell
        if (i + j < n - 1) sum += error((i + 2.0 / 3) / n, (j + 2.0 / 3) / n);  // the one turned over
      }
    total += sum * area / (double(n) * n);
  }
  return total;
}

}  // namespace harley::fields
