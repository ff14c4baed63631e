#pragma once
/// \file Smoothing.h
/// The manual's "Poor Man's" Laplacian smoothing, a post-process of a finished triangulation (Cases 2 to 5:
/// "Enter smoothing coefficient [0,1]", "Enter # of smoothing iterations").

#include <cstddef>
#include <functional>
#include <span>
#include <string_view>
#include <vector>

#include "mesh/Mesh.h"
#include "util/Progress.h"

namespace harley {

struct SmoothingOptions {
  /// In [0, 1]: 0 = no movement, 1 = move each vertex to the centroid of its neighbours.
  double coefficient = 0.0;
  /// Number of sweeps over the vertices; the manual's default is 0 (no smoothing).
  int iterations = 0;
  ProgressObserver* observer = nullptr;
  /// Throws ImpossibleRequest for a coefficient outside [0, 1] (or not a number) or negative iterations.
  void validate() const;
};

struct SmoothingReport {
  /// Vertex moves made, summed over all sweeps (a move that would leave the point where it is is not one).
  std::size_t moved = 0;
  /// Moves not made because they would have made an incident cell not strictly counter-clockwise (or a
  /// SmoothingRule refused them), summed over all sweeps.
  std::size_t refused = 0;
  /// Sweeps completed.
  int iterations = 0;
};

/// Moves every free vertex toward the average of its neighbours, p <- p + c (avg - p), for `iterations`
/// sweeps (Gauss-Seidel: in place, in vertex order, so a vertex sees the moves already made in its sweep).
///
/// Fixed (decided once, before the first sweep): the end vertices of every constrained edge (boundary
/// curves), the convex hull vertices (those incident to a ghost triangle), and every vertex incident to an
/// outside triangle. So the domain and the hull keep their shape, and the cells' areas keep summing to the
/// same total.
///
/// A move that would make any incident triangle not strictly counter-clockwise (exact orient2d <= 0) is not
/// made and is counted in `refused`; hence the mesh stays valid after every single move. The connectivity
/// is not touched: the triangulation is NOT re-swapped afterwards (as in HARLEY, smoothing is a
/// post-process), so a MaxMin mesh is in general no longer Delaunay, nor a MinMax one locally optimal, once
/// smoothed.
///
/// Throws ImpossibleRequest (options.validate()) before touching the mesh. Reports progress as stage
/// "Smoothing" with done = sweeps completed, and throws OperationCancelled when the observer asks (checked
/// after every sweep and every 16384 vertices within one); the mesh is then valid, with the moves made so far
/// kept.
SmoothingReport smoothMesh(Mesh& mesh, const SmoothingOptions& options);

/// A vertex smoothing may move: in a triangle, on no constrained edge, not on the hull (no ghost round it),
/// and in no outside triangle. smoothMesh moves exactly these; the editor's region smoothing those of them in
/// its region.
bool isSmoothable(const Mesh& mesh, VertexId v);

/// The smoothable vertices (isSmoothable) that pass `filter` (every one for an empty filter), in increasing
/// id order: the vertex set of one smoothing, decided before its first sweep.
std::vector<VertexId> smoothableVertices(const Mesh& mesh, const std::function<bool(VertexId)>& filter = {});

/// Called for each vertex v about to move from where it is to `to`, before the mesh changes; `ring` is its
/// neighbours counter-clockwise (its triangles are (v, ring[i], ring[i+1]) cyclically). The hook may record
/// the move (an undo journal) or carry per-vertex data along; it must not change the mesh.
using SmoothingMoveHook = std::function<void(VertexId v, const Point2& to, std::span<const VertexId> ring)>;

/// Where a smoothing moves a vertex, and which moves it makes: the Laplacian's (the neighbours' average,
/// every move that keeps the cells counter-clockwise) unless a smoothing of another aim says otherwise, as
/// the size smoothing after refinement to a size field does (refine/SizeSmoothing.h).
struct SmoothingRule {
  /// The point v is pulled toward (avg above); empty: the average of its neighbours.
  std::function<Point2(VertexId v, std::span<const VertexId> ring)> target;
  /// Asked after the orientation check, with v still where it is: whether the move to `to` is made
  /// (else it is refused and counted so); empty: every move is.
  std::function<bool(VertexId v, const Point2& to, std::span<const VertexId> ring)> accept;
};

/// The one smoothing loop, smoothMesh's rule on a given vertex set: `iterations` Gauss-Seidel sweeps over
/// `movable` in its order, each vertex moved to p + c (avg - p) (to avg itself for c = 1) unless that leaves
/// it where it is or makes an incident triangle not strictly counter-clockwise (refused). `onMove` (may be
/// empty) is told of every move before it is made. Progress goes to `options.observer` as `stage` after
/// every sweep; a cancel (polled then and every 16384 vertices) throws OperationCancelled with the moves made
/// so far kept. The options must be valid (smoothMesh checks them); `movable` must hold smoothable vertices.
/// `rule` may replace the average by another target and refuse more moves.
SmoothingReport smoothVertices(Mesh& mesh, std::span<const VertexId> movable, const SmoothingOptions& options,
                               std::string_view stage = "Smoothing", const SmoothingMoveHook& onMove = {},
                               const SmoothingRule& rule = {});

}  // namespace harley
