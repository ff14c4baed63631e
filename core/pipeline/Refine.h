#pragma once
/// \file Refine.h
/// Steiner refinement of a domain's mesh by a shape measure (Case 3, `harley
/// --max-ar/--min-angle/--max-cells` and the studio's Refine), with a flow solution, when there is one,
/// carried onto the new vertices.

#include <memory>
#include <vector>

#include "domain/DomainTriangulation.h"
#include "io/Solution.h"
#include "layers/LayerMesh.h"
#include "refine/Refinement.h"
#include "refine/SizeSmoothing.h"
#include "size/SizeField.h"

namespace harley::pipeline {

struct RefineRequest {
  /// The measure, target, cell limit, criterion, boundary placement, observer and pass callback.
  RefinementOptions options;
  /// On Cancel, keep the mesh refined so far (every insertion is whole, so it is valid) and report
  /// `cancelled`, instead of letting OperationCancelled out.
  bool keepOnCancel = false;
  /// A size field (size/BuildSizeField.h), or null: then cells are refined to it (refine/SizeMeasure.h),
  /// together with the options' shape measure when it has a target, and the size field alone is a target.
  std::shared_ptr<const SizeField> sizeField;
  /// A boundary layer's cells (pipeline/BoundaryLayers.h), or null: then they are good whatever the measure
  /// says (layers/LayerMeasure.h), so refinement meshes the region outside the layer only.
  std::shared_ptr<const LayerCells> layerCells;
  /// With a size field: sweeps of the size smoothing (refine/SizeSmoothing.h) once refinement has met its
  /// target, followed by refinement again, so that neighbouring cells' sizes follow the field's grading
  /// (0: refinement alone, as before issue 19's gradation "in the result"; for tests).
  int sizeSmoothingSweeps = kSizeSmoothingSweeps;
};

struct RefineOutcome {
  RefinementReport report;  ///< as refinement left it (partial when cancelled)
  bool cancelled = false;
};

/// Refines `domain` in place. `values` (U per mesh vertex, or null): refinement only adds vertices, and each
/// new one takes the solution interpolated in the mesh as it was before the call. Throws ImpossibleRequest
/// for a request no mesh can meet (no target and no limit, a minimum angle of 60 degrees).
RefineOutcome refine(Domain& domain, std::vector<Conserved>* values, const RefineRequest& request);

}  // namespace harley::pipeline
