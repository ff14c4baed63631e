#pragma once
/// \file VertexRemoval.h
/// The mesh surgery of removing a vertex: its star replaced by triangles of its link polygon, the two
/// triangle slots this frees filled by the last slots, and the last vertex moved into the removed one's id,
/// so ids and slots stay dense (docs/dev/architecture.md, "Vertex removal and per-vertex data"). Which
/// vertex may go and how its cavity is to be split (a curve's new segment, inside or outside) is the
/// caller's policy (edit/DomainEditor); this only writes the mesh, telling hooks before each write it makes
/// to what the caller did not already know would change (for an undo journal).

#include <array>
#include <functional>
#include <vector>

#include "mesh/Mesh.h"

namespace harley {

/// Ear clipping of a simple counter-clockwise polygon (collinear corners allowed) into triangles whose
/// corners are the polygon's, appended to `out`: an ear is a strictly convex corner whose closed triangle
/// holds no other corner (exact orient2d). O(n^2). False when no ear is found (the polygon is not simple).
bool earClip(const Mesh& mesh, const std::vector<VertexId>& polygon,
             std::vector<std::array<VertexId, 3>>& out);

/// The star of a vertex v as a removal reads it: its triangles (v, ring[i], ring[i+1]) counter-clockwise,
/// the triangle across each link edge (ring[i], ring[i+1]) and whether that edge is constrained.
struct RemovalStar {
  std::vector<TriangleId> triangles;
  std::vector<VertexId> ring;
  std::vector<TriangleId> outer;
  std::vector<char> linkConstrained;
};

/// How the cavity is filled: ring.size() - 2 triangles on ring vertices, each with its outside flag, and
/// optionally a chord (an edge between two ring vertices, constrained in the result: a curve's new segment).
struct CavityFill {
  std::vector<std::array<VertexId, 3>> triangles;
  std::vector<char> outside;
  VertexId chordA = kNoId, chordB = kNoId;
};

/// The fill of a whole cavity: its link polygon ear-clipped, every triangle inside or `outside` the domain,
/// appended to `fill` (no chord). False when no ear is found (the star is not a simple polygon).
bool fillCavity(const Mesh& mesh, const RemovalStar& star, bool outside, CavityFill& fill);

/// Why a cavity cannot be split along a chord (a, b: the vertex or edge in the way).
struct ChordProblem {
  enum class Kind {
    None,           ///< the fill was made
    ThroughVertex,  ///< the chord passes through link vertex a
    CrossesEdge,    ///< the chord crosses or touches the link edge a-b
    OutsideCavity,  ///< the chord leaves its first end outside the cavity (O'Rourke's in-cone test)
    NoEar,          ///< a side could not be ear-clipped
  };
  Kind kind = Kind::None;
  VertexId a = kNoId, b = kNoId;
};

/// The fill of a cavity split along the chord from ring[from] to ring[to] (a curve point's deletion: the
/// chord becomes the curve's segment): the chord must be a diagonal of the link polygon (through no other
/// link vertex, crossing no link edge, into the cavity), then each side is ear-clipped on its own and keeps
/// the inside or outside flag of its star triangles. Written into `fill` (chord set) only when possible.
ChordProblem fillCavityAlongChord(const Mesh& mesh, const RemovalStar& star, std::size_t from, std::size_t to,
                                  CavityFill& fill);

/// Told before the surgery writes to what is outside v's star.
struct RemovalHooks {
  std::function<void(TriangleId last)> beforeSlotMoves;  ///< the last slot moves into a freed one
  std::function<void(VertexId last)>
      beforeVertexMoves;  ///< the last vertex takes v's id (also when last is v)
  std::function<void(TriangleId t)> beforeCornerRenamed;  ///< a triangle of the last vertex is rewritten
};

struct VertexRemoval {
  std::vector<TriangleId>
      cavity;  ///< the slots of the cavity's new triangles, after compaction (not "slots": a Qt macro)
  VertexId lastVertex = kNoId;  ///< the vertex that took v's id (== v when v was the last one)
};

/// Removes v: writes `fill` into the first slots of its star and wires them to each other and to the
/// triangles round the cavity (constraints: the link edges keep theirs, the chord is set), frees the star's
/// other two slots by moving the last slots into them, then moves the last vertex into v's id (corners,
/// point, hint) and drops the last vertex. Throws std::logic_error when the fill does not tile the cavity.
VertexRemoval removeVertex(Mesh& mesh, VertexId v, const RemovalStar& star, const CavityFill& fill,
                           const RemovalHooks& hooks = {});

}  // namespace harley
