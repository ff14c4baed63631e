#include "triangulate/Inserter.h"

#include <cassert>
#include <cmath>

#include "geometry/AnglePredicates.h"
#include "geometry/Predicates.h"

namespace harley {

namespace {

// The four corners of the quadrilateral around the edge opposite corner i of t:
// t = (a, b, c) with a at i, and d the corner of the neighbour u opposite the shared edge b-c.
struct Quad {
  VertexId a, b, c, d;
};

inline Quad quadAt(const Mesh& m, TriangleId t, int i) {
  const Triangle& T = m.triangle(t);
  const Triangle& U = m.triangle(T.n[i]);
  return {T.v[i], T.v[next3(i)], T.v[prev3(i)], U.v[U.neighbourIndex(t)]};
}

// Swaps that involve the infinite vertex are structural, not a matter of taste: a hull edge (a real triangle
// on one side) never swaps, and an edge between two ghosts swaps exactly when the swap creates a real,
// strictly counter-clockwise triangle, which is what keeps the hull convex after a point is added outside.
// Returns -1 when the quad is finite and the criterion must decide.
inline int ghostRule(const Mesh& m, const Quad& q) {
  if (q.a == kInfiniteVertex || q.d == kInfiniteVertex) return 0;
  if (q.b == kInfiniteVertex) return orient2d(m.point(q.a), m.point(q.d), m.point(q.c)) > 0;
  if (q.c == kInfiniteVertex) return orient2d(m.point(q.a), m.point(q.b), m.point(q.d)) > 0;
  return -1;
}

struct MaxMinPolicy {
  static constexpr bool kBackwardPropagation = false;
  static bool swap(const Mesh& m, TriangleId t, int i) {
    const Quad q = quadAt(m, t, i);
    const int g = ghostRule(m, q);
    if (g >= 0) return g;
    return incircle(m.point(q.a), m.point(q.b), m.point(q.c), m.point(q.d)) > 0;
  }
};

struct MinMaxPolicy {
  static constexpr bool kBackwardPropagation = true;
  static bool swap(const Mesh& m, TriangleId t, int i) {
    const Quad q = quadAt(m, t, i);
    const int g = ghostRule(m, q);
    if (g >= 0) return g;
    // Exact and strict (AnglePredicates.h): swap a strictly convex quadrilateral's diagonal iff that strictly
    // lowers the larger of the two largest angles. Why this terminates: every decision is the true
    // comparison of the true angles, a function of the geometry alone (not of rounding, of which triangle
    // asks, or of vertex order), so a swap replaces two triangles whose larger maximum angle is M by two
    // whose maximum angles are both below M. The list of all maximum angles sorted in decreasing order
    // therefore decreases strictly in lexicographic order at every swap, no triangulation can come back, and
    // there are finitely many. Ties never swap.
    return minMaxSwapImproves(m.point(q.a), m.point(q.b), m.point(q.c), m.point(q.d));
  }
};

}  // namespace

bool Inserter::shouldSwap(const Mesh& mesh, SwapCriterion criterion, TriangleId t, int i) {
  if (mesh.isConstrained(t, i)) return false;
  return criterion == SwapCriterion::MaxMin ? MaxMinPolicy::swap(mesh, t, i) : MinMaxPolicy::swap(mesh, t, i);
}

TriangleId Inserter::makeFirstTriangle(Mesh& mesh, VertexId a, VertexId b, VertexId c) {
  const int o = orient2d(mesh.point(a), mesh.point(b), mesh.point(c));
  assert(o != 0);
  if (o < 0) std::swap(b, c);
  // The real triangle R = (a, b, c) and one ghost outside each of its edges; a ghost (x, y, inf) stands
  // outside the hull edge y -> x.
  const TriangleId r = mesh.addTriangle(a, b, c);
  const TriangleId gab = mesh.addTriangle(b, a, kInfiniteVertex);
  const TriangleId gbc = mesh.addTriangle(c, b, kInfiniteVertex);
  const TriangleId gca = mesh.addTriangle(a, c, kInfiniteVertex);
  mesh.link(r, 2, gab, 2);
  mesh.link(r, 0, gbc, 2);
  mesh.link(r, 1, gca, 2);
  mesh.link(gab, 0, gca, 1);
  mesh.link(gab, 1, gbc, 0);
  mesh.link(gbc, 1, gca, 0);
  for (VertexId v : {a, b, c}) mesh.setVertexTriangle(v, r);
  return r;
}

Location Inserter::locate(const Point2& p, TriangleId start) {
  return harley::locate(mesh_, p, start, random_);
}

Inserter::Result Inserter::insert(const Point2& p, TriangleId start) { return insertAt(p, locate(p, start)); }

Inserter::Result Inserter::insertAt(const Point2& p, const Location& where) {
  if (where.kind == Location::Kind::OnVertex) {
    return {mesh_.triangle(where.triangle).v[where.index], true, where.triangle};
  }
  const VertexId q = mesh_.addVertex(p);
  suspects_.clear();
  if (observer_) {
    // A copy: an observer (or one after it in a chain) must not be handed a reference into the mesh's arrays.
    const std::array<VertexId, 3> corners = mesh_.triangle(where.triangle).v;
    if (where.kind == Location::Kind::OnEdge)
      observer_->onInsertOnEdge(q, where.triangle, where.index, corners[next3(where.index)],
                                corners[prev3(where.index)],
                                mesh_.isConstrained(where.triangle, where.index));
    else
      observer_->onInsertInTriangle(q, where.triangle, corners);
  }
  if (where.kind == Location::Kind::OnEdge) {
    splitEdge(where.triangle, where.index, q);
  } else {
    splitTriangle(where.triangle, q);
  }
  if (criterion_ == SwapCriterion::MaxMin) {
    restore<MaxMinPolicy, MaxMinPolicy::kBackwardPropagation>();
  } else {
    restore<MinMaxPolicy, MinMaxPolicy::kBackwardPropagation>();
  }
  return {q, false, mesh_.vertexTriangle(q)};
}

void Inserter::optimiseEdges(std::vector<std::pair<TriangleId, int>> edges) {
  suspects_ = std::move(edges);
  if (criterion_ == SwapCriterion::MaxMin) {
    restore<MaxMinPolicy, true>();
  } else {
    restore<MinMaxPolicy, true>();
  }
}

TriangleId Inserter::splitTriangle(TriangleId t, VertexId q) {
  // The three new triangles are the old one with corner k replaced by q (k = 0, 1, 2); the first reuses t.
  // Triangle k keeps the old neighbour across the edge opposite corner k, and meets triangle m across its
  // edge m.
  const Triangle old = mesh_.triangle(t);
  const std::uint8_t oldFlags = mesh_.flags(t);
  TriangleId ids[3] = {t, mesh_.appendTriangle(old, 0), mesh_.appendTriangle(old, 0)};
  for (int k = 0; k < 3; ++k) {
    Triangle& T = mesh_.triangle(ids[k]);
    T.v = old.v;
    T.v[k] = q;
    for (int m = 0; m < 3; ++m) T.n[m] = m == k ? old.n[k] : ids[m];
    // Edge k keeps its constraint; the domain marks (outside) carry over to all three parts.
    mesh_.setFlags(ids[k], static_cast<std::uint8_t>((oldFlags & (1u << k)) | (oldFlags & ~7u)));
  }
  for (int k = 1; k < 3; ++k) mesh_.relink(old.n[k], t, ids[k]);
  // Triangle next3(k) still holds the old corner k.
  for (int k = 0; k < 3; ++k) mesh_.setVertexTriangle(old.v[k], ids[next3(k)]);
  mesh_.setVertexTriangle(q, ids[0]);
  for (int k = 0; k < 3; ++k) suspects_.push_back({ids[k], k});
  return ids[0];
}

TriangleId Inserter::splitEdge(TriangleId t, int i, VertexId q) {
  // t = (a, b, c) with a at i and u = (d, c, b) with d at j, sharing edge b-c on which q lies. Afterwards:
  //   t  = (a, b, q)   t2 = (a, q, c)   u = (d, c, q)   u2 = (d, q, b)
  // each keeping its corners' positions, so the edge opposite a given position keeps its old neighbour.
  const TriangleId u = mesh_.triangle(t).n[i];
  const Triangle T = mesh_.triangle(t);
  const Triangle U = mesh_.triangle(u);
  const int j = U.neighbourIndex(t);
  const int i1 = next3(i), i2 = prev3(i), j1 = next3(j), j2 = prev3(j);
  const std::uint8_t tf = mesh_.flags(t), uf = mesh_.flags(u);
  const std::uint8_t split = (tf >> i) & 1u;  // a constrained edge stays constrained in both halves

  const TriangleId t2 = mesh_.appendTriangle(T, 0);
  const TriangleId u2 = mesh_.appendTriangle(U, 0);
  Triangle& tNew = mesh_.triangle(t);
  Triangle& tSecond = mesh_.triangle(t2);
  Triangle& uNew = mesh_.triangle(u);
  Triangle& uSecond = mesh_.triangle(u2);
  tNew.v[i2] = q;
  tSecond.v[i1] = q;
  uNew.v[j2] = q;
  uSecond.v[j1] = q;
  tNew.n[i] = u2;
  tNew.n[i1] = t2;
  tNew.n[i2] = T.n[i2];
  tSecond.n[i] = u;
  tSecond.n[i1] = T.n[i1];
  tSecond.n[i2] = t;
  uNew.n[j] = t2;
  uNew.n[j1] = u2;
  uNew.n[j2] = U.n[j2];
  uSecond.n[j] = t;
  uSecond.n[j1] = U.n[j1];
  uSecond.n[j2] = u;
  mesh_.relink(T.n[i1], t, t2);
  mesh_.relink(U.n[j1], u, u2);
  const std::uint8_t tDomain = tf & ~7u, uDomain = uf & ~7u;  // the outside marks carry over
  mesh_.setFlags(t, static_cast<std::uint8_t>((tf & (1u << i2)) | (split << i) | tDomain));
  mesh_.setFlags(t2, static_cast<std::uint8_t>((tf & (1u << i1)) | (split << i) | tDomain));
  mesh_.setFlags(u, static_cast<std::uint8_t>((uf & (1u << j2)) | (split << j) | uDomain));
  mesh_.setFlags(u2, static_cast<std::uint8_t>((uf & (1u << j1)) | (split << j) | uDomain));

  mesh_.setVertexTriangle(T.v[i2], t2);  // c left t
  mesh_.setVertexTriangle(T.v[i1], t);   // b left u
  mesh_.setVertexTriangle(q, t);
  suspects_.push_back({t, i2});
  suspects_.push_back({t2, i1});
  suspects_.push_back({u, j2});
  suspects_.push_back({u2, j1});
  if (criterion_ == SwapCriterion::MinMax) {
    // The four new edges at q are not final under MinMax (the split edge's halves can be swapped away).
    suspects_.push_back({t, i});
    suspects_.push_back({t, i1});
    suspects_.push_back({u, j});
    suspects_.push_back({u, j1});
  }
  return t;
}

template <class Policy, bool Backward>
void Inserter::restore() {
  while (!suspects_.empty()) {
    const auto [t, i] = suspects_.back();
    suspects_.pop_back();
    if (mesh_.isConstrained(t, i) || !Policy::swap(mesh_, t, i)) continue;
    const TriangleId u = mesh_.triangle(t).n[i];
    const int j = mesh_.triangle(u).neighbourIndex(t);
    const Quad q = observer_ ? quadAt(mesh_, t, i) : Quad{};
    if (observer_) observer_->onBeforeFlip(t, i);
    mesh_.flip(t, i);
    ++swaps_;
    if (observer_) observer_->onFlip(t, u, q.b, q.c, q.a, q.d);
    // After the flip t = (a, b, d) and u = (d, c, a): the edges b-d (t, i) and d-c (u, j-1) face a.
    suspects_.push_back({t, i});
    suspects_.push_back({u, prev3(j)});
    if constexpr (Backward) {
      suspects_.push_back({t, prev3(i)});  // a-b
      suspects_.push_back({u, j});         // c-a
    }
  }
}

}  // namespace harley
