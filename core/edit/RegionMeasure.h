#pragma once
/// \file RegionMeasure.h
/// The refinement measure of a region (DomainEditor::refineRegion): the shape measure's badness for the
/// cells whose centroid is in the region, and for every other cell only when it is worse than the mesh was
/// before the edit. So the cells the region's refinement makes at its border (they straddle it, or lie
/// just outside it, and are often slivers) are refined too until they are no worse than the worst cell of
/// the mesh before the edit or the target, whichever is laxer, and the cells far from the region, which
/// the edit did not touch, are left as they are.

#include <limits>
#include <string>

#include "edit/Region.h"
#include "refine/RefinementMeasure.h"

namespace harley {

/// The worst badness of the mesh's cells by `measure` (-infinity for a mesh without cells).
double worstBadness(const Mesh& mesh, const RefinementMeasure& measure);

/// The worst badness of the cells whose centroid is in `region` (-infinity when none is).
double worstBadnessIn(const Mesh& mesh, const RefinementMeasure& measure, const Region& region);

class RegionMeasure final : public RefinementMeasure {
 public:
  /// `outsideLimit`: a cell outside the region counts as bad when its badness is above this (give the
  /// mesh's worst badness before the edit; it is raised to the inner threshold if below it).
  RegionMeasure(const RefinementMeasure& inner, const Region& region, double outsideLimit);

  double badness(const Mesh& mesh, TriangleId t) const override;
  double threshold() const override { return inner_.threshold(); }
  double displayValue(double badness) const override { return inner_.displayValue(badness); }
  bool useOffCentres() const override { return inner_.useOffCentres(); }
  bool shapeMeasure() const override { return inner_.shapeMeasure(); }
  bool hasTarget() const override { return inner_.hasTarget(); }
  double offCentreAngle() const override { return inner_.offCentreAngle(); }
  int queueResolution() const override { return inner_.queueResolution(); }
  double settledBadness() const override { return inner_.settledBadness(); }
  void validate() const override { inner_.validate(); }
  std::string name() const override { return inner_.name() + " in a region"; }

  double outsideLimit() const { return outsideLimit_; }

 private:
  const RefinementMeasure& inner_;
  const Region& region_;
  double outsideLimit_;
};

}  // namespace harley
