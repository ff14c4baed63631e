#pragma once
/// \file Inserter.h
/// The one insertion-and-swapping mechanism of the engine (manual 2.1.3): locate a point by walking, split
/// the triangle (3 ways) or edge (4 ways) it falls in, then swap suspect edges until the swap criterion
/// holds everywhere. The criterion is a policy: MaxMin swaps with forward propagation only (edges made
/// incident to the new point are final), MinMax re-examines all four outer edges of every swapped
/// quadrilateral (forward and backward propagation), because its swaps do not have that property.
///
/// Works on a Mesh with ghost triangles: a point outside the hull is inserted into the ghost of a hull edge
/// it sees, and the ghost-aware test of each criterion restores convexity of the hull.

#include <cstdint>
#include <vector>

#include "mesh/Mesh.h"
#include "triangulate/InsertionObserver.h"
#include "triangulate/Locate.h"
#include "triangulate/SwapCriterion.h"

namespace harley {

class Inserter {
 public:
  Inserter(Mesh& mesh, SwapCriterion criterion) : mesh_(mesh), criterion_(criterion) {}

  /// Builds the first triangle and its three ghosts on three vertices already added to an otherwise empty
  /// mesh; they must not be collinear (any orientation). Returns the real triangle.
  static TriangleId makeFirstTriangle(Mesh& mesh, VertexId a, VertexId b, VertexId c);

  /// Finds p by the one walk (harley::locate, Locate.h) from `start`, drawing on this inserter's own random
  /// sequence, which goes on from one insertion to the next (the meshes it makes depend on it).
  Location locate(const Point2& p, TriangleId start);

  struct Result {
    VertexId vertex = kNoId;      ///< the new vertex, or the existing one p coincides with
    bool duplicate = false;       ///< p was an existing vertex: nothing changed
    TriangleId triangle = kNoId;  ///< a triangle incident to `vertex`: a good start for the next walk
  };
  /// Inserts p (locating it from `start`) and restores the criterion.
  Result insert(const Point2& p, TriangleId start);
  /// Inserts p at a known location (from locate()).
  Result insertAt(const Point2& p, const Location& where);

  /// Swaps the given edges (and, after each swap, the four outer edges of its quadrilateral) until the
  /// criterion holds on all of them: the same machinery with full propagation, for edges that did not come
  /// from one point's insertion (segment recovery, optimising a whole mesh). Constrained edges never swap.
  void optimiseEdges(std::vector<std::pair<TriangleId, int>> edges);

  /// Tells `observer` (or no one, for nullptr) of every vertex inserted and every edge flipped from now on.
  /// The observer must outlive its registration.
  void setObserver(InsertionObserver* observer) { observer_ = observer; }

  /// Number of swaps performed so far (for tests and benchmarks).
  std::uint64_t swapCount() const { return swaps_; }

  /// True when the edge opposite corner i of t should be swapped under `criterion` (ghost-aware). Used by
  /// the mechanism and by tests checking that a mesh is locally optimal.
  static bool shouldSwap(const Mesh& mesh, SwapCriterion criterion, TriangleId t, int i);

 private:
  template <class Policy, bool Backward>
  void restore();
  TriangleId splitTriangle(TriangleId t, VertexId q);
  TriangleId splitEdge(TriangleId t, int i, VertexId q);

  Mesh& mesh_;
  SwapCriterion criterion_;
  InsertionObserver* observer_ = nullptr;
  std::vector<std::pair<TriangleId, int>> suspects_;  // edges to examine, as (triangle, corner opposite)
  WalkRandom random_;                                 // the walk's sequence, kept across insertions
  std::uint64_t swaps_ = 0;
};

}  // namespace harley
