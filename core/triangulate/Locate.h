#pragma once
/// \file Locate.h
/// Point location in a Mesh, the engine's one mechanism for it: where a point lies relative to the
/// triangulation (in a triangle, on an edge, on a vertex, beyond the hull), decided by exact orientation
/// tests. A remembering stochastic visibility walk from a hint, with a linear scan as its fallback; used by
/// insertion (Inserter), the input solution of an adaptation (InputSolution), the editor's insert and pick,
/// and the studio's picking and probing (cellContaining).

#include <cstdint>

#include "geometry/Point.h"
#include "mesh/Mesh.h"

namespace harley {

/// Where a point lies relative to the triangulation.
struct Location {
  enum class Kind {
    InTriangle,  ///< strictly inside real triangle `triangle`
    OnEdge,      ///< in the relative interior of the edge opposite corner `index` of real triangle `triangle`
    OnVertex,    ///< equal to corner `index` of `triangle`
    Outside,     ///< strictly outside the hull, beyond the real edge of ghost triangle `triangle`
  };
  Kind kind = Kind::InTriangle;
  TriangleId triangle = kNoId;
  int index = -1;
};

/// Where a point lies relative to real triangle t, given the exact orientations o[k] of the point against
/// t's three edges (o[k] for the edge opposite corner k), all known to be >= 0: inside (no zero), on the edge
/// whose orientation is zero (one zero), or on the corner the two zero edges share (two zeros). The one
/// classification of every walk (the insertion walk, refinement's straight walk).
inline Location classify(TriangleId t, const int o[3]) {
  const int zeros = (o[0] == 0) + (o[1] == 0) + (o[2] == 0);
  if (zeros == 0) return {Location::Kind::InTriangle, t, -1};
  if (zeros == 1) return {Location::Kind::OnEdge, t, o[0] == 0 ? 0 : o[1] == 0 ? 1 : 2};
  // On two edge lines: p is the corner those two edges share.
  return {Location::Kind::OnVertex, t, o[0] != 0 ? 0 : o[1] != 0 ? 1 : 2};
}

/// The random source of the walk: which edge of each triangle it tries first. The random start is what makes
/// the walk terminate on non-Delaunay (MinMax) meshes, where a fixed order can cycle. On which side of an
/// edge (or round which vertex) a point on it is found depends on the sequence, and so do the meshes made
/// from the answers; so each user keeps its own sequence, and there are two kinds, each what its user has
/// always drawn (the meshes and adapted solutions stay bit for bit what they were):
///  - the default, a xorshift32 sequence from a fixed seed: an Inserter keeps one for all its insertions,
///    and a walk made on its own (the editor's) starts one afresh;
///  - `seededBy(p)`, a linear congruential sequence seeded by the point's coordinates, so that where a point
///    is found depends on the point and the hint alone (InputSolution: U at a new vertex depends only on
///    where the vertex is, whatever was interpolated before).
class WalkRandom {
 public:
  WalkRandom() = default;
  static WalkRandom seededBy(const Point2& p);
  /// The edge (0, 1 or 2) to try first in the next triangle.
  int firstEdge() {
    if (kind_ == Kind::XorShift) {
      state_ ^= state_ << 13;
      state_ ^= state_ >> 17;
      state_ ^= state_ << 5;
      return static_cast<int>((std::uint64_t(state_) * 3) >> 32);
    }
    state_ = state_ * 1664525u + 1013904223u;
    return static_cast<int>((state_ >> 16) % 3);
  }

 private:
  enum class Kind : std::uint8_t { XorShift, PointSeeded };
  Kind kind_ = Kind::XorShift;
  std::uint32_t state_ = 0x9E3779B9u;
};

/// Where p lies in `mesh`, a complete triangulation (ghost triangles round the hull, as every engine mesh):
/// found by a remembering stochastic visibility walk from `hint` (any triangle; kNoId or out of range: slot
/// 0; a ghost is left at once for the real triangle beside it). At each triangle the edges are tried from
/// the one `random` draws, never back through the edge just crossed, and the walk crosses the first edge p
/// lies strictly beyond; it ends in the triangle holding p (classify) or, on crossing into a ghost, with
/// Outside. A walk longer than 4 slots + 64 steps (bad luck on a pathological mesh), or one that meets a
/// missing neighbour (an incomplete mesh), falls back to scanLocate, so locate always answers. Outside with
/// triangle kNoId for an empty mesh. Triangles outside the domain are located like cells: the caller decides
/// what they mean (Mesh::isCell).
Location locate(const Mesh& mesh, const Point2& p, TriangleId hint, WalkRandom& random);
/// The same with a sequence of its own.
Location locate(const Mesh& mesh, const Point2& p, TriangleId hint = kNoId);

/// The walk's fallback: the first real triangle in slot order whose closed triangle holds p (classified),
/// else the first ghost whose hull edge p lies strictly beyond; Outside with kNoId if neither (an invalid
/// mesh). Exact, O(slots).
Location scanLocate(const Mesh& mesh, const Point2& p);

/// The cell (a real triangle inside the domain) whose closed triangle holds p, the one of lowest slot when p
/// is on an edge or a vertex shared by several; kNoId when p is in no cell. Located by `locate` from `hint`,
/// the tie settled among the triangles round the edge or vertex, so the answer is the one a scan of the
/// cells in slot order would give, whatever the walk. For picking a cell under the mouse.
TriangleId cellContaining(const Mesh& mesh, const Point2& p, TriangleId hint = kNoId);

}  // namespace harley
