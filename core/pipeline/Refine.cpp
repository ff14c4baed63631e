#include "pipeline/Refine.h"

#include <optional>

#include "layers/LayerMeasure.h"
#include "refine/SizeMeasure.h"
#include "solution/InputSolution.h"
#include "util/Errors.h"

namespace harley::pipeline {

namespace {

// The options' shape measure with its target (0: none), as refineDomain(domain, options) picks it.
std::shared_ptr<const RefinementMeasure> shapeMeasureOf(const RefinementOptions& o) {
  if (o.measure == ShapeMeasure::MinAngle) return std::make_shared<MinAngleMeasure>(o.target);
  return std::make_shared<AspectRatioMeasure>(o.target);
}

}  // namespace

RefineOutcome refine(Domain& domain, std::vector<Conserved>* values, const RefineRequest& request) {
  // The solution on the mesh before, for the values of the new vertices (only when there are values).
  std::optional<InputSolution> field;
  if (values) field.emplace(domain.mesh, *values);
  RefineOutcome outcome;
  try {
    const RefinementOptions& o = request.options;
    if (request.sizeField || request.layerCells) {
      std::shared_ptr<const RefinementMeasure> shape = shapeMeasureOf(o);
      std::shared_ptr<const RefinementMeasure> measure =
          request.sizeField
              ? std::make_shared<SizeMeasure>(request.sizeField, o.target > 0.0 ? shape : nullptr)
              : shape;
      if (request.layerCells) measure = std::make_shared<OutsideLayersMeasure>(measure, request.layerCells);
      outcome.report = refineDomain(domain, *measure, o);
    } else {
      outcome.report = refineDomain(domain, request.options);
    }
  } catch (const OperationCancelled&) {
    if (!request.keepOnCancel) throw;
    outcome.cancelled = true;
  }
  if (values) {
    TriangleId hint = kNoId;
    for (VertexId v = static_cast<VertexId>(values->size()); v < domain.mesh.vertexCount(); ++v)
      values->push_back(field->at(domain.mesh.point(v), hint));
  }
  return outcome;
}

}  // namespace harley::pipeline
