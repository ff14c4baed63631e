#include "model/MeshOperations.h"

#include <QObject>
#include <QStringList>
#include <utility>

#include "model/EditableMesh.h"
#include "pipeline/AdaptCycle.h"
#include "pipeline/Refine.h"
#include "pipeline/Smooth.h"
#include "solution/InputSolution.h"

namespace harley::ui {

namespace {

QString tr(const char* text) { return QObject::tr(text); }

std::shared_ptr<const SolutionState> withValues(const SolutionState& old, std::vector<Conserved> values) {
  auto state = std::make_shared<SolutionState>(old);
  state->values = std::move(values);
  return state;
}

// The snapshot's domain, the worker's own copy: the document keeps the original.
Domain domainOf(const MeshSnapshot& snapshot) {
  Domain domain;
  domain.mesh = *snapshot.mesh;
  domain.curves = domainCurves(snapshot.curves);
  return domain;
}

// A snapshot of a new mesh made from `current`: no longer the grid file as read.
MeshSnapshot after(const MeshSnapshot& current, Domain&& domain) {
  MeshSnapshot snapshot = current;
  snapshot.gridPointCount = 0;
  snapshot.curves = curveVertices(domain.curves);
  snapshot.mesh = shareMesh(std::move(domain.mesh));
  return snapshot;
}

}  // namespace

MeshOutcome triangulateSnapshot(const PointInput& input, pipeline::TriangulateRequest request) {
  pipeline::TriangulateOutcome outcome = pipeline::triangulateInput(input, request);
  MeshSnapshot snapshot;
  snapshot.criterion = request.criterion;
  const Domain& d = outcome.domain;
  QStringList notes;
  if (d.interiorOutside) notes << tr("%1 interior points outside the domain skipped").arg(d.interiorOutside);
  if (d.interiorOnCurve) notes << tr("%1 interior points on a curve skipped").arg(d.interiorOnCurve);
  const std::size_t merged = outcome.pointCloud() ? outcome.cloudDuplicates : d.interiorDuplicates;
  if (merged) notes << tr("%1 duplicate points merged").arg(merged);
  snapshot.note = notes.join(", ");
  snapshot.curves = curveVertices(outcome.domain.curves);
  snapshot.mesh = shareMesh(std::move(outcome.domain.mesh));
  return MeshOutcome{snapshot};
}

MeshOutcome refineSnapshot(const MeshSnapshot& current, RefinementOptions options, ProgressObserver& observer,
                           PassSink onPass) {
  Domain domain = domainOf(current);
  pipeline::RefineRequest request;
  request.options = std::move(options);
  request.options.observer = &observer;
  request.options.onPass = std::move(onPass);
  request.keepOnCancel = true;
  std::vector<Conserved> values;
  if (current.solution) values = current.solution->values;
  const pipeline::RefineOutcome outcome =
      pipeline::refine(domain, current.solution ? &values : nullptr, request);
  MeshSnapshot snapshot = after(current, std::move(domain));
  snapshot.criterion = request.options.criterion;
  snapshot.note = outcome.cancelled ? tr("cancelled; the mesh so far is kept")
                                    : QString::fromStdString(outcome.report.stopReason);
  if (current.solution) snapshot.solution = withValues(*current.solution, std::move(values));
  return MeshOutcome{snapshot};
}

MeshOutcome smoothSnapshot(const MeshSnapshot& current, SmoothingOptions options,
                           ProgressObserver& observer) {
  Mesh mesh = *current.mesh;
  pipeline::SmoothRequest request;
  request.options = options;
  request.options.observer = &observer;
  std::vector<Conserved> values;
  if (current.solution) values = current.solution->values;
  const pipeline::SmoothOutcome outcome =
      pipeline::smooth(mesh, current.solution ? &values : nullptr, nullptr, request);
  MeshSnapshot snapshot = current;
  snapshot.gridPointCount = 0;
  if (current.solution) {
    snapshot.solution = withValues(*current.solution, std::move(values));
    snapshot.note = tr("smoothed; the solution interpolated again at the moved vertices");
  } else {
    snapshot.note = tr("%1 moves, %2 refused as they would fold a cell")
                        .arg(outcome.report.moved)
                        .arg(outcome.report.refused);
  }
  snapshot.mesh = shareMesh(std::move(mesh));
  return MeshOutcome{snapshot};
}

AdaptOutcome adaptSnapshot(const MeshSnapshot& current, AdaptationOptions options,
                           const std::optional<SmoothingOptions>& smoothing, ProgressObserver& observer,
                           PassSink onPass) {
  Domain domain = domainOf(current);
  std::vector<Conserved> values = current.solution->values;
  // The solution as handed in: piecewise linear on the mesh before this cycle.
  const InputSolution field(domain.mesh, values);
  pipeline::AdaptRequest request;
  request.options = std::move(options);
  request.options.observer = &observer;
  request.options.onPass = std::move(onPass);
  request.options.roundingLevel = pipeline::roundingLevelFor(current.solution->header.encoding);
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
  MeshSnapshot& snapshot = outcome.snapshot;
  snapshot = after(current, std::move(domain));
  snapshot.criterion = request.options.criterion;
  snapshot.note = note;
  auto state = std::make_shared<SolutionState>(*current.solution);
  state->values = std::move(values);
  state->cycle = current.solution->cycle + 1;
  state->cycleCellsBefore = outcome.cellsBefore;
  state->cycleMaxCells = outcome.maxCells;
  snapshot.solution = std::move(state);
  return outcome;
}

}  // namespace harley::ui
