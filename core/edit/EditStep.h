#pragma once
/// \file EditStep.h
/// The undo journal of one edit (core/edit). An edit records, before it first changes them, the old contents
/// of every vertex (point, hint, attached values) and every triangle slot (corners, neighbours, flags) it
/// touches, the old array lengths, and its curve operations; the insertion mechanism's observer tells it of
/// every split and flip the edit makes (EditRecorder), and the editor tells it of its own writes. So a step
/// costs memory in proportion to what the edit touched, not to the mesh.
///
/// Undo and redo swap: a step holds, for each slot it touched, the contents of the state that is not
/// current (before the edit while it is applied, after it while it is undone), and the slots that exist in
/// only one state (a new vertex, the slot a removal freed) while that state is not current. Undo then redo
/// gives the very same arrays back, bit for bit, as long as steps are undone and redone in stack order
/// (EditHistory, or a studio's undo stack); a step applied to any other state (other array lengths, or other
/// contents in the slots it swaps) throws std::logic_error and changes nothing.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <unordered_set>
#include <vector>

#include "domain/DomainTriangulation.h"
#include "edit/EditResult.h"
#include "edit/VertexAttribute.h"
#include "triangulate/InsertionObserver.h"

namespace harley {

class EditStep {
 public:
  EditKind kind() const { return kind_; }
  /// True while the edit is in effect (after it was made or redone), false once undone.
  bool applied() const { return applied_; }
  /// Bytes this step holds (its arrays' capacities; a replacement step's whole domain).
  std::size_t memoryBytes() const;

  /// Undoes the step on the domain it was made on, in the state it left (else std::logic_error), with the
  /// same vertex attributes attached in the same order. Returns what the undo changed.
  EditChanges undo(Domain& domain, std::span<VertexAttribute* const> attributes = {});
  /// Redoes an undone step.
  EditChanges redo(Domain& domain, std::span<VertexAttribute* const> attributes = {});

  /// A whole-domain operation (triangulate, refine, adapt) as one step: `before` is the domain it replaced
  /// (moved in, so no copy), and the attributes' values before it are saved whole. Undo and redo swap the
  /// domains (no copy either). The domain must be the replacement's already.
  static std::shared_ptr<EditStep> replacement(Domain before,
                                               std::vector<std::vector<std::byte>> attributesBefore);
  /// A change of the markers alone as one step: `before` is the markers it replaced. Undo and redo swap
  /// the domain's markers with the step's; the mesh, curves and attributes are not touched, so the step
  /// holds only the markers (not a copy of the mesh, as a replacement would).
  static std::shared_ptr<EditStep> markerChange(std::vector<Marker> before);

 private:
  friend class EditRecorder;

  struct VertexImage {
    Point2 point;
    VertexId id = kNoId;
    TriangleId hint = kNoId;
  };
  struct TriangleImage {
    Triangle triangle;
    TriangleId id = kNoId;
    std::uint8_t flags = 0;
  };
  struct CurveOp {
    enum class Kind : std::uint8_t { Insert, Erase, Rename };
    Kind kind = Kind::Insert;
    std::uint32_t curve = 0;
    std::uint32_t position = 0;
    VertexId vertex = kNoId;    // inserted, erased, or the new id
    VertexId previous = kNoId;  // Rename: the old id
  };

  EditChanges toggle(Domain& domain, std::span<VertexAttribute* const> attributes);
  EditChanges describe(const Mesh& mesh, bool forward) const;
  // A hash of what the mesh holds in the slots this step swaps, in the state it left: undo and redo check it,
  // so a step used out of stack order is refused instead of corrupting the mesh.
  std::uint64_t stateHash(const Mesh& mesh) const;
  void applyCurves(Domain& domain, bool forward) const;
  std::size_t stride(std::span<VertexAttribute* const> attributes) const;

  EditKind kind_ = EditKind::InsertVertex;
  bool applied_ = true;
  std::size_t v0_ = 0, v1_ = 0;  // vertex counts before and after the edit
  std::size_t t0_ = 0, t1_ = 0;  // triangle slot counts
  TriangleId infinite_ = kNoId;  // the infinite vertex's hint in the state that is not current
  std::size_t attributeCount_ = 0;
  std::size_t attributeStride_ = 0;          // bytes of all attributes' values of one vertex
  std::vector<VertexImage> vertices_;        // ids below min(v0, v1)
  std::vector<std::byte> vertexValues_;      // attribute values of vertices_, attributeStride_ each
  std::vector<VertexImage> vertexTail_;      // ids min..max-1 of the state not current, or empty
  std::vector<std::byte> vertexTailValues_;  // and their attribute values
  std::vector<TriangleImage> triangles_;     // slots below min(t0, t1)
  std::vector<TriangleImage> triangleTail_;  // slots min..max-1 of the state not current, or empty
  std::vector<CurveOp> curveOps_;            // in the order the edit made them
  // What the edit did, for EditChanges (forward; undo reports the inverse).
  std::vector<VertexId> added_, removed_, moved_;
  std::vector<VertexRenumbering> renumbered_;
  std::size_t flips_ = 0;
  std::uint64_t fingerprint_ = 0;
  // A replacement step: the other domain and the other state's attribute values, whole.
  std::unique_ptr<Domain> other_;
  std::vector<std::vector<std::byte>> otherValues_;
  // A marker step: the markers of the state that is not current.
  std::optional<std::vector<Marker>> otherMarkers_;
};

/// Records one edit into an EditStep: the editor calls begin(), saves what it is about to write (or lets
/// the insertion mechanism tell this observer), then finish() for the step, or rollback() to put everything
/// back as it was at begin(). As an InsertionObserver it also gives the attached attributes the values of
/// inserted vertices (barycentric in the split triangle, linear along the split edge).
class EditRecorder final : public InsertionObserver {
 public:
  /// `attributes` is the editor's list (kept by reference: attach more between edits, not during one).
  EditRecorder(Domain& domain, const std::vector<VertexAttribute*>& attributes);

  void begin(EditKind kind);
  bool recording() const { return step_ != nullptr; }

  /// Saves vertex v (point, hint, attribute values) before its first change in this edit. Vertices the edit
  /// added are not saved; nor is the infinite vertex, whose hint is always saved.
  void saveVertex(VertexId v);
  void saveTriangle(TriangleId t);
  /// t, its three neighbours and its corners: what a split or a flip of t writes.
  void saveTriangleAndNeighbours(TriangleId t);
  /// Moves vertex v, saving it first, and notes it as moved.
  void movePoint(VertexId v, const Point2& p);

  // Curve operations, made and recorded.
  void curveInsert(std::uint32_t curve, std::uint32_t position, VertexId v);
  void curveErase(std::uint32_t curve, std::uint32_t position);
  void curveRename(std::uint32_t curve, std::uint32_t position, VertexId to);
  /// Records an insertion a refiner already made in the curve (the curve holds v at `position`).
  void curveInserted(std::uint32_t curve, std::uint32_t position, VertexId v);

  void noteAdded(VertexId v) { step_->added_.push_back(v); }
  void noteRemoved(VertexId v) { step_->removed_.push_back(v); }
  void noteRenumbered(VertexId from, VertexId to) { step_->renumbered_.push_back({from, to}); }

  /// The boundary segments split by insertions since begin(): new vertex v between a and b.
  struct SegmentSplit {
    VertexId v, a, b;
  };
  const std::vector<SegmentSplit>& segmentSplits() const { return splits_; }

  /// Ends the edit: the step (applied) and what the edit changed.
  std::shared_ptr<EditStep> finish(EditChanges* changes = nullptr);
  /// Ends the edit by undoing it: the domain and the attributes are as they were at begin().
  void rollback();

  void onInsertInTriangle(VertexId v, TriangleId t, const std::array<VertexId, 3>& corners) override;
  void onInsertOnEdge(VertexId v, TriangleId t, int i, VertexId a, VertexId b, bool constrained) override;
  void onBeforeFlip(TriangleId t, int i) override;
  void onFlip(TriangleId, TriangleId, VertexId, VertexId, VertexId, VertexId) override { ++step_->flips_; }

 private:
  void growAttributes(VertexId v);

  Domain& domain_;
  const std::vector<VertexAttribute*>& attributes_;
  std::shared_ptr<EditStep> step_;
  std::unordered_set<VertexId> savedVertices_;
  std::unordered_set<TriangleId> savedTriangles_;
  std::unordered_set<VertexId> moved_;
  std::vector<SegmentSplit> splits_;
  std::vector<std::byte> scratch_;
};

/// What the domain's mesh and curves hold, in bytes (their capacities).
std::size_t domainMemoryBytes(const Domain& domain);

}  // namespace harley
