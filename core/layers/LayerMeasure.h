#pragma once
/// \file LayerMeasure.h
/// The outer refinement's measure with a boundary layer in the mesh (issue 19): any measure, except that
/// the layer's cells are always good, so that refinement never puts a Steiner point into them (their
/// stretched shape is what they are for). Their edges are constrained and on no curve, so refinement can
/// neither split nor cross them (Refinement.cpp splits curve segments only).

#include <memory>

#include "layers/LayerMesh.h"
#include "refine/RefinementMeasure.h"

namespace harley {

class OutsideLayersMeasure final : public RefinementMeasure {
 public:
  OutsideLayersMeasure(std::shared_ptr<const RefinementMeasure> outer,
                       std::shared_ptr<const LayerCells> layer)
      : outer_(std::move(outer)), layer_(std::move(layer)) {}
  double badness(const Mesh& mesh, TriangleId t) const override;
  double threshold() const override { return outer_->threshold(); }
  double displayValue(double badness) const override { return outer_->displayValue(badness); }
  bool useOffCentres() const override { return outer_->useOffCentres(); }
  bool shapeMeasure() const override { return outer_->shapeMeasure(); }
  bool badOnlyByShape(const Mesh& mesh, TriangleId t) const override {
    return outer_->badOnlyByShape(mesh, t);
  }
  bool hasTarget() const override { return outer_->hasTarget(); }
  double offCentreAngle() const override { return outer_->offCentreAngle(); }
  int queueResolution() const override { return outer_->queueResolution(); }
  double settledBadness() const override { return outer_->settledBadness(); }
  void validate() const override { outer_->validate(); }
  std::string name() const override { return outer_->name(); }

  /// Whether t is one of the layer's cells.
  bool inLayer(const Mesh& mesh, TriangleId t) const;

 private:
  std::shared_ptr<const RefinementMeasure> outer_;
  std::shared_ptr<const LayerCells> layer_;
};

}  // namespace harley
