#pragma once
/// \file Adaptation.h
/// Solution-adaptive refinement (manual 1.3.4, 2.1.5, Case 4): the one refinement loop of Refinement.h,
/// driven by a solution measure, with the flow solution carried onto every new vertex by interpolation in
/// the INPUT grid (InputSolution), so the adapted solution is the solver's own piecewise-linear field sampled
/// at the new vertices: independent of insertion and swap order, and exact for linear fields.

#include <cstddef>
#include <functional>
#include <vector>

#include "domain/DomainTriangulation.h"
#include "io/Grid.h"
#include "io/Solution.h"
#include "refine/Refinement.h"
#include "refine/Smoothing.h"
#include "solution/InputSolution.h"
#include "solution/SolutionMeasures.h"
#include "util/Progress.h"

namespace harley {

/// A grid and its solution as the engine adapts them: the domain rebuilt from the grid (mesh vertex i is grid
/// vertex i; the box corners round the curves follow) and U per mesh vertex id.
struct AdaptiveDomain {
  Domain domain;
  std::vector<Conserved> values;
};

/// Builds the adaptive domain of a grid and its checked solution (checkSolution): values.size() must equal
/// grid.points.size(). Throws GeometryError as domainFromGrid does.
AdaptiveDomain adaptiveDomainFromGrid(const Grid& grid, const Solution& solution);

struct AdaptationOptions {
  SolutionMeasureChoice measure;
  /// Refine while the largest measure is above this (0 = by cell count only).
  double maxError = 0.0;
  /// Stop before the cell count would pass this (0 = no limit; then maxError is required).
  std::size_t maxCells = 0;
  SwapCriterion criterion = SwapCriterion::MaxMin;
  /// Where boundary split points go, as in Case 3 (RefinementOptions).
  bool straightBoundary = false;
  std::vector<CurveBoundary> curveBoundary;
  double cornerAngle = kDefaultCornerAngle;
  /// Differences below this fraction of the scalar's size are rounding noise: when every cell's measure is
  /// (solutionMeasureAtRoundingLevel), nothing is refined and the report says so. 1e-10 suits REAL*8 data;
  /// REAL*4 data need about 1e-6.
  double roundingLevel = 1e-10;
  ProgressObserver* observer = nullptr;
  std::function<void(const RefinementPass&)> onPass;
  /// Each cell taken off the queue to refine (RefinementOptions::onTakeCell).
  std::function<void(TriangleId)> onTakeCell;
};

/// Refines `domain` by the chosen solution measure; `values` (U per mesh vertex id) grows with the mesh, each
/// new vertex interpolated in `input`. When every measure is at rounding level, nothing is refined (stop
/// RefinementStop::AtRoundingLevel). Throws std::invalid_argument for an impossible request, and
/// OperationCancelled when asked: the mesh and values so far are then valid and consistent.
RefinementReport adaptDomain(Domain& domain, std::vector<Conserved>& values, const InputSolution& input,
                             const AdaptationOptions& options);

/// Laplacian smoothing after adaptation: the vertices that moved are interpolated again in `input`. Returns
/// smoothMesh's report.
SmoothingReport smoothAdapted(Mesh& mesh, std::vector<Conserved>& values, const InputSolution& input,
                              const SmoothingOptions& options);

/// The solution of a grid made by gridFromDomain: `meshVertexOfGridPoint` (from gridFromDomain) says which
/// mesh vertex each grid point is; the header (fsmach, alpha, re, time, encoding) is copied from `header`.
Solution solutionForGrid(const Solution& header, const std::vector<Conserved>& values,
                         const std::vector<VertexId>& meshVertexOfGridPoint);

}  // namespace harley
