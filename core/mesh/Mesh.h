#pragma once
/// \file Mesh.h
/// The one mesh structure of the engine: flat arrays, triangle-based adjacency, 32-bit ids.
///
/// Convention (drawn in docs/dev/architecture.md):
///  - a triangle stores its vertices v[0], v[1], v[2] counter-clockwise;
///  - n[i] is the neighbour across the edge OPPOSITE v[i], i.e. the edge (v[i+1], v[i+2]) (indices mod 3);
///  - the unbounded outside is tiled by "ghost" triangles that have the infinite vertex kInfiniteVertex as
///    one of their corners, one ghost per hull edge; so every real edge has a triangle on both sides and no
///    neighbour is ever missing in a complete triangulation;
///  - constraint flags are kept per triangle edge, and set on both sides of an edge;
///  - a real triangle may be flagged "outside" the domain (inside a hole, or between a concave outer
///    boundary and the hull): it stays in the structure, so insertion and walking need no special cases,
///    but it is not a cell;
///  - every vertex keeps one incident triangle as a hint for walking round it.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/Point.h"
#include "util/Ids.h"  // kNoId, "no such element" for any id

namespace harley {

using VertexId = std::uint32_t;
using TriangleId = std::uint32_t;

/// The vertex at infinity, corner of every ghost triangle.
inline constexpr VertexId kInfiniteVertex = 0xFFFFFFFEu;

/// Index arithmetic on a triangle's corners.
inline constexpr int next3(int i) { return i == 2 ? 0 : i + 1; }
inline constexpr int prev3(int i) { return i == 0 ? 2 : i - 1; }

struct Triangle {
  std::array<VertexId, 3> v{kNoId, kNoId, kNoId};    ///< corners, counter-clockwise
  std::array<TriangleId, 3> n{kNoId, kNoId, kNoId};  ///< n[i] lies across the edge opposite v[i]

  bool hasInfinite() const {
    return v[0] == kInfiniteVertex || v[1] == kInfiniteVertex || v[2] == kInfiniteVertex;
  }
  /// Position of vertex `x` in v[], or -1.
  int indexOf(VertexId x) const { return v[0] == x ? 0 : v[1] == x ? 1 : v[2] == x ? 2 : -1; }
  /// Position of neighbour `t` in n[], or -1.
  int neighbourIndex(TriangleId t) const { return n[0] == t ? 0 : n[1] == t ? 1 : n[2] == t ? 2 : -1; }
};

class Mesh {
 public:
  Mesh() = default;

  // ---- vertices ----
  std::size_t vertexCount() const { return points_.size(); }
  const Point2& point(VertexId v) const { return points_[v]; }
  const std::vector<Point2>& points() const { return points_; }
  VertexId addVertex(const Point2& p);
  /// Moves a vertex (smoothing). The caller is responsible for keeping every incident cell positive.
  void setPoint(VertexId v, const Point2& p) { points_[v] = p; }
  /// A triangle incident to `v` (ghost or real), or kNoId for a vertex not yet in the triangulation.
  TriangleId vertexTriangle(VertexId v) const {
    return v == kInfiniteVertex ? infiniteTriangle_ : vertexTriangle_[v];
  }
  void setVertexTriangle(VertexId v, TriangleId t) {
    if (v == kInfiniteVertex)
      infiniteTriangle_ = t;
    else
      vertexTriangle_[v] = t;
  }

  // ---- triangles (real and ghost) ----
  std::size_t triangleSlotCount() const { return triangles_.size(); }
  const Triangle& triangle(TriangleId t) const { return triangles_[t]; }
  Triangle& triangle(TriangleId t) { return triangles_[t]; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  TriangleId addTriangle(VertexId a, VertexId b, VertexId c);
  /// Appends a fully formed triangle with its constraint flags, touching nothing else (the inserter wires
  /// neighbours and vertex hints itself).
  TriangleId appendTriangle(const Triangle& t, std::uint8_t flags) {
    triangles_.push_back(t);
    flags_.push_back(flags);
    return static_cast<TriangleId>(triangles_.size() - 1);
  }
  bool isGhost(TriangleId t) const { return triangles_[t].hasInfinite(); }
  /// Outside the domain (a hole, or beyond a concave outer boundary); kept only to complete the structure.
  bool isOutside(TriangleId t) const { return (flags_[t] >> kOutsideBit) & 1u; }
  void setOutside(TriangleId t, bool on) {
    flags_[t] = static_cast<std::uint8_t>(on ? (flags_[t] | (1u << kOutsideBit))
                                             : (flags_[t] & ~(1u << kOutsideBit)));
  }
  /// A cell of the mesh: a real triangle inside the domain.
  bool isCell(TriangleId t) const { return !isGhost(t) && !isOutside(t); }
  /// Number of cells (real triangles inside the domain).
  std::size_t cellCount() const;

  /// Points neighbour `t`'s link that went to `from` at `to` instead (after `from` was split or flipped and
  /// its edge with t now belongs to `to`). Does nothing for kNoId.
  void relink(TriangleId t, TriangleId from, TriangleId to) {
    if (t == kNoId) return;
    Triangle& T = triangles_[t];
    T.n[T.neighbourIndex(from)] = to;
  }
  /// Makes t and u neighbours across t's edge it and u's edge iu.
  void link(TriangleId t, int it, TriangleId u, int iu) {
    triangles_[t].n[it] = u;
    triangles_[u].n[iu] = t;
  }

  // ---- constraints ----
  bool isConstrained(TriangleId t, int i) const { return (flags_[t] >> i) & 1u; }
  /// Bit of the flag byte that marks a triangle outside the domain.
  static constexpr int kOutsideBit = 3;
  /// The raw flag byte of a triangle (bit i < 3: edge opposite v[i] constrained; kOutsideBit: outside).
  std::uint8_t flags(TriangleId t) const { return flags_[t]; }
  void setFlags(TriangleId t, std::uint8_t f) { flags_[t] = f; }
  /// Marks or clears the edge opposite corner i of t, on both of its sides.
  void setConstrained(TriangleId t, int i, bool on);

  void reserve(std::size_t vertices, std::size_t triangles);

  /// Takes whole arrays at once: a triangulation assembled elsewhere (the parallel merge of
  /// triangulate/ParallelDelaunay), which vouches for the invariants (isValid checks them all).
  void assign(std::vector<Point2> points, std::vector<TriangleId> vertexTriangle,
              std::vector<Triangle> triangles, std::vector<std::uint8_t> flags, TriangleId infiniteTriangle) {
    points_ = std::move(points);
    vertexTriangle_ = std::move(vertexTriangle);
    triangles_ = std::move(triangles);
    flags_ = std::move(flags);
    infiniteTriangle_ = infiniteTriangle;
  }

  /// Gives its arrays to the caller, leaving the mesh empty: for an assembly made in a mesh's own arrays
  /// (the parallel merge builds the whole triangulation in the left half's), handed back by assign().
  void releaseArrays(std::vector<Point2>& points, std::vector<TriangleId>& vertexTriangle,
                     std::vector<Triangle>& triangles, std::vector<std::uint8_t>& flags) {
    points = std::move(points_);
    vertexTriangle = std::move(vertexTriangle_);
    triangles = std::move(triangles_);
    flags = std::move(flags_);
    *this = Mesh();
  }

  // ---- editing (core/edit: undo, vertex removal) ----
  /// Drops the vertices from `count` on. No triangle or hint may refer to them any more.
  void truncateVertices(std::size_t count) {
    points_.resize(count);
    vertexTriangle_.resize(count);
  }
  /// Drops the triangle slots from `count` on. No triangle or vertex hint may refer to them any more.
  void truncateTriangles(std::size_t count) {
    triangles_.resize(count);
    flags_.resize(count);
  }
  /// Bytes the mesh's arrays hold (their capacities), for memory budgets.
  std::size_t memoryBytes() const {
    return points_.capacity() * sizeof(Point2) + vertexTriangle_.capacity() * sizeof(TriangleId) +
           triangles_.capacity() * sizeof(Triangle) + flags_.capacity() * sizeof(std::uint8_t);
  }

  /// Flips the edge opposite corner i of t (t and its neighbour must form a quadrilateral; no geometric check
  /// here). After the flip, with t = (a, b, c) and the neighbour u = (c, b, d) across edge b-c, t becomes
  /// (a, b, d) and u becomes (a, d, c). Constraint flags move with their edges; the flipped edge is free.
  void flip(TriangleId t, int i);

  /// Checks every invariant of the structure and of the geometry (exact orientation of every real cell,
  /// neighbour symmetry, ghost layout, convex hull, vertex hints, constraint symmetry, Euler relation).
  /// Returns true when all hold; otherwise false with a description in *why (if given).
  bool isValid(std::string* why = nullptr) const;

 private:
  std::vector<Point2> points_;
  std::vector<TriangleId> vertexTriangle_;
  TriangleId infiniteTriangle_ = kNoId;
  std::vector<Triangle> triangles_;
  std::vector<std::uint8_t> flags_;  // bit i: edge opposite v[i] is constrained
};

}  // namespace harley
