#pragma once
/// \file EditController.h
/// The studio's mesh editing (no widgets): the edits a tool or a command asks for, run through the
/// document's own DomainEditor (Document::edit). Each changes the document's domain in place and enters its
/// history as the edit's own small journal (EditStep: insert <-> remove, move <-> move, swap <-> swap), so
/// undo costs memory in proportion to the edit, never a copy of the mesh. The flow solution's values follow
/// every edit as a VertexAttribute (a new vertex's value is interpolated, a removal compacts). Edits are
/// refused (typed, EditRefusal::Busy) while an engine job runs, and every refusal leaves the mesh as it was.
/// See docs/dev/architecture.md, "Editing in the studio".

#include <QObject>
#include <QString>
#include <functional>
#include <memory>
#include <optional>
#include <utility>

#include "edit/DomainEditor.h"
#include "edit/EditResult.h"
#include "edit/Region.h"
#include "model/Document.h"

namespace harley::ui {

class EditController;

/// A region refinement or smoothing made off the GUI thread (EditController::prepareRegionEdit): the
/// editor's result, its step made on a copy of the domain and undone there again, so it can be redone on
/// the document's own domain, which is in the state the copy was made from.
struct RegionEditOutcome {
  EditResult result;
};

class EditController : public QObject {
  Q_OBJECT
 public:
  explicit EditController(Document* document, QObject* parent = nullptr);

  Document* document() const { return document_; }

  /// Tells whether an engine job runs on the document (edits are refused then).
  void setBusyCheck(std::function<bool()> busy) { busy_ = std::move(busy); }

  // The edits, in the model's coordinates. Each returns the editor's typed result; a refusal leaves the
  // mesh unchanged and is announced by refused().
  EditResult insertVertex(const Point2& p);
  // An edit that would change the domain's shape (a curve corner deleted or moved, a curve point moved off
  // its segment) is refused with EditRefusal::ChangesDomain unless `force`.
  /// Deletes the vertex nearest to p.
  EditResult deleteVertexNear(const Point2& p, bool force = false);
  /// Moves the vertex nearest to `from` to `to`.
  EditResult moveVertex(const Point2& from, const Point2& to, bool force = false);
  /// Moves vertex v (a mesh id) to `to`.
  EditResult moveVertexId(VertexId v, const Point2& to, bool force = false);
  /// Swaps the edge nearest to p.
  EditResult swapEdgeNear(const Point2& p);
  EditResult refineRegion(const Region& region, const RegionRefinementOptions& options);
  EditResult smoothRegion(const Region& region, const RegionSmoothingOptions& options);

  /// The same as a job's work (it runs on a worker; MainWindow::startRegionEdit): the document's domain and
  /// solution are copied when it is prepared, the region edited on the copy with `observer` for progress
  /// and Cancel, and the step undone on the copy. Empty when refused at once (no mesh); the refusal is
  /// announced.
  std::function<RegionEditOutcome(ProgressObserver&)> prepareRegionEdit(
      const Region& region, const RegionRefinementOptions& options);
  std::function<RegionEditOutcome(ProgressObserver&)> prepareRegionEdit(
      const Region& region, const RegionSmoothingOptions& options);
  /// Enters a prepared region edit on the GUI thread: its step is redone on the document's domain (cost in
  /// proportion to what it changed) and becomes one undo command, as any edit. The document must be the
  /// one it was prepared on (the job's revision check).
  EditResult applyRegionEdit(const RegionEditOutcome& outcome);

  /// Picking as the editor does it (changes nothing): the vertex nearest to p, the edge nearest to p.
  VertexId nearestVertex(const Point2& p);
  std::optional<std::pair<VertexId, VertexId>> nearestEdge(const Point2& p);

  /// The undo limit preference (QSettings "editing/undoLimit", 0 = none), applied to the document.
  static int savedUndoLimit();
  void setUndoLimit(int limit);

 signals:
  /// An edit was made (result.ok(), with a step); its message is for the status bar.
  void edited(const harley::EditResult& result);
  /// An edit was refused; the mesh is unchanged.
  void refused(const harley::EditResult& result);

 private:
  EditResult run(EditKind kind, const std::function<EditResult(DomainEditor&)>& edit);
  /// Why an edit cannot start now (a job runs, no mesh), announced; nullopt when it can.
  std::optional<EditResult> refusedNow(EditKind kind);
  std::function<RegionEditOutcome(ProgressObserver&)> prepare(
      EditKind kind, std::function<EditResult(DomainEditor&, ProgressObserver&)> edit);
  void announce(const EditResult& result);
  EditResult refusal(EditKind kind, EditRefusal why, const QString& message);

  Document* document_;
  std::function<bool()> busy_;
};

}  // namespace harley::ui
