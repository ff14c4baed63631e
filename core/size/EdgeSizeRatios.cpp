#include "size/EdgeSizeRatios.h"

#include <cmath>

namespace harley {

namespace {

// Every cell's edges as edgeSizeRatios counts them; nothing once `stop` (when given) is set.
std::optional<EdgeSizeRatios> ratiosUnlessStopped(const Mesh& mesh, const SizeField& field,
                                                  const std::atomic<bool>* stop) {
  constexpr TriangleId kPollEvery = 4096;
  EdgeSizeRatios out;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (stop && t % kPollEvery == 0 && stop->load(std::memory_order_relaxed)) return std::nullopt;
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

}  // namespace

EdgeSizeRatios edgeSizeRatios(const Mesh& mesh, const SizeField& field) {
  return *ratiosUnlessStopped(mesh, field, nullptr);
}

std::optional<EdgeSizeRatios> edgeSizeRatios(const Mesh& mesh, const SizeField& field,
                                             const std::atomic<bool>& stop) {
  return ratiosUnlessStopped(mesh, field, &stop);
}

}  // namespace harley
