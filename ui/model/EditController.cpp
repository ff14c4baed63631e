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

// The solution's values, which the edits change in place with the mesh (SolutionState is always made
// non-const: model/Document.h), as an attribute of the editor; none when the snapshot has no solution.
struct SolutionAttribute {
  std::optional<VectorAttribute<Conserved>> attribute;
  explicit SolutionAttribute(const MeshSnapshot& s) {
    if (!s.solution) return;
    auto state = std::const_pointer_cast<SolutionState>(s.solution);
    attribute.emplace(state->values, combine);
  }
  void attachTo(DomainEditor& editor) {
    if (attribute) editor.attach(*attribute);
  }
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

EditResult EditController::run(EditKind kind, const std::function<EditResult(DomainEditor&)>& edit) {
  if (busy_ && busy_())
    return refusal(kind, EditRefusal::Busy,
                   tr("%1 refused: an operation is running; wait for it or cancel it (Esc).")
                       .arg(tr(commandText(kind))));
  if (!document_->hasMesh())
    return refusal(kind, EditRefusal::NoMesh,
                   tr("%1 refused: there is no mesh to edit.").arg(tr(commandText(kind))));
  document_->prepareInPlaceEdit();
  const MeshSnapshot before = document_->mesh();
  std::shared_ptr<const Mesh> mesh = before.mesh;
  Domain* domain = editableDomain(mesh);
  if (!domain) {
    // A mesh not made by shareMesh: edited in a copy made once (this edit's command keeps the original).
    mesh = shareMesh(Mesh(*before.mesh));
    domain = editableDomain(mesh);
  }
  domain->curves = domainCurves(before.curves);
  DomainEditor editor(*domain, before.criterion);
  SolutionAttribute solution(before);
  if (solution.attribute && solution.attribute->size() != domain->mesh.vertexCount())
    return refusal(kind, EditRefusal::InvalidOptions,
                   tr("%1 refused: the solution has %2 values for %3 vertices.")
                       .arg(tr(commandText(kind)))
                       .arg(solution.attribute->size())
                       .arg(domain->mesh.vertexCount()));
  solution.attachTo(editor);
  EditResult result = edit(editor);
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
  if (!document_->hasMesh()) {
    refusal(kind, EditRefusal::NoMesh,
            tr("%1 refused: there is no mesh to edit.").arg(tr(commandText(kind))));
    return {};
  }
  const MeshSnapshot before = document_->mesh();
  return [before, kind, edit = std::move(edit)](ProgressObserver& observer) {
    // The copy the worker edits: the document's domain as it is (curves from the snapshot), its solution.
    const Domain* shared = editableDomain(before.mesh);
    Domain copy = shared ? *shared : Domain{};
    if (!shared) copy.mesh = *before.mesh;
    copy.curves = domainCurves(before.curves);
    std::vector<Conserved> values;
    std::optional<VectorAttribute<Conserved>> solution;
    if (before.solution) {
      values = before.solution->values;
      solution.emplace(values, combine);
    }
    DomainEditor editor(copy, before.criterion);
    if (solution) editor.attach(*solution);
    RegionEditOutcome outcome{edit(editor, observer)};
    outcome.result.kind = kind;
    // Undone on the copy, the step holds the edit's results, ready to be redone on the document's domain.
    if (outcome.result.ok() && outcome.result.step) (void)editor.undo(*outcome.result.step);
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
  std::shared_ptr<const Mesh> mesh = before.mesh;
  Domain* domain = editableDomain(mesh);
  if (!domain) {
    mesh = shareMesh(Mesh(*before.mesh));
    domain = editableDomain(mesh);
  }
  domain->curves = domainCurves(before.curves);
  DomainEditor editor(*domain, before.criterion);
  SolutionAttribute solution(before);
  solution.attachTo(editor);
  try {
    result.changes = editor.redo(*result.step).changes;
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
  domain->curves = domainCurves(current.curves);
  DomainEditor editor(*domain, current.criterion);
  SolutionAttribute solution(current);
  solution.attachTo(editor);
  try {
    const EditResult r = undo ? editor.undo(*command.step_) : editor.redo(*command.step_);
    install(undo ? command.before_ : command.after_, r.changes);
  } catch (const std::logic_error& e) {
    qWarning("EditController: %s", e.what());
  }
}

EditResult EditController::insertVertex(const Point2& p) {
  return run(EditKind::InsertVertex, [&](DomainEditor& e) { return e.insertVertex(p); });
}

EditResult EditController::deleteVertexNear(const Point2& p) {
  return run(EditKind::DeleteVertex, [&](DomainEditor& e) {
    const VertexId v = e.nearestVertex(p);
    return e.deleteVertex(v);
  });
}

EditResult EditController::moveVertex(const Point2& from, const Point2& to) {
  return run(EditKind::MoveVertex, [&](DomainEditor& e) { return e.moveVertex(e.nearestVertex(from), to); });
}

EditResult EditController::moveVertexId(VertexId v, const Point2& to) {
  return run(EditKind::MoveVertex, [&](DomainEditor& e) { return e.moveVertex(v, to); });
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
    domain->curves = domainCurves(s.curves);
    DomainEditor editor(*domain, s.criterion);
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
  domain->curves = domainCurves(s.curves);
  DomainEditor editor(*domain, s.criterion);
  return editor.nearestEdge(p);
}

}  // namespace harley::ui
