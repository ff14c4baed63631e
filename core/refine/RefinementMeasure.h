#pragma once
/// \file RefinementMeasure.h
/// What the one refinement loop (Refinement.h) drives down: a measure of badness per cell, the threshold at
/// and below which a cell is good, and how the loop treats the cells it picks. The shape measures of Case 3
/// (aspect ratio, minimum angle) and the solution measures of Case 4 (SolutionMeasures.h) implement it.

#include <limits>
#include <string>

#include "mesh/Mesh.h"

namespace harley {

class RefinementMeasure {
 public:
  virtual ~RefinementMeasure() = default;

  /// The badness of cell t: larger is worse (+infinity for a degenerate cell).
  virtual double badness(const Mesh& mesh, TriangleId t) const = 0;
  /// Cells whose badness is at most this are good (-infinity when refining by cell count only).
  virtual double threshold() const = 0;
  /// The value a pass line shows for a badness (an angle in degrees for the minimum angle, ...).
  virtual double displayValue(double badness) const = 0;
  /// Whether Steiner points may be off-centres (Üngör) instead of circumcentres.
  virtual bool useOffCentres() const = 0;
  /// Whether the badness is the cell's shape alone: then cells whose worst angle sits in a sharp input
  /// corner cannot improve, and are left (a solution measure falls with the cell's size instead).
  virtual bool shapeMeasure() const = 0;
  /// Whether cell t, which is worse than the threshold, is so by its shape alone: then the shape rules apply
  /// to it. A measure of shape alone says shapeMeasure(); one that combines size and shape asks the cell.
  virtual bool badOnlyByShape(const Mesh&, TriangleId) const { return shapeMeasure(); }
  /// Whether there is a target (else only a cell limit stops refinement).
  virtual bool hasTarget() const = 0;
  /// The off-centre's target angle in degrees, when useOffCentres().
  virtual double offCentreAngle() const { return 0.0; }
  /// How finely the loop orders cells: the queue's buckets per doubling of the badness (BadCellQueue.h).
  /// Every cell refined has a badness of at least the largest one queued divided by 2^(1/queueResolution()).
  /// Within a bucket the most recent cell comes first, so a coarser queue refines more locally.
  virtual int queueResolution() const { return 64; }
  /// Cells whose badness is at most this (positive, or -infinity for none) are settled: as good as
  /// refinement reliably makes any cell. The loop refines them only for a stricter target or to reach a cell
  /// count, and then in generations instead of worst first (Refinement.cpp, "settled cells").
  virtual double settledBadness() const { return -std::numeric_limits<double>::infinity(); }
  /// Throws std::invalid_argument for an impossible target.
  virtual void validate() const {}
  /// The measure's name, for messages.
  virtual std::string name() const = 0;
};

/// HARLEY's aspect ratio, circumradius / (2 inradius): 1 for an equilateral cell; refine while above the
/// target (0 = no target).
class AspectRatioMeasure final : public RefinementMeasure {
 public:
  explicit AspectRatioMeasure(double target) : target_(target) {}
  double badness(const Mesh& mesh, TriangleId t) const override;
  double threshold() const override;
  double displayValue(double badness) const override { return badness; }
  bool useOffCentres() const override { return false; }
  bool shapeMeasure() const override { return true; }
  bool hasTarget() const override { return target_ > 0.0; }
  /// Circumcentre refinement leaves no cell worse than about 1.37 once it has run long enough.
  double settledBadness() const override { return 1.4; }
  void validate() const override;
  std::string name() const override { return "aspect ratio"; }

 private:
  double target_;
};

/// The smallest angle, in degrees (Triangle's -q); refine while below the target (0 = no target). Its
/// badness is (R / l_min)^2 = 1 / (4 sin^2 theta_min), ordered as the angle but free of trigonometry.
class MinAngleMeasure final : public RefinementMeasure {
 public:
  explicit MinAngleMeasure(double targetDegrees) : target_(targetDegrees) {}
  double badness(const Mesh& mesh, TriangleId t) const override;
  double threshold() const override;
  double displayValue(double badness) const override;
  bool useOffCentres() const override { return target_ > 0.0; }
  bool shapeMeasure() const override { return true; }
  bool hasTarget() const override { return target_ > 0.0; }
  double offCentreAngle() const override { return target_; }
  /// A smallest angle of 30 degrees, (R / l_min)^2 = 1: what refinement reaches everywhere.
  double settledBadness() const override { return 1.0; }
  void validate() const override;
  std::string name() const override { return "minimum angle"; }

 private:
  double target_;
};

}  // namespace harley
