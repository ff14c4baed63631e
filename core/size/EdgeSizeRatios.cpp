#include "size/EdgeSizeRatios.h"

#include <cmath>

namespace harley {

EdgeSizeRatios edgeSizeRatios(const Mesh& mesh, const SizeField& field) {
  EdgeSizeRatios out;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    const Triangle& tri = mesh.triangle(t);
    for (int i = 0; i < 3; ++i) {
      const TriangleId across = tri.n[i];
      // Between two cells, the edge is the lower-numbered one's.
      if (across != kNoId && mesh.isCell(across) && across < t) continue;
      const Point2 a = mesh.point(tri.v[(i + 1) % 3]), b = mesh.point(tri.v[(i + 2) % 3]);
      const double h = field.sizeAt({(a.x + b.x) / 2, (a.y + b.y) / 2});
      const double ratio = std::hypot(b.x - a.x, b.y - a.y) / h;
      out.ratios.push_back(ratio);
      if (ratio >= kSizeWindowLow && ratio <= kSizeWindowHigh) ++out.within;
    }
  }
  return out;
}

}  // namespace harley
