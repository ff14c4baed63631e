#pragma once
/// \file InsertionObserver.h
/// The change hook of the one insertion mechanism (Inserter): whoever keeps data per vertex or per edge
/// (refinement's curve bookkeeping, a flow solution, an undo journal, an incremental view) is told of every
/// new vertex before the mesh is split for it, and of every edge flip after it is made. So side arrays grow
/// with the mesh without anyone resizing them by hand, and no one holds a reference into a container
/// across an insertion.

#include <array>
#include <vector>

#include "mesh/Mesh.h"

namespace harley {

class InsertionObserver {
 public:
  virtual ~InsertionObserver() = default;

  /// Vertex v (already in the mesh's point array, not yet in any triangle) is about to split triangle t,
  /// whose corners are `corners` (counter-clockwise): a real triangle, or the ghost of the hull edge v lies
  /// beyond (then one corner is kInfiniteVertex).
  virtual void onInsertInTriangle(VertexId v, TriangleId t, const std::array<VertexId, 3>& corners) {
    (void)v, (void)t, (void)corners;
  }

  /// Vertex v is about to split the edge from a to b, the edge opposite corner i of real triangle t (a and
  /// b are t's corners next3(i) and prev3(i)). `constrained` says whether that edge is a boundary segment.
  virtual void onInsertOnEdge(VertexId v, TriangleId t, int i, VertexId a, VertexId b, bool constrained) {
    (void)v, (void)t, (void)i, (void)a, (void)b, (void)constrained;
  }

  /// The edge opposite corner i of triangle t is about to be flipped (onFlip follows once it is): an undo
  /// journal saves here what the flip will change (the two triangles, their neighbours, their corners'
  /// hints).
  virtual void onBeforeFlip(TriangleId t, int i) { (void)t, (void)i; }

  /// The diagonal from `from0` to `from1` of a quadrilateral was replaced by the one from `to0` to `to1`;
  /// t and u are the two triangles, as the mesh now holds them.
  virtual void onFlip(TriangleId t, TriangleId u, VertexId from0, VertexId from1, VertexId to0,
                      VertexId to1) {
    (void)t, (void)u, (void)from0, (void)from1, (void)to0, (void)to1;
  }
};

/// Tells every observer of a list, in order: how the one insertion mechanism serves several at once (the
/// refinement's curve bookkeeping and a flow solution, say). The observers must outlive the chain.
class InsertionObserverChain final : public InsertionObserver {
 public:
  void add(InsertionObserver* observer) {
    if (observer) observers_.push_back(observer);
  }
  void onInsertInTriangle(VertexId v, TriangleId t, const std::array<VertexId, 3>& corners) override {
    for (InsertionObserver* o : observers_) o->onInsertInTriangle(v, t, corners);
  }
  void onInsertOnEdge(VertexId v, TriangleId t, int i, VertexId a, VertexId b, bool constrained) override {
    for (InsertionObserver* o : observers_) o->onInsertOnEdge(v, t, i, a, b, constrained);
  }
  void onBeforeFlip(TriangleId t, int i) override {
    for (InsertionObserver* o : observers_) o->onBeforeFlip(t, i);
  }
  void onFlip(TriangleId t, TriangleId u, VertexId from0, VertexId from1, VertexId to0,
              VertexId to1) override {
    for (InsertionObserver* o : observers_) o->onFlip(t, u, from0, from1, to0, to1);
  }

 private:
  std::vector<InsertionObserver*> observers_;
};

}  // namespace harley
