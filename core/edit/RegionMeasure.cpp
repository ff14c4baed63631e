#include "edit/RegionMeasure.h"

#include <algorithm>

namespace harley {

double worstBadness(const Mesh& mesh, const RefinementMeasure& measure) {
  double worst = -std::numeric_limits<double>::infinity();
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
    if (mesh.isCell(t)) worst = std::max(worst, measure.badness(mesh, t));
  return worst;
}

double worstBadnessIn(const Mesh& mesh, const RefinementMeasure& measure, const Region& region) {
  double worst = -std::numeric_limits<double>::infinity();
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
    if (mesh.isCell(t) && region.containsCell(mesh, t)) worst = std::max(worst, measure.badness(mesh, t));
  return worst;
}

RegionMeasure::RegionMeasure(const RefinementMeasure& inner, const Region& region, double outsideLimit)
    : inner_(inner), region_(region), outsideLimit_(std::max(outsideLimit, inner.threshold())) {}

double RegionMeasure::badness(const Mesh& mesh, TriangleId t) const {
  const double b = inner_.badness(mesh, t);
  if (region_.containsCell(mesh, t) || b > outsideLimit_) return b;
  return -std::numeric_limits<double>::infinity();
}

}  // namespace harley
