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

// Refinement to a size field, then the size smoothing and refinement again where a move left a cell
// beyond its target (a few cells: the smoothing's springs pull edges toward the field). Only once the first
// refinement has emptied its queue: stopped at a cell limit, the cells are not at their size yet. The pass
// lines are the two refinements' as one table: the first's final line is not shown.
RefinementReport refineAndSmoothToSize(Domain& domain, const RefinementMeasure& measure,
                                       const RefineRequest& request) {
  const RefinementOptions& o = request.options;
  RefinementOptions first = o;
  std::optional<RefinementPass> firstFinal;
  if (o.onPass)
    first.onPass = [&o, &firstFinal](const RefinementPass& pass) {
      if (pass.final)
        firstFinal = pass;
      else
        o.onPass(pass);
    };
  const RefinementReport before = refineDomain(domain, measure, first);
  const bool queueEmptied =
      before.stop == RefinementStop::TargetReached || before.stop == RefinementStop::Unreachable;
  if (!queueEmptied) {
    if (firstFinal) o.onPass(*firstFinal);
    return before;
  }
  SizeSmoothingOptions smoothing;
  smoothing.sweeps = request.sizeSmoothingSweeps;
  smoothing.criterion = o.criterion;
  if (o.measure == ShapeMeasure::MinAngle && o.target > 0.0) smoothing.keepAngle = o.target;
  smoothing.observer = o.observer;
  smoothToSize(domain.mesh, *request.sizeField, smoothing);
  RefinementReport after = refineDomain(domain, measure, o);
  after.circumcentres += before.circumcentres;
  after.segmentSplits += before.segmentSplits;
  after.walkSteps += before.walkSteps;
  after.walks += before.walks;
  return after;
}

}  // namespace

RefineOutcome refine(Domain& domain, std::vector<Conserved>* values, const RefineRequest& request) {
  // The solution on the mesh before, for the values of the new vertices (only when there are values).
  std::optional<InputSolution> field;
  if (values) field.emplace(domain.mesh, *values);
  // Where the vertices were: the size smoothing moves some (then they take the solution again).
  std::vector<Point2> placed;
  if (values) placed = domain.mesh.points();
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
      if (request.sizeField && request.sizeSmoothingSweeps > 0)
        outcome.report = refineAndSmoothToSize(domain, *measure, request);
      else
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
    for (VertexId v = 0; v < values->size(); ++v)
      if (domain.mesh.point(v) != placed[v]) {
        hint = field->cellOf(v);  // where it was: near where it is
        (*values)[v] = field->at(domain.mesh.point(v), hint);
      }
    for (VertexId v = static_cast<VertexId>(values->size()); v < domain.mesh.vertexCount(); ++v)
      values->push_back(field->at(domain.mesh.point(v), hint));
  }
  return outcome;
}

}  // namespace harley::pipeline
