#pragma once
/// \file Document.h
/// The studio's one document (docs/dev/architecture.md, "The studio's document"): the input (curves and
/// points) and ONE mutable domain (mesh and curves) with what goes with it (DocumentState: the criterion,
/// the flow solution's values per vertex, the partition), and the undo history of every change.
///
/// The undo history is the engine's (core/edit/EditHistory): an edit's step is its own small journal, a
/// whole-domain operation's (triangulate, refine, smooth, adapt, restore) is a replacement step that keeps
/// the domain it replaced (moved, never copied). QUndoStack is only the face the menus and the undo view
/// see: one DocumentCommand per change, which undoes the history's newest step and puts back the small
/// state before it. Readers on the GUI thread see the document through view(); a worker reads its own
/// copy, a deferredCopy() it makes when it starts (the document makes any not made yet before it changes),
/// so the document may change meanwhile, and its result comes back through commitDomain, commitState or
/// edit. Views and panels listen to changed(); whoever reads the document off the GUI thread stops on
/// aboutToChange(), which is always followed by changed() or, when the change did not happen (a refused
/// edit), by changeAbandoned().

#include <QObject>
#include <QString>
#include <QUndoCommand>
#include <QUndoStack>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "domain/DomainTriangulation.h"
#include "edit/DomainEditor.h"
#include "edit/EditHistory.h"
#include "edit/EditResult.h"
#include "io/Markers.h"
#include "io/PointFile.h"
#include "io/Solution.h"
#include "mesh/Mesh.h"
#include "solution/FlowState.h"
#include "triangulate/SwapCriterion.h"

namespace harley::ui {

struct PartitionState;  // model/PartitionState.h
struct LayerState;      // model/LayerState.h
class DeferredCopy;     // model/DeferredCopy.h

/// A flow solution on the document's mesh.
struct SolutionState {
  /// The solution file's header: fsmach, alpha, re, time, and the encoding it was read in (which exports
  /// keep). Its values are left empty: they live below, per mesh vertex.
  Solution header;
  /// U per MESH VERTEX ID, one per mesh vertex. Vertices of no cell (the box corners round the curves)
  /// carry a copy of a real vertex's value; nothing shows or exports them as data of the domain.
  std::vector<Conserved> values;
  double gamma = kDefaultGamma;
  /// The file the solution was read from.
  QString path;
  /// Adaptation cycles made on it since it was read.
  int cycle = 0;
  /// For an adaptation's result (cycle > 0): the cells the cycle started from and its cell limit (0 = none),
  /// so "Adapt again" can grow the limit by the same factor.
  std::size_t cycleCellsBefore = 0, cycleMaxCells = 0;
};

/// How the solution's values are interpolated at a new or moved vertex (the editor's VertexAttribute): the
/// weighted sum of each conserved variable.
Conserved combineConserved(std::span<const Conserved> values, std::span<const double> weights);

/// What the document holds beside its domain: small, so each undo command keeps it whole, before and after.
struct DocumentState {
  SwapCriterion criterion = SwapCriterion::MaxMin;
  /// A note for the status bar (skipped points, why refinement stopped, ...).
  QString note;
  /// The flow solution (null when there is none). Its values are the document's per-vertex attribute:
  /// edits change them in place with the mesh, in undo-stack order (so every state that shares it holds
  /// the values that state had whenever it is current again).
  std::shared_ptr<SolutionState> solution;
  /// The partition of the current mesh (null when there is none): any change of the domain drops it, and
  /// undo brings it back with the state it belonged to.
  std::shared_ptr<const PartitionState> partition;
  /// The boundary layer grown in the mesh (null when there is none): refinement and smoothing keep it, an
  /// edit drops it (undo brings it back), a new mesh has none.
  std::shared_ptr<const LayerState> layers;
  /// For a mesh that is a grid file as it was read: the grid's point count, and mesh vertex i is grid point
  /// i, so a solution file for that grid can be opened on it. 0 for any other mesh (every operation that
  /// makes a new mesh clears it).
  std::size_t gridPointCount = 0;
};

/// A read-only view of a mesh and what goes with it: the live document's (Document::view(), valid until
/// its next change, on the GUI thread) or a worker's copy's (DocumentCopy::view()).
struct DocumentView {
  const Domain* domain = nullptr;  ///< null when there is no mesh
  const Mesh* mesh = nullptr;      ///< &domain->mesh, or null
  /// For a domain bounded by curves: each curve's vertices in boundary order (domain on the left), the
  /// outer one last. Empty for a point cloud, whose boundary is its convex hull.
  std::span<const DomainCurve> curves;
  SwapCriterion criterion = SwapCriterion::MaxMin;
  QString note;
  const SolutionState* solution = nullptr;
  const PartitionState* partition = nullptr;
  std::size_t gridPointCount = 0;
};

/// A document's mesh taken by value: what a worker reads while the document goes on (a copy of the domain
/// and of the solution's values), what a job or a file reader hands back to be committed.
struct DocumentCopy {
  Domain domain;
  DocumentState state;
  bool hasMesh() const { return domain.mesh.triangleSlotCount() > 0; }
  DocumentView view() const;
};

class Document;

/// The one undo command: a change of the document (an edit, a whole-domain operation, a state change such
/// as a partition), undone and redone by the document in stack order.
class DocumentCommand final : public QUndoCommand {
 public:
  DocumentCommand(Document* document, bool hasStep, DocumentState before, DocumentState after,
                  const QString& text);
  void undo() override;
  void redo() override;

 private:
  friend class Document;
  Document* document_;
  bool hasStep_;  ///< the change has a step in the document's EditHistory (false: the state alone changed)
  DocumentState before_, after_;
  bool made_ = true;  ///< the next redo() is the push's: the change is made already
};

class Document : public QObject {
  Q_OBJECT
 public:
  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  const PointInput& input() const { return input_; }
  bool hasInput() const { return !input_.interior.empty() || !input_.curves.empty(); }
  /// The file the input came from (empty for input made in memory).
  const QString& inputPath() const { return inputPath_; }
  /// Replaces the whole document (input and mesh); the undo history starts afresh. Callers read and check
  /// a file completely before calling this, so a bad file never costs the user the document they had.
  /// `markers` name the input's curves (the sidecar's, an airfoil's); missing ones are the defaults. Before
  /// a mesh is made they live in the (empty) domain, so a marker edit is an undo step as after it, and the
  /// triangulation takes them (Domain::markers).
  void replaceInput(PointInput input, const QString& path, std::vector<Marker> markers = {});
  /// Replaces the whole document with a mesh read from a grid file (no input points).
  void replaceWithMesh(DocumentCopy mesh, const QString& path);

  bool hasMesh() const { return domain_.mesh.triangleSlotCount() > 0; }
  const Domain& domain() const { return domain_; }
  const DocumentState& state() const { return state_; }
  /// The mesh and what goes with it, as readers on the GUI thread see it (until the next change).
  DocumentView view() const;
  /// Its own copy of the mesh, curves and solution, made now.
  DocumentCopy copy() const;
  /// The same copy, made by the worker that reads it (jobs, exports, the autosave, region edits: their
  /// starts on the GUI thread copy nothing) and always of the document as it is now: before its next change
  /// the document makes it on the GUI thread unless a worker has (model/DeferredCopy.h).
  std::shared_ptr<DeferredCopy> deferredCopy() const;

  /// Enters a whole-domain operation's result as one undo step (a replacement step: the domain before is
  /// kept, moved). `result.state` becomes the state (the partition is dropped unless it was made on it).
  void commitDomain(DocumentCopy result, const QString& text);
  /// The curves the markers belong to: the domain's when there is a mesh with curves, else the input's.
  std::size_t markedCurveCount() const;
  /// Gives curve `curve` (0-based) `marker` as one undo step (a replacement of the domain by a copy with
  /// the new marker, so undo and redo give the very same domain back); the state, partition included, is
  /// kept. std::out_of_range for a curve the document does not have.
  void setMarker(std::size_t curve, const Marker& marker, const QString& text);
  /// Enters a change of the state alone (a partition, a solution opened on the mesh) as one undo step.
  void commitState(DocumentState after, const QString& text);
  /// Runs one edit through the document's editor (its curves, its criterion, the solution's values
  /// attached) and, when it made a step, enters it as one undo step with `text`; the state after it has
  /// `note` and no partition (the parts were of the cells before). A refusal changes nothing.
  EditResult edit(const std::function<EditResult(DomainEditor&)>& run, const QString& text);
  /// Redoes a step prepared on a copy of this document (and undone there: see EditController's region
  /// edits) and enters it like edit(). std::logic_error when the domain is not the one it was made on.
  EditResult redoPrepared(EditResult prepared, const QString& text);
  /// Picking through the document's editor (changes nothing).
  DomainEditor& editor() { return editor_; }

  /// During changed() for an edit or its undo or redo: what it changed; null for any other change.
  const EditChanges* editChanges() const { return editChanges_; }

  /// Counts every change (a new file, every committed change, undo and redo): a job remembers it when it
  /// starts and enters its result only into the document it started from, unchanged since.
  quint64 revision() const { return revision_; }

  QUndoStack* undoStack() { return &undoStack_; }
  /// The engine's history of steps behind the undo stack (its memory, in the editing benchmark).
  const EditHistory& history() const { return history_; }
  /// True when the mesh changed since it was last exported or loaded.
  bool isModified() const { return !undoStack_.isClean(); }
  void markSaved() { undoStack_.setClean(); }
  /// The most undo steps kept (0 = no limit). QUndoStack takes a new limit only while it is empty, so a
  /// change applies at once when it is, else from the next file opened.
  void setUndoLimit(int limit);
  int undoLimit() const { return undoLimit_; }

 signals:
  /// Anything in the document changed (input, mesh, or both).
  void changed();
  /// The whole document was replaced (a new file): emitted after changed(); the view refits its camera then
  /// and only then (or on request), so undo, redo and every operation keep the user's view.
  void replaced();
  /// The domain or its solution is about to be written to: whoever reads them off the GUI thread (the
  /// quality panel's task) must finish before returning (connect directly). Exactly one of changed() and
  /// changeAbandoned() follows, before the call that announced the change returns (only the document's
  /// destructor announces and ends nothing).
  void aboutToChange();
  /// The change aboutToChange() announced did not happen: the editor refused the edit or it changed
  /// nothing, a prepared edit was of another mesh, an undo or redo found no step. The domain and the state
  /// are as they were before the announcement and revision() is the same; whoever stopped reading on
  /// aboutToChange() may read again (the statistics panels ask again for what they dropped).
  void changeAbandoned();

 private:
  friend class DocumentCommand;
  class ChangeAnnouncement;  // aboutToChange() now, changeAbandoned() at the end unless changed() came
  void undoCommand(DocumentCommand& command);
  void redoCommand(DocumentCommand& command);
  /// Attaches the solution's values to the editor (a step is undone and redone with the attributes it was
  /// made with: edits with the solution's, replacements with none, as they keep the state whole).
  void attachValues(bool forEdit);
  void pushEdit(EditResult& result, const QString& text);
  void install(DocumentState state, const EditChanges* changes);
  void clearHistory();
  /// On aboutToChange, before any other listener: every deferred copy still wanted is made (or its
  /// worker's making of it awaited).
  void makeDeferredCopies();

  PointInput input_;
  QString inputPath_;
  Domain domain_;
  DocumentState state_;
  DomainEditor editor_;
  EditHistory history_{0};
  std::unique_ptr<VertexAttribute> values_;  ///< the solution's values as the editor's attribute
  QUndoStack undoStack_;
  quint64 revision_ = 0;
  const EditChanges* editChanges_ = nullptr;
  const EditChanges* pendingChanges_ = nullptr;  ///< what the edit being pushed changed
  int undoLimit_ = 0;
  mutable std::vector<std::weak_ptr<DeferredCopy>> deferred_;  ///< GUI thread only
};

}  // namespace harley::ui
