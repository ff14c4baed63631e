#include "model/EditController.h"

#include <QSettings>
#include <QtGlobal>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "edit/VertexAttribute.h"
#include "model/EditableMesh.h"
#include "model/PartitionState.h"

namespace harley::ui {

namespace {

Conserved combine(std::span<const Conserved> values, std::span<const double> weights) {
  Conserved sum{0.0, 0.0, 0.0, 0.0};
  for (std::size_t k = 0; k < values.size(); ++k) {
    sum.rho += weights[k] * values[k].rho;
    sum.rhoU += weights[k] * values[k].rhoU;
    sum.rhoV += weights[k] * values[k].rhoV;
    sum.E += weights[k] * values[k].E;
  }
  return sum;
}

std::vector<DomainCurve> domainCurves(const std::vector<std::vector<VertexId>>& curves) {
  std::vector<DomainCurve> out;
  out.reserve(curves.size());
  for (const std::vector<VertexId>& c : curves) out.push_back({c});
  return out;
}

std::vector<std::vector<VertexId>> snapshotCurves(const std::vector<DomainCurve>& curves) {
  std::vector<std::vector<VertexId>> out;
  out.reserve(curves.size());
  for (const DomainCurve& c : curves) out.push_back(c.vertices);
  return out;
}

MeshSnapshot withoutCurves(MeshSnapshot s) {
  s.curves.clear();
  s.curves.shrink_to_fit();
  return s;
}

// Solution values as an attribute of the editor, so the edits change them with the mesh; none without
// values. The document's are its SolutionState's, changed in place (always made non-const:
// model/Document.h); a worker's are its own copy.
struct SolutionAttribute {
  std::optional<VectorAttribute<Conserved>> attribute;
  explicit SolutionAttribute(std::vector<Conserved>* values) {
    if (values) attribute.emplace(*values, combine);
  }
};

std::vector<Conserved>* valuesOf(const MeshSnapshot& s) {
  return s.solution ? &std::const_pointer_cast<SolutionState>(s.solution)->values : nullptr;
}

// The snapshot's mesh when it can be edited in place, else a copy made once by shareMesh (the edit's
// command keeps the original).
std::shared_ptr<const Mesh> editableMeshOf(const MeshSnapshot& s) {
  return editableDomain(s.mesh) ? s.mesh : shareMesh(Mesh(*s.mesh));
}

Domain& withCurves(Domain& domain, const std::vector<std::vector<VertexId>>& curves) {
  domain.curves = domainCurves(curves);
  return domain;
}

// An editor on `domain` in a snapshot's state: its curves and criterion, the solution values attached (the
// same set for an edit, its undo and its redo).
struct SnapshotEditor {
  SnapshotEditor(Domain& domain, const MeshSnapshot& s, std::vector<Conserved>* values)
      : solution(values), editor(withCurves(domain, s.curves), s.criterion) {
    if (solution.attribute) editor.attach(*solution.attribute);
  }
  SolutionAttribute solution;
  DomainEditor editor;
};

const char* commandText(EditKind kind) {
  switch (kind) {
    case EditKind::InsertVertex:
      return QT_TRANSLATE_NOOP("EditController", "Insert vertex");
    case EditKind::DeleteVertex:
      return QT_TRANSLATE_NOOP("EditController", "Delete vertex");
    case EditKind::MoveVertex:
      return QT_TRANSLATE_NOOP("EditController", "Move vertex");
    case EditKind::SwapEdge:
      return QT_TRANSLATE_NOOP("EditController", "Swap edge");
    case EditKind::RefineRegion:
      return QT_TRANSLATE_NOOP("EditController", "Refine region");
    case EditKind::SmoothRegion:
      return QT_TRANSLATE_NOOP("EditController", "Smooth region");
    case EditKind::ReplaceDomain:
      return QT_TRANSLATE_NOOP("EditController", "Replace mesh");
  }
  return "Edit";
}

}  // namespace

EditCommand::EditCommand(EditController* controller, std::shared_ptr<EditStep> step, MeshSnapshot before,
                         MeshSnapshot after, EditChanges changes, const QString& text)
    : QUndoCommand(text),
      controller_(controller),
      step_(std::move(step)),
      before_(withoutCurves(std::move(before))),
      after_(withoutCurves(std::move(after))),
      firstChanges_(std::move(changes)) {}

void EditCommand::redo() {
  if (made_) {
    // The push's redo: the edit is made already; the document shows it now.
    made_ = false;
    controller_->install(after_, firstChanges_);
    firstChanges_ = {};
    return;
  }
  controller_->replay(*this, false);
}

void EditCommand::undo() { controller_->replay(*this, true); }

EditController::EditController(Document* document, QObject* parent) : QObject(parent), document_(document) {
  document_->setUndoLimit(savedUndoLimit());
}

int EditController::savedUndoLimit() { return QSettings().value("editing/undoLimit", 200).toInt(); }

void EditController::setUndoLimit(int limit) {
  QSettings().setValue("editing/undoLimit", std::max(0, limit));
  document_->setUndoLimit(limit);
}

EditResult EditController::refusal(EditKind kind, EditRefusal why, const QString& message) {
  EditResult r;
  r.kind = kind;
  r.refusal = why;
  r.message = message.toStdString();
  emit refused(r);
  return r;
}

std::optional<EditResult> EditController::refusedNow(EditKind kind) {
  if (busy_ && busy_())
    return refusal(kind, EditRefusal::Busy,
                   tr("%1 refused: an operation is running; wait for it or cancel it (Esc).")
                       .arg(tr(commandText(kind))));
  if (!document_->hasMesh())
    return refusal(kind, EditRefusal::NoMesh,
                   tr("%1 refused: there is no mesh to edit.").arg(tr(commandText(kind))));
  return std::nullopt;
}

EditResult EditController::run(EditKind kind, const std::function<EditResult(DomainEditor&)>& edit) {
  if (std::optional<EditResult> no = refusedNow(kind)) return *no;
  document_->prepareInPlaceEdit();
  const MeshSnapshot before = document_->mesh();
  const std::shared_ptr<const Mesh> mesh = editableMeshOf(before);
  Domain& domain = *editableDomain(mesh);
  if (before.solution && before.solution->values.size() != domain.mesh.vertexCount())
    return refusal(kind, EditRefusal::InvalidOptions,
                   tr("%1 refused: the solution has %2 values for %3 vertices.")
                       .arg(tr(commandText(kind)))
                       .arg(before.solution->values.size())
                       .arg(domain.mesh.vertexCount()));
  SnapshotEditor e(domain, before, valuesOf(before));
  EditResult result = edit(e.editor);
  result.kind = kind;
  if (!result.ok()) {
    emit refused(result);
    return result;
  }
  if (!result.step) return result;  // nothing changed: nothing to undo
  commit(result, before, mesh);
  return result;
}

void EditController::commit(EditResult& result, const MeshSnapshot& before,
                            std::shared_ptr<const Mesh> mesh) {
  MeshSnapshot after = before;
  after.mesh = std::move(mesh);
  after.gridPointCount = 0;  // the numbering is no longer the grid file's
  after.partition.reset();   // its parts are of the cells before the edit (undo brings them back)
  after.note = QString::fromStdString(result.message);
  document_->undoStack()->push(new EditCommand(this, result.step, before, std::move(after), result.changes,
                                               tr(commandText(result.kind))));
  emit edited(result);
}

std::function<RegionEditOutcome(ProgressObserver&)> EditController::prepare(
    EditKind kind, std::function<EditResult(DomainEditor&, ProgressObserver&)> edit) {
  if (refusedNow(kind)) return {};
  const MeshSnapshot before = document_->mesh();
  return [before, kind, edit = std::move(edit)](ProgressObserver& observer) {
    // The worker's own copy of the document's mesh and solution values; its curves are the snapshot's
    // (the shared domain's curves are the GUI thread's working copy, never read here).
    Domain copy;
    copy.mesh = *before.mesh;
    std::vector<Conserved> values = before.solution ? before.solution->values : std::vector<Conserved>();
    SnapshotEditor e(copy, before, before.solution ? &values : nullptr);
    RegionEditOutcome outcome{edit(e.editor, observer)};
    outcome.result.kind = kind;
    // Undone on the copy, the step holds the edit's results, ready to be redone on the document's domain.
    if (outcome.result.ok() && outcome.result.step) (void)e.editor.undo(*outcome.result.step);
    return outcome;
  };
}

std::function<RegionEditOutcome(ProgressObserver&)> EditController::prepareRegionEdit(
    const Region& region, const RegionRefinementOptions& options) {
  return prepare(EditKind::RefineRegion, [region, options](DomainEditor& e, ProgressObserver& observer) {
    RegionRefinementOptions o = options;
    o.refinement.observer = &observer;
    return e.refineRegion(region, o);
  });
}

std::function<RegionEditOutcome(ProgressObserver&)> EditController::prepareRegionEdit(
    const Region& region, const RegionSmoothingOptions& options) {
  return prepare(EditKind::SmoothRegion, [region, options](DomainEditor& e, ProgressObserver& observer) {
    RegionSmoothingOptions o = options;
    o.observer = &observer;
    return e.smoothRegion(region, o);
  });
}

EditResult EditController::applyRegionEdit(const RegionEditOutcome& outcome) {
  EditResult result = outcome.result;
  if (!result.ok()) {
    emit refused(result);
    return result;
  }
  if (!result.step) return result;  // nothing changed
  document_->prepareInPlaceEdit();
  const MeshSnapshot before = document_->mesh();
  const std::shared_ptr<const Mesh> mesh = editableMeshOf(before);
  SnapshotEditor e(*editableDomain(mesh), before, valuesOf(before));
  try {
    result.changes = e.editor.redo(*result.step).changes;
  } catch (const std::logic_error&) {
    // Only if the mesh changed after the copy was made, which the job's revision check rules out.
    return refusal(
        result.kind, EditRefusal::InvalidOptions,
        tr("%1 refused: the mesh changed while it was being made.").arg(tr(commandText(result.kind))));
  }
  commit(result, before, mesh);
  return result;
}

void EditController::install(const MeshSnapshot& snapshot, const EditChanges& changes) {
  MeshSnapshot s = snapshot;
  if (const Domain* domain = editableDomain(s.mesh)) s.curves = snapshotCurves(domain->curves);
  document_->setEditedMesh(std::move(s), changes);
}

void EditController::replay(EditCommand& command, bool undo) {
  // Stack order: the document shows the state this command left (undo) or the one before it (redo).
  const MeshSnapshot& current = document_->mesh();
  const std::shared_ptr<const Mesh>& mesh = command.after_.mesh;
  Domain* domain = editableDomain(mesh);
  if (!domain || current.mesh != (undo ? command.after_.mesh : command.before_.mesh)) {
    qWarning("EditController: an edit undone or redone out of stack order was ignored");
    return;
  }
  document_->prepareInPlaceEdit();
  SnapshotEditor e(*domain, current, valuesOf(current));
  try {
    const EditResult r = undo ? e.editor.undo(*command.step_) : e.editor.redo(*command.step_);
    install(undo ? command.before_ : command.after_, r.changes);
  } catch (const std::logic_error& e) {
    qWarning("EditController: %s", e.what());
  }
}

EditResult EditController::insertVertex(const Point2& p) {
  return run(EditKind::InsertVertex, [&](DomainEditor& e) { return e.insertVertex(p); });
}

EditResult EditController::deleteVertexNear(const Point2& p, bool force) {
  return run(EditKind::DeleteVertex, [&](DomainEditor& e) {
    const VertexId v = e.nearestVertex(p);
    DeleteOptions options;
    options.force = force;
    return e.deleteVertex(v, options);
  });
}

EditResult EditController::moveVertex(const Point2& from, const Point2& to, bool force) {
  return run(EditKind::MoveVertex, [&](DomainEditor& e) {
    MoveOptions options;
    options.force = force;
    return e.moveVertex(e.nearestVertex(from), to, options);
  });
}

EditResult EditController::moveVertexId(VertexId v, const Point2& to, bool force) {
  return run(EditKind::MoveVertex, [&](DomainEditor& e) {
    MoveOptions options;
    options.force = force;
    return e.moveVertex(v, to, options);
  });
}

EditResult EditController::swapEdgeNear(const Point2& p) {
  return run(EditKind::SwapEdge, [&](DomainEditor& e) {
    const auto edge = e.nearestEdge(p);
    if (!edge) return e.swapEdge(kNoId, kNoId);
    return e.swapEdge(edge->first, edge->second);
  });
}

EditResult EditController::refineRegion(const Region& region, const RegionRefinementOptions& options) {
  return run(EditKind::RefineRegion, [&](DomainEditor& e) { return e.refineRegion(region, options); });
}

EditResult EditController::smoothRegion(const Region& region, const RegionSmoothingOptions& options) {
  return run(EditKind::SmoothRegion, [&](DomainEditor& e) { return e.smoothRegion(region, options); });
}

VertexId EditController::nearestVertex(const Point2& p) {
  if (!document_->hasMesh()) return kNoId;
  const MeshSnapshot& s = document_->mesh();
  if (Domain* domain = editableDomain(s.mesh)) {
    DomainEditor editor(withCurves(*domain, s.curves), s.criterion);
    return editor.nearestVertex(p);
  }
  // A mesh the controller has not copied yet: the nearest corner of a cell, by a scan.
  const Mesh& m = *s.mesh;
  VertexId best = kNoId;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    for (VertexId v : m.triangle(t).v) {
      const double d = std::hypot(m.point(v).x - p.x, m.point(v).y - p.y);
      if (d < bestDistance) {
        bestDistance = d;
        best = v;
      }
    }
  }
  return best;
}

std::optional<std::pair<VertexId, VertexId>> EditController::nearestEdge(const Point2& p) {
  if (!document_->hasMesh()) return std::nullopt;
  const MeshSnapshot& s = document_->mesh();
  Domain* domain = editableDomain(s.mesh);
  if (!domain) return std::nullopt;
  DomainEditor editor(withCurves(*domain, s.curves), s.criterion);
  return editor.nearestEdge(p);
}

}  // namespace harley::ui
