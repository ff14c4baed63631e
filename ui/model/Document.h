#pragma once
/// \file Document.h
/// The studio's one document: the input (curves and points) and the current mesh, with the undo stack of
/// every mesh-changing operation. Views and panels listen to changed().

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <memory>
#include <vector>

#include "edit/EditResult.h"
#include "io/PointFile.h"
#include "io/Solution.h"
#include "mesh/Mesh.h"
#include "solution/FlowState.h"
#include "triangulate/SwapCriterion.h"

namespace harley::ui {

struct PartitionState;  // model/PartitionState.h

/// A flow solution on a snapshot's mesh: shared like the mesh, so it follows undo with it. Always made
/// non-const (std::make_shared<SolutionState>): the edit controller's commands keep `values` in step with
/// an in-place edit of the mesh, as they do the mesh.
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

/// A mesh as the document holds it: shared between the document, undo commands and views, so undo and redo
/// swap pointers instead of copying meshes. Readers see it const. The one writer is the edit controller,
/// whose undo commands change a mesh made by shareMesh in place (model/EditableMesh.h): a mesh's contents
/// are a function of the undo stack's index, so a snapshot is consistent whenever its command reinstalls it.
/// Off the GUI thread, a snapshot's mesh or solution is read only by an EngineJob (edits are refused while
/// one runs) or by a reader that finishes on aboutToEditInPlace() (the autosave writer).
struct MeshSnapshot {
  std::shared_ptr<const Mesh> mesh;
  /// For a domain bounded by curves: each curve's vertices in boundary order (domain on the left), the
  /// outer one last. Empty for a point cloud, whose boundary is its convex hull.
  std::vector<std::vector<VertexId>> curves;
  SwapCriterion criterion = SwapCriterion::MaxMin;
  /// A note for the status bar (skipped points, why refinement stopped, ...).
  QString note;
  /// The flow solution on this mesh (null when there is none).
  std::shared_ptr<const SolutionState> solution;
  /// The partition of this mesh (null when there is none): shared and immutable like the solution, so
  /// partitioning is one undo step; kept only while the snapshot holds the mesh it was made on.
  std::shared_ptr<const PartitionState> partition;
  /// For a mesh that is a grid file as it was read: the grid's point count, and mesh vertex i is grid point
  /// i, so a solution file for that grid can be opened on it. 0 for any other mesh (every operation that
  /// makes a new mesh clears it).
  std::size_t gridPointCount = 0;
};

class Document : public QObject {
  Q_OBJECT
 public:
  explicit Document(QObject* parent = nullptr);

  const PointInput& input() const { return input_; }
  bool hasInput() const { return !input_.interior.empty() || !input_.curves.empty(); }
  /// The file the input came from (empty for input made in memory).
  const QString& inputPath() const { return inputPath_; }
  /// Replaces the whole document (input and mesh); the undo history starts afresh. Callers read and check
  /// a file completely before calling this, so a bad file never costs the user the document they had.
  void replaceInput(PointInput input, const QString& path);
  /// Replaces the whole document with a mesh read from a grid file (no input points).
  void replaceWithMesh(MeshSnapshot mesh, const QString& path);

  const MeshSnapshot& mesh() const { return mesh_; }
  bool hasMesh() const { return static_cast<bool>(mesh_.mesh); }
  /// Sets the current mesh; only undo commands call this (see Commands.h). A partition made on another mesh
  /// than the snapshot's is dropped: any mesh change drops the parts.
  void setMesh(MeshSnapshot mesh);
  /// Sets the current mesh after an in-place edit of it (EditController's commands only): changed() is
  /// emitted while editChanges() tells what the edit changed, so a view can update only those cells.
  void setEditedMesh(MeshSnapshot mesh, const EditChanges& changes);
  /// During changed() for an edit: what it changed; null for any other change.
  const EditChanges* editChanges() const { return editChanges_; }
  /// Called by the edit controller before it writes to the current mesh in place (an edit, its undo or
  /// redo): emits aboutToEditInPlace(), so a reader of the snapshot on another thread finishes first.
  void prepareInPlaceEdit() { emit aboutToEditInPlace(); }

  /// Counts every change (a new file, every mesh set by a command, undo and redo): a job remembers it when
  /// it starts and enters its result only into the document it started from, unchanged since.
  quint64 revision() const { return revision_; }

  QUndoStack* undoStack() { return &undoStack_; }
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
  /// The current mesh (and its solution) is about to be written to in place: whoever reads a snapshot off
  /// the GUI thread (the autosave writer) must finish before returning (connect directly).
  void aboutToEditInPlace();

 private:
  PointInput input_;
  QString inputPath_;
  MeshSnapshot mesh_;
  QUndoStack undoStack_;
  quint64 revision_ = 0;
  const EditChanges* editChanges_ = nullptr;
  int undoLimit_ = 0;
};

}  // namespace harley::ui
