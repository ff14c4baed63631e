#pragma once
/// \file Refinement.h
/// Steiner refinement (manual 2.1.4, Case 3): the worst cell by the refinement measure is taken from a
/// priority queue and its circumcentre inserted, with swapping by the chosen criterion, until the worst
/// cell meets the target or the cell count reaches its maximum. A circumcentre outside the domain, or
/// encroaching on a boundary segment (inside its diametral circle), splits that segment instead. Where the
/// curve is smooth the split point lies on the curve's monotone cubic spline (manual 2.1.5); at corners
/// (see CurveCorners.h), between corners, on curves asked to stay straight, and where the spline would fold
/// the mesh, it lies on the polygon's segment.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "domain/DomainTriangulation.h"
#include "geometry/CurveCorners.h"
#include "refine/RefinementMeasure.h"
#include "triangulate/InsertionObserver.h"
#include "triangulate/SwapCriterion.h"
#include "util/Progress.h"

namespace harley {

/// The shape measures of Case 3, chosen by name (each is a RefinementMeasure, RefinementMeasure.h).
enum class ShapeMeasure {
  AspectRatio,  ///< HARLEY's: circumradius / (2 inradius), 1 for an equilateral cell; refine while > target
  MinAngle,     ///< the smallest angle in degrees (like Triangle's -q); refine while < target
};

/// One line of the manual's pass table: "Just made another pass  points  cells  worst".
struct RefinementPass {
  std::size_t points = 0;
  std::size_t cells = 0;
  double worst = 0.0;  ///< the worst cell's measure at that moment (RefinementMeasure::displayValue)
  bool final = false;
};

/// How a boundary curve's new points are placed when refinement splits its segments.
enum class CurveBoundary {
  Auto,      ///< on the spline along smooth runs; on the segment at and between corners (the default)
  Straight,  ///< always on the polygon's segment: the curve keeps its polygon exactly
  Smooth,    ///< on the spline through every point, corners or not (for a coarse but smooth curve)
};

/// "auto", "straight", "smooth".
const char* curveBoundaryName(CurveBoundary mode);

struct RefinementOptions {
  /// The shape measure and its target for refineDomain(domain, options); refineDomain(domain, measure,
  /// options) takes any RefinementMeasure instead and ignores these two.
  ShapeMeasure measure = ShapeMeasure::AspectRatio;
  /// Aspect ratio: refine cells above it (0 = refine by cell count only). Minimum angle: refine cells
  /// below it, in degrees (0 = by cell count only).
  double target = 0.0;
  /// Stop before the cell count would pass this (0 = no limit; then a target is required).
  std::size_t maxCells = 0;
  SwapCriterion criterion = SwapCriterion::MaxMin;
  /// Keep new boundary points on the polygon's segments on every curve (overrides curveBoundary).
  bool straightBoundary = false;
  /// Per curve, in the domain's curve order; curves beyond the end of the list are Auto.
  std::vector<CurveBoundary> curveBoundary;
  /// A curve point where the boundary turns by more than this many degrees is a corner (for Auto curves).
  double cornerAngle = kDefaultCornerAngle;
  ProgressObserver* observer = nullptr;
  /// Told of every vertex refinement inserts and every flip, after refinement's own bookkeeping (a flow
  /// solution that follows the mesh, say). Must outlive the call.
  InsertionObserver* insertionObserver = nullptr;
  /// Called for each pass line, on the working thread (the CLI prints it, the studio tabulates it).
  std::function<void(const RefinementPass&)> onPass;
  /// Called with each cell the loop takes off its queue to refine, before anything changes (the tests check
  /// the order the queue keeps by it: RefinementMeasure::queueResolution).
  std::function<void(TriangleId)> onTakeCell;
};

/// Why refinement stopped.
enum class RefinementStop {
  TargetReached,      ///< every cell meets the target
  CellLimit,          ///< the next insertion would pass maxCells
  ImplicitCellLimit,  ///< no maxCells was given and the mesh reached 10^7 cells without meeting the target
  Unreachable,        ///< no cell it may refine is left, yet some are worse than the target (cellsLeftBad)
  AtRoundingLevel,    ///< (solution measures) every cell's measure is rounding noise: nothing was refined
};

struct RefinementReport {
  std::size_t circumcentres = 0;  ///< points inserted inside the domain
  std::size_t segmentSplits = 0;  ///< points inserted on boundary curves
  double worst = 0.0;             ///< the worst cell's measure at the end
  bool targetReached = false;
  RefinementStop stop = RefinementStop::TargetReached;
  /// The same in words, for the user ("target reached", "maximum number of cells reached", or why the
  /// target cannot be reached).
  std::string stopReason;
  /// Cells left worse than the target because refining them cannot succeed (next to boundary corners
  /// sharper than the target allows, too small to split in double precision, or with their Steiner point
  /// behind a boundary segment they do not encroach). When refinement stopped by itself, every cell of the
  /// final mesh worse than the target.
  std::size_t cellsLeftBad = 0;
  /// Work done, for tests and benchmarks: triangles the walks to Steiner points crossed, and the walks.
  std::size_t walkSteps = 0;
  std::size_t walks = 0;
};

/// Refines the domain in place by `measure`: the one refinement loop. Throws std::invalid_argument for an
/// impossible request (no target and no limit, or one the measure's validate() refuses), OperationCancelled
/// when asked (the mesh so far is valid and kept).
RefinementReport refineDomain(Domain& domain, const RefinementMeasure& measure,
                              const RefinementOptions& options);

/// The same by the shape measure and target of `options` (AspectRatioMeasure or MinAngleMeasure).
RefinementReport refineDomain(Domain& domain, const RefinementOptions& options);

}  // namespace harley
