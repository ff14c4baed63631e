#pragma once
/// \file Smooth.h
/// Laplacian smoothing as every caller runs it (`harley`'s smoothing questions and flags, the studio's Smooth
/// and the smoothing after an adaptation cycle): a no-op when it would move nothing, and with a flow solution
/// the moved vertices take the solution interpolated again.

#include <vector>

#include "io/Solution.h"
#include "mesh/Mesh.h"
#include "refine/Smoothing.h"
#include "solution/InputSolution.h"

namespace harley::pipeline {

struct SmoothRequest {
  SmoothingOptions options;  ///< coefficient, iterations, observer
};

struct SmoothOutcome {
  SmoothingReport report;
  /// True when the solution was interpolated again at the moved vertices.
  bool interpolated = false;
};

/// Smooths `mesh` in place; nothing happens with 0 iterations or a coefficient of 0. `values` (U per mesh
/// vertex, or null) are interpolated again at the moved vertices in `field`, the solver's field (an
/// adaptation cycle's input); with a null `field`, in the mesh as it was before smoothing. Throws
/// ImpossibleRequest for a coefficient outside [0, 1] or negative iterations, OperationCancelled on request.
SmoothOutcome smooth(Mesh& mesh, std::vector<Conserved>* values, const InputSolution* field,
                     const SmoothRequest& request);

}  // namespace harley::pipeline
