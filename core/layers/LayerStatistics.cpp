#include "layers/LayerStatistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace harley {

namespace {

double length(const Point2& a, const Point2& b) { return std::hypot(b.x - a.x, b.y - a.y); }

// The largest angle of a triangle, in degrees: the one opposite its longest side, by the law of cosines.
double largestAngleOf(const Point2& a, const Point2& b, const Point2& c) {
  double s[3] = {length(b, c), length(c, a), length(a, b)};
  std::sort(s, s + 3);
  const double cosine = (s[0] * s[0] + s[1] * s[1] - s[2] * s[2]) / (2 * s[0] * s[1]);
  return std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

}  // namespace

LayerStatistics layerStatistics(const Mesh& mesh,
                                const std::vector<std::vector<std::vector<VertexId>>>& vertexOf,
                                const LayerCells& cells) {
  LayerStatistics s;
  double hMin = std::numeric_limits<double>::infinity(), hMax = 0.0;
  double rMin = std::numeric_limits<double>::infinity(), rMax = 0.0;
  for (const auto& wall : vertexOf)
    for (const std::vector<VertexId>& column : wall) {
      if (column.size() < 2) continue;
      const double h = length(mesh.point(column[0]), mesh.point(column[1]));
      hMin = std::min(hMin, h);
      hMax = std::max(hMax, h);
      for (std::size_t j = 2; j < column.size(); ++j) {
        const double r = length(mesh.point(column[j - 1]), mesh.point(column[j])) /
                         length(mesh.point(column[j - 2]), mesh.point(column[j - 1]));
        rMin = std::min(rMin, r);
        rMax = std::max(rMax, r);
      }
    }
  if (hMax > 0.0) {
    s.firstHeightMin = hMin;
    s.firstHeightMax = hMax;
  }
  if (rMax > 0.0) {
    s.growthMin = rMin;
    s.growthMax = rMax;
  }
  std::vector<double> angles;
  angles.reserve(cells.cells.size());
  for (const std::array<VertexId, 3>& c : cells.cells)
    angles.push_back(largestAngleOf(mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2])));
  s.cells = angles.size();
  if (!angles.empty()) {
    std::sort(angles.begin(), angles.end());
    s.largestAngle = angles.back();
    s.largestAngle99 = angles[static_cast<std::size_t>(0.99 * static_cast<double>(angles.size() - 1))];
  }
  return s;
}

}  // namespace harley
