#include "model/EditController.h"

#include <QSettings>
#include <QtGlobal>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "edit/VertexAttribute.h"
#include "model/DeferredCopy.h"
#include "model/PartitionState.h"
#include "model/Picking.h"

namespace harley::ui {

namespace {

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
    case EditKind::SetMarkers:
      return QT_TRANSLATE_NOOP("EditController", "Name curve");
  }
  return "Edit";
}

}  // namespace

EditController::EditController(Document* document, QObject* parent) : QObject(parent), document_(document) {
  document_->setUndoLimit(savedUndoLimit());
  // The edits' messages number vertices as the exported grid does (and the Properties panel and the pick
  // text): on the domain as it is when the message is made (a deleted vertex before it goes).
  document_->editor().setVertexNumbering([document](VertexId v) {
    const std::vector<std::size_t> ids = gridVertexIds(document->view());
    return v < ids.size() ? ids[v] : std::size_t(0);
  });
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
  const Document& d = *document_;
  if (d.state().solution && d.state().solution->values.size() != d.domain().mesh.vertexCount())
    return refusal(kind, EditRefusal::InvalidOptions,
                   tr("%1 refused: the solution has %2 values for %3 vertices.")
                       .arg(tr(commandText(kind)))
                       .arg(d.state().solution->values.size())
                       .arg(d.domain().mesh.vertexCount()));
  EditResult result = document_->edit(
      [&](DomainEditor& editor) {
        EditResult r = edit(editor);
        r.kind = kind;
        return r;
      },
      tr(commandText(kind)));
  announce(result);
  return result;
}

void EditController::announce(const EditResult& result) {
  if (!result.ok())
    emit refused(result);
  else if (result.step)
    emit edited(result);
}

std::function<RegionEditOutcome(ProgressObserver&)> EditController::prepare(
    EditKind kind, std::function<EditResult(DomainEditor&, ProgressObserver&)> edit) {
  if (refusedNow(kind)) return {};
  // The worker's own copy of the document's domain and solution values as they are now, made by the worker.
  const std::shared_ptr<DeferredCopy> deferred = document_->deferredCopy();
  return [deferred, kind, edit = std::move(edit)](ProgressObserver& observer) {
    DocumentCopy& copy = deferred->get();
    const DocumentState& state = copy.state;
    DomainEditor editor(copy.domain, state.criterion);
    std::optional<VectorAttribute<Conserved>> values;
    if (state.solution) {
      values.emplace(state.solution->values, combineConserved);
      editor.attach(*values);
    }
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
  try {
    result = document_->redoPrepared(std::move(result), tr(commandText(outcome.result.kind)));
  } catch (const std::logic_error&) {
    // Only if the mesh changed after the copy was made, which the job's revision check rules out.
    return refusal(outcome.result.kind, EditRefusal::InvalidOptions,
                   tr("%1 refused: the mesh changed while it was being made.")
                       .arg(tr(commandText(outcome.result.kind))));
  }
  emit edited(result);
  return result;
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
  return document_->editor().nearestVertex(p);
}

std::optional<std::pair<VertexId, VertexId>> EditController::nearestEdge(const Point2& p) {
  if (!document_->hasMesh()) return std::nullopt;
  return document_->editor().nearestEdge(p);
}

}  // namespace harley::ui
