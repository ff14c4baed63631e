#include "model/MeshOperations.h"

#include <QObject>
#include <QStringList>
#include <utility>

#include "model/LayerState.h"
#include "pipeline/AdaptCycle.h"
#include "pipeline/Refine.h"
#include "pipeline/Smooth.h"
#include "size/BuildSizeField.h"
#include "size/EdgeSizeRatios.h"
#include "solution/InputSolution.h"

namespace harley::ui {

namespace {

QString tr(const char* text) { return QObject::tr(text); }

std::shared_ptr<SolutionState> withValues(const SolutionState& old, std::vector<Conserved> values) {
  auto state = std::make_shared<SolutionState>(old);
  state->values = std::move(values);
  return state;
}

// The result of an operation on `current`: a new domain, no longer the grid file as read.
DocumentCopy after(const DocumentCopy& current, Domain&& domain) {
  DocumentCopy result;
  result.domain = std::move(domain);
  result.state = current.state;
  result.state.gridPointCount = 0;
  result.state.partition.reset();
  return result;
}

}  // namespace

MeshOutcome triangulateSnapshot(const PointInput& input, pipeline::TriangulateRequest request) {
  pipeline::TriangulateOutcome outcome = pipeline::triangulateInput(input, request);
  DocumentCopy snapshot;
  snapshot.state.criterion = request.criterion;
  const Domain& d = outcome.domain;
  QStringList notes;
  if (d.interiorOutside) notes << tr("%1 interior points outside the domain skipped").arg(d.interiorOutside);
  if (d.interiorOnCurve) notes << tr("%1 interior points on a curve skipped").arg(d.interiorOnCurve);
  const std::size_t merged = outcome.pointCloud() ? outcome.cloudDuplicates : d.interiorDuplicates;
  if (merged) notes << tr("%1 duplicate points merged").arg(merged);
  snapshot.state.note = notes.join(", ");
  snapshot.domain = std::move(outcome.domain);
  return MeshOutcome{std::move(snapshot)};
}

MeshOutcome refineSnapshot(const DocumentCopy& current, RefinementOptions options, ProgressObserver& observer,
                           PassSink onPass, const std::optional<SizeSpec>& size) {
  Domain domain = current.domain;
  pipeline::RefineRequest request;
  if (size) {
    request.sizeField = buildSizeField(*size, domain);
    request.sizeSmoothingSweeps = size->smoothingSweeps.value_or(kSizeSmoothingSweeps);
  }
  // A boundary layer grown before stays as it is: the outer region is refined, as harley's --layers run.
  if (current.state.layers) request.layerCells = current.state.layers->cells;
  request.options = std::move(options);
  request.options.observer = &observer;
  request.options.onPass = std::move(onPass);
  request.keepOnCancel = true;
  const SolutionState* solution = current.state.solution.get();
  std::vector<Conserved> values;
  if (solution) values = solution->values;
  const pipeline::RefineOutcome outcome = pipeline::refine(domain, solution ? &values : nullptr, request);
  DocumentCopy snapshot = after(current, std::move(domain));
  snapshot.state.criterion = request.options.criterion;
  snapshot.state.note = outcome.cancelled ? tr("cancelled; the mesh so far is kept")
                                          : QString::fromStdString(outcome.report.stopReason);
  if (request.sizeField) {
    const EdgeSizeRatios r = edgeSizeRatios(snapshot.domain.mesh, *request.sizeField);
    snapshot.state.note += tr("; %1% of the %2 edges within [0.7, 1.4] of h")
                               .arg(100.0 * r.share(), 0, 'f', 1)
                               .arg(r.ratios.size());
  }
  if (solution) snapshot.state.solution = withValues(*solution, std::move(values));
  return MeshOutcome{std::move(snapshot)};
}

MeshOutcome smoothSnapshot(const DocumentCopy& current, SmoothingOptions options,
                           ProgressObserver& observer) {
  Domain domain = current.domain;
  pipeline::SmoothRequest request;
  request.options = options;
  request.options.observer = &observer;
  const SolutionState* solution = current.state.solution.get();
  std::vector<Conserved> values;
  if (solution) values = solution->values;
  const pipeline::SmoothOutcome outcome =
      pipeline::smooth(domain.mesh, solution ? &values : nullptr, nullptr, request);
  DocumentCopy snapshot = after(current, std::move(domain));
  if (solution) {
    snapshot.state.solution = withValues(*solution, std::move(values));
    snapshot.state.note = tr("smoothed; the solution interpolated again at the moved vertices");
  } else {
    snapshot.state.note = tr("%1 moves, %2 refused as they would fold a cell")
                              .arg(outcome.report.moved)
                              .arg(outcome.report.refused);
  }
  return MeshOutcome{std::move(snapshot)};
}

AdaptOutcome adaptSnapshot(const DocumentCopy& current, AdaptationOptions options,
                           const std::optional<SmoothingOptions>& smoothing, ProgressObserver& observer,
                           PassSink onPass) {
  Domain domain = current.domain;
  const SolutionState& solution = *current.state.solution;
  std::vector<Conserved> values = solution.values;
  // The solution as handed in: piecewise linear on the mesh before this cycle.
  const InputSolution field(domain.mesh, values);
  pipeline::AdaptRequest request;
  request.options = std::move(options);
  request.options.observer = &observer;
  request.options.onPass = std::move(onPass);
  request.options.roundingLevel = pipeline::roundingLevelFor(solution.header.encoding);
  // A cancellation propagates: the document keeps the mesh it had.
  const pipeline::AdaptCycleOutcome cycle = pipeline::adaptCycle(domain, values, field, request);
  QString note = QString::fromStdString(cycle.stopReason());
  if (smoothing) {
    pipeline::SmoothRequest smooth;
    smooth.options = *smoothing;
    smooth.options.observer = &observer;
    pipeline::smooth(domain.mesh, &values, &field, smooth);
    note += tr("; smoothed (%1 x %2)").arg(smoothing->iterations).arg(smoothing->coefficient);
  }
  AdaptOutcome outcome;
  outcome.cellsBefore = cycle.cellsBefore;
  outcome.maxCells = request.options.maxCells;
  outcome.report = cycle.report;
  outcome.report.worst = cycle.worst();
  DocumentCopy& snapshot = outcome.snapshot;
  snapshot = after(current, std::move(domain));
  snapshot.state.layers.reset();  // adaptation refines wherever the solution asks, the layer too
  snapshot.state.criterion = request.options.criterion;
  snapshot.state.note = note;
  auto state = withValues(solution, std::move(values));
  state->cycle = solution.cycle + 1;
  state->cycleCellsBefore = outcome.cellsBefore;
  state->cycleMaxCells = outcome.maxCells;
  snapshot.state.solution = std::move(state);
  return outcome;
}

}  // namespace harley::ui
