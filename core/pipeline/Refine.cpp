#include "pipeline/Refine.h"

#include <optional>

#include "refine/SizeMeasure.h"
#include "solution/InputSolution.h"
#include "util/Errors.h"

namespace harley::pipeline {

RefineOutcome refine(Domain& domain, std::vector<Conserved>* values, const RefineRequest& request) {
  // The solution on the mesh before, for the values of the new vertices (only when there are values).
  std::optional<InputSolution> field;
  if (values) field.emplace(domain.mesh, *values);
  RefineOutcome outcome;
  try {
    if (request.sizeField) {
      const RefinementOptions& o = request.options;
      std::shared_ptr<const RefinementMeasure> shape;
      if (o.target > 0.0) {
        if (o.measure == ShapeMeasure::MinAngle)
          shape = std::make_shared<MinAngleMeasure>(o.target);
        else
          shape = std::make_shared<AspectRatioMeasure>(o.target);
      }
      outcome.report = refineDomain(domain, SizeMeasure(request.sizeField, shape), o);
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
