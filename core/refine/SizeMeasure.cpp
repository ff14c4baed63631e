#include "refine/SizeMeasure.h"

#include <algorithm>
#include <limits>

namespace harley {

double longestEdgeInMetric(const Mesh& mesh, TriangleId t, const SizeField& field) {
  const Triangle& T = mesh.triangle(t);
  const Point2 &a = mesh.point(T.v[0]), &b = mesh.point(T.v[1]), &c = mesh.point(T.v[2]);
  const LocalMetric m = field.metricAt({(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0});
  return std::max(
      {m.length(b.x - a.x, b.y - a.y), m.length(c.x - b.x, c.y - b.y), m.length(a.x - c.x, a.y - c.y)});
}

SizeMeasure::SizeMeasure(std::shared_ptr<const SizeField> field,
                         std::shared_ptr<const RefinementMeasure> shape)
    : field_(std::move(field)), shape_(std::move(shape)) {
  if (shape_ && !shape_->hasTarget()) shape_.reset();
}

double SizeMeasure::sizeRatio(const Mesh& mesh, TriangleId t) const {
  return longestEdgeInMetric(mesh, t, *field_) / kSizeTolerance;
}

double SizeMeasure::badness(const Mesh& mesh, TriangleId t) const {
  const double size = sizeRatio(mesh, t);
  if (!shape_) return size;
  return std::max(size, shape_->badness(mesh, t) / shape_->threshold());
}

bool SizeMeasure::badOnlyByShape(const Mesh& mesh, TriangleId t) const {
  return shape_ && !(sizeRatio(mesh, t) > 1.0);
}

void SizeMeasure::validate() const {
  if (shape_) shape_->validate();
}

}  // namespace harley
