#pragma once
/// \file AdaptCycle.h
/// One solution-adaptive cycle (Case 4, `harley -a` and the studio's Adapt): refinement by a solution
/// measure with the solution carried onto every new vertex from the solver's field. Smoothing after it is
/// pipeline::smooth with the same field.

#include <cstddef>
#include <string>
#include <vector>

#include "domain/DomainTriangulation.h"
#include "io/Solution.h"
#include "solution/Adaptation.h"
#include "solution/InputSolution.h"

namespace harley::pipeline {

struct AdaptRequest {
  /// The measure and its parameters, the limits, the criterion, boundary placement, observer and pass
  /// callback. Set roundingLevel with roundingLevelFor(the solution's encoding).
  AdaptationOptions options;
};

/// Whether the cycle refined, and if not, why not: each is a normal end, not an error.
enum class AdaptStart {
  Refined,         ///< refinement ran (its report says how it stopped)
  NoLimit,         ///< neither a maximum error nor a maximum number of cells: nothing to aim for
  WithinMaxError,  ///< the largest measure is already at most the maximum error
  AtCellLimit,     ///< the mesh has as many cells as the limit already
};

struct AdaptCycleOutcome {
  std::size_t cellsBefore = 0;
  double initialWorst = 0.0;  ///< the largest measure before the cycle
  AdaptStart start = AdaptStart::Refined;
  RefinementReport report;  ///< for Refined

  /// The largest measure at the end.
  double worst() const { return start == AdaptStart::Refined ? report.worst : initialWorst; }
  /// Why the cycle ended, in words.
  std::string stopReason() const;
};

/// The level below which a solution's differences are rounding noise: 1e-6 for REAL*4 data (about 7
/// digits), 1e-10 otherwise.
double roundingLevelFor(const SolutionEncoding& encoding);

/// Runs one cycle on `domain`; `values` (U per mesh vertex) grows with the mesh, each new vertex
/// interpolated in `field`. Throws ImpossibleRequest for a measure the engine refuses, OperationCancelled on
/// request (the mesh and values so far are then valid and consistent).
AdaptCycleOutcome adaptCycle(Domain& domain, std::vector<Conserved>& values, const InputSolution& field,
                             const AdaptRequest& request);

}  // namespace harley::pipeline
