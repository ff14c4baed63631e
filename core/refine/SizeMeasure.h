#pragma once
/// \file SizeMeasure.h
/// Refinement to a size field (issue 19): a cell is refined while its longest edge, measured in the field's
/// metric at its centroid, exceeds kSizeTolerance: for an isotropic field, while
///     longest edge > kSizeTolerance * h(centroid).
/// Optionally together with a shape measure (a minimum angle or an aspect ratio): then a cell is refined
/// while either is unmet, and its badness is the larger of the two ratios, each 1 at its target:
///     badness = max(longest edge in the metric / kSizeTolerance, shape badness / shape threshold).
/// So size AND shape are one measure of the one loop (Refinement.h), and a cell limit stops it as any other.
///
/// An anisotropic metric replaces the isotropic field by answering SizeField::metricAt with its tensor: the
/// edge lengths here are taken in it, nothing else changes.

#include <memory>

#include "refine/RefinementMeasure.h"
#include "size/SizeField.h"

namespace harley {

/// A cell's longest edge may be this much longer than h at its centroid. Circumcentre refinement leaves
/// edges from about half to all of the threshold: at 1.4 the edges fall about h, most within [0.7, 1.4] h.
inline constexpr double kSizeTolerance = 1.4;

/// The longest edge of cell t measured in `field`'s metric at the cell's centroid (|e| / h for an isotropic
/// field).
double longestEdgeInMetric(const Mesh& mesh, TriangleId t, const SizeField& field);

class SizeMeasure final : public RefinementMeasure {
 public:
  /// `shape` (may be null, or without a target: then size alone) is met at the same time.
  SizeMeasure(std::shared_ptr<const SizeField> field, std::shared_ptr<const RefinementMeasure> shape);

  double badness(const Mesh& mesh, TriangleId t) const override;
  double threshold() const override { return 1.0; }
  double displayValue(double badness) const override { return badness; }
  bool useOffCentres() const override { return shape_ && shape_->useOffCentres(); }
  /// The shape rules (a cell whose worst angle sits in a sharp corner cannot improve) apply to a cell bad by
  /// its shape only: one too big for its size is split whatever its angles.
  bool shapeMeasure() const override { return false; }
  bool badOnlyByShape(const Mesh& mesh, TriangleId t) const override;
  bool hasTarget() const override { return true; }
  double offCentreAngle() const override { return shape_ ? shape_->offCentreAngle() : 0.0; }
  void validate() const override;
  std::string name() const override { return shape_ ? "size and " + shape_->name() : "size"; }

  /// The size part of the badness alone (1 at the target).
  double sizeRatio(const Mesh& mesh, TriangleId t) const;

 private:
  std::shared_ptr<const SizeField> field_;
  std::shared_ptr<const RefinementMeasure> shape_;  // with a target, or null
};

}  // namespace harley
