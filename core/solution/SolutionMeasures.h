#pragma once
/// \file SolutionMeasures.h
/// The manual's ten solution refinement measures (the usage block's -r 1..10, manual 2.1.5): for one of
/// five flow scalars f (velocity magnitude, pressure, density, entropy, stagnation enthalpy), either
///   Sobolev:            M = |grad f_h|^2 * area        (f_h the cell's linear interpolant)
///   divided difference: M = max over the cell's edges |f_i - f_j| * L^power,  L = sqrt(area).
/// Odd ival are Sobolev, even ones divided difference; (ival - 1) / 2 picks the scalar.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "mesh/Mesh.h"
#include "refine/RefinementMeasure.h"
#include "solution/FlowState.h"

namespace harley {

/// One of the ten measures, with its parameters.
struct SolutionMeasureChoice {
  int ival = 6;      ///< 1..10, the manual's numbering (default 6: density divided difference)
  double power = 0;  ///< the divided difference's length exponent, in [0,1] (ignored by Sobolev)
  double gamma = kDefaultGamma;

  FlowScalar scalar() const;
  bool sobolev() const { return ival % 2 == 1; }
  /// Throws std::invalid_argument for ival outside 1..10, power outside [0,1] or gamma <= 1.
  void validate() const;
};

/// "Density Divided Difference", "Velocity Sobolev measure", ... as the manual's usage block names them.
std::string solutionMeasureTitle(int ival);

/// The measure of one cell whose corners a, b, c (counter-clockwise) carry the scalar values fa, fb, fc.
double solutionMeasure(const SolutionMeasureChoice& choice, const Point2& a, const Point2& b, const Point2& c,
                       double fa, double fb, double fc);

/// The measure of every triangle slot of the mesh (0 for those that are not cells), with U given per mesh
/// vertex id: the studio's and the .vtu's cell data.
std::vector<double> solutionCellMeasures(const Mesh& mesh, std::span<const Conserved> values,
                                         const SolutionMeasureChoice& choice);

/// The largest measure over the mesh's cells (the manual's "Maximum error" line); 0 for no cells.
double maximumSolutionMeasure(const Mesh& mesh, std::span<const Conserved> values,
                              const SolutionMeasureChoice& choice);

/// Whether every cell's measure is rounding noise of the scalar (a field the measure sees as constant, such
/// as the entropy of an isentropic flow): the largest measure is at most what differences of `relative` times
/// the largest |f| would give (divided difference: relative * max|f| * L_max^power; Sobolev: its square);
/// for the entropy, a logarithm, |f| counts as at least 1.
bool solutionMeasureAtRoundingLevel(const Mesh& mesh, std::span<const Conserved> values,
                                    const SolutionMeasureChoice& choice, double relative);

/// The measure as the refinement loop takes it: it reads the scalar of each vertex from `scalars`, a
/// vector the caller keeps up to date as vertices are added (SolutionField does).
class SolutionRefinementMeasure final : public RefinementMeasure {
 public:
  /// maxError: refine while a cell's measure is above it (0 = by cell count only).
  SolutionRefinementMeasure(SolutionMeasureChoice choice, double maxError, const std::vector<double>& scalars)
      : choice_(choice), maxError_(maxError), scalars_(scalars) {}

  double badness(const Mesh& mesh, TriangleId t) const override;
  double threshold() const override;
  double displayValue(double badness) const override { return badness; }
  bool useOffCentres() const override { return false; }
  bool shapeMeasure() const override { return false; }
  bool hasTarget() const override { return maxError_ > 0.0; }
  /// 8 buckets per doubling: every cell refined has a measure of at least the largest one left divided by
  /// 2^(1/8), within 9.05% (BadCellQueue.h; AdaptationOrderTest checks it). The worst cells of a solution
  /// measure lie anywhere in the mesh, so the finer queue of the shape measures (64, 1.09%) spreads its
  /// cells thin over many buckets, and the next cell taken is seldom one just made and still in cache; with
  /// 8, cachegrind counts 23% fewer first-level data misses on a smooth field (docs/performance.md).
  int queueResolution() const override { return 8; }
  void validate() const override;
  std::string name() const override { return solutionMeasureTitle(choice_.ival); }

 private:
  SolutionMeasureChoice choice_;
  double maxError_;
  const std::vector<double>& scalars_;
};

}  // namespace harley
