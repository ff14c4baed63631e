#pragma once
/// \file CurveIndex.h
/// The one model of "which curve and where" for the vertices of a domain's boundary curves: per vertex its
/// curve and its two neighbours along it (the domain on the left going to `next`), and on demand its
/// position in the curve's vertex list. It is an InsertionObserver: a vertex the Inserter puts on a
/// boundary segment is linked into that segment's curve between the segment's ends before the mesh is split,
/// every other new vertex gets an empty entry, so the index grows with the mesh and no one resizes it by
/// hand. Refinement (its curve bookkeeping) and the editor (curve points inserted, deleted, renumbered) both
/// keep their curves with it. Entries are read by copy or by id: nothing holds a reference into the index
/// across an insertion, which grows it.
///
/// Two storages, one behaviour: Dense keeps an entry per vertex of the mesh (refinement, which asks about
/// every vertex it makes and must not pay a hash lookup per query); Sparse keeps entries only for the
/// vertices on a curve (the studio's editor, which lives as long as the document and would otherwise hold
/// 16 bytes per vertex of a large mesh for the few it edits).

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "domain/DomainTriangulation.h"
#include "triangulate/InsertionObserver.h"

namespace harley {

class CurveIndex final : public InsertionObserver {
 public:
  struct Entry {
    std::uint32_t curve = kNoId;  ///< kNoId: the vertex is on no curve
    VertexId next = kNoId;        ///< the next vertex along the curve (the domain on the left)
    VertexId previous = kNoId;    ///< and the one before
    bool onCurve() const { return curve != kNoId; }
  };

  enum class Storage { Dense, Sparse };

  explicit CurveIndex(Storage storage = Storage::Dense) : sparse_(storage == Storage::Sparse) {}
  /// The index of `curves` (each a closed chain, as the domain holds them) over `vertexCount` vertices.
  CurveIndex(const std::vector<DomainCurve>& curves, std::size_t vertexCount,
             Storage storage = Storage::Dense)
      : sparse_(storage == Storage::Sparse) {
    assign(curves, vertexCount);
  }
  void assign(const std::vector<DomainCurve>& curves, std::size_t vertexCount);

  /// The entry of v, by copy (an empty one beyond the end, or for a vertex on no curve).
  Entry at(VertexId v) const {
    if (sparse_) {
      const auto it = sparseEntries_.find(v);
      return it == sparseEntries_.end() ? Entry{} : it->second;
    }
    return v < entries_.size() ? entries_[v] : Entry{};
  }
  std::uint32_t curve(VertexId v) const { return at(v).curve; }
  /// Whether a-b (either way) is a segment of a curve: then the curve, else kNoId; `first` is set to the end
  /// that precedes the other along the curve.
  std::uint32_t segmentCurve(VertexId a, VertexId b, VertexId* first = nullptr) const;
  /// v's position in its curve's vertex list (the list begins at the curve's first vertex), or kNoId for a
  /// vertex on no curve. Positions are renumbered lazily, one curve at a time, after the curve changed.
  std::uint32_t position(VertexId v) const;
  std::size_t curveCount() const { return first_.size(); }
  /// Curve k's vertices in order, from its first vertex.
  std::vector<VertexId> vertices(std::uint32_t k) const;
  /// Writes every curve's vertices, in order, into `curves` (which must hold as many curves).
  void writeTo(std::vector<DomainCurve>& curves) const;

  /// Links v into the curve of segment a-b between its ends (no-op when a-b is no curve segment); returns
  /// the curve or kNoId. The Inserter's edge splits come here through onInsertOnEdge.
  std::uint32_t link(VertexId v, VertexId a, VertexId b);
  /// Unlinks v from its curve (its neighbours are joined); the caller keeps the curve at least 3 points.
  void unlink(VertexId v);
  /// Vertex `from` takes the id `to` (a vertex removal's compaction): to's entry becomes from's, and the
  /// neighbours and the curve's first vertex follow; from's entry is cleared. `to` must be on no curve.
  void renumber(VertexId from, VertexId to);
  /// Drops the entries from `count` on (after vertices were removed).
  void truncate(std::size_t count);

  void onInsertInTriangle(VertexId v, TriangleId, const std::array<VertexId, 3>&) override { grow(v); }
  void onInsertOnEdge(VertexId v, TriangleId, int, VertexId a, VertexId b, bool constrained) override {
    grow(v);
    if (constrained) link(v, a, b);
  }

 private:
  void grow(VertexId v) {
    if (!sparse_ && entries_.size() <= v) entries_.resize(std::size_t(v) + 1);
  }
  // The entry of v to write (made when missing), and v's entry cleared.
  Entry& slot(VertexId v);
  void clear(VertexId v);
  void setPosition(VertexId v, std::uint32_t p) const;
  void changed(std::uint32_t k) const { positionsValid_[k] = 0; }

  bool sparse_ = false;
  std::vector<Entry> entries_;                         // Dense: per vertex
  std::unordered_map<VertexId, Entry> sparseEntries_;  // Sparse: per vertex on a curve
  std::vector<VertexId> first_;                        // per curve: the vertex its list begins with
  mutable std::vector<std::uint32_t> position_;        // Dense: per vertex, for the valid curves
  mutable std::unordered_map<VertexId, std::uint32_t> sparsePosition_;  // Sparse: the same
  mutable std::vector<char> positionsValid_;                            // per curve
};

}  // namespace harley
