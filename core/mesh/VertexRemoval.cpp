#include "mesh/VertexRemoval.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "geometry/Predicates.h"
#include "mesh/Connectivity.h"

namespace harley {

// Only corners that are not strictly convex can be inside an ear's triangle, so only those are tried. Each
// clip changes the ears of its two neighbours alone, so the work is O(n^2) in all.
bool earClip(const Mesh& mesh, const std::vector<VertexId>& poly, std::vector<std::array<VertexId, 3>>& out) {
  const std::size_t n = poly.size();
  if (n < 3) return n == 2;
  std::vector<std::size_t> prev(n), next(n);
  for (std::size_t i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  const auto p = [&](std::size_t i) -> const Point2& { return mesh.point(poly[i]); };
  const auto convex = [&](std::size_t i) { return orient2d(p(prev[i]), p(i), p(next[i])) > 0; };
  std::size_t first = 0, remaining = n;
  const auto isEar = [&](std::size_t i) {
    if (!convex(i)) return false;
    const std::size_t a = prev[i], c = next[i];
    for (std::size_t j = next[c]; j != a; j = next[j]) {
      if (convex(j)) continue;
      if (orient2d(p(a), p(i), p(j)) >= 0 && orient2d(p(i), p(c), p(j)) >= 0 &&
          orient2d(p(c), p(a), p(j)) >= 0)
        return false;
    }
    return true;
  };
  std::vector<char> ear(n);
  for (std::size_t i = 0; i < n; ++i) ear[i] = isEar(i);
  while (remaining > 3) {
    std::size_t i = first, seen = 0;
    while (!ear[i] && seen < remaining) {
      i = next[i];
      ++seen;
    }
    if (!ear[i]) return false;
    const std::size_t a = prev[i], c = next[i];
    out.push_back({poly[a], poly[i], poly[c]});
    next[a] = c;
    prev[c] = a;
    --remaining;
    first = c;
    ear[a] = isEar(a);
    ear[c] = isEar(c);
  }
  const std::size_t a = prev[first], c = next[first];
  if (orient2d(p(a), p(first), p(c)) <= 0) return false;
  out.push_back({poly[a], poly[first], poly[c]});
  return true;
}

bool fillCavity(const Mesh& mesh, const RemovalStar& star, bool outside, CavityFill& fill) {
  if (!earClip(mesh, star.ring, fill.triangles)) return false;
  fill.outside.assign(fill.triangles.size(), outside ? 1 : 0);
  return true;
}

ChordProblem fillCavityAlongChord(const Mesh& mesh, const RemovalStar& s, std::size_t ip, std::size_t in,
                                  CavityFill& fill) {
  const std::size_t k = s.ring.size();
  const VertexId prev = s.ring[ip], next = s.ring[in];
  const Point2 &pp = mesh.point(prev), &pn = mesh.point(next);
  const bool adjacent = (ip + 1) % k == in || (in + 1) % k == ip;
  if (!adjacent) {
    for (std::size_t j = 0; j < k; ++j) {
      const VertexId w = s.ring[j];
      const VertexId w2 = s.ring[(j + 1) % k];
      if (w != prev && w != next && orient2d(pp, pn, mesh.point(w)) == 0 &&
          closedSegmentsMeet(pp, pn, mesh.point(w), mesh.point(w)))
        return {ChordProblem::Kind::ThroughVertex, w, kNoId};
      if (w != prev && w != next && w2 != prev && w2 != next &&
          closedSegmentsMeet(pp, pn, mesh.point(w), mesh.point(w2)))
        return {ChordProblem::Kind::CrossesEdge, w, w2};
    }
    // The segment must leave prev into the cavity (O'Rourke's in-cone test, the ring counter-clockwise).
    const Point2 &a0 = mesh.point(s.ring[(ip + k - 1) % k]), &a1 = mesh.point(s.ring[(ip + 1) % k]);
    const bool inCone = orient2d(pp, a1, a0) >= 0 ? orient2d(pp, pn, a0) > 0 && orient2d(pn, pp, a1) > 0
                                                  : !(orient2d(pp, pn, a1) >= 0 && orient2d(pn, pp, a0) >= 0);
    if (!inCone) return {ChordProblem::Kind::OutsideCavity, kNoId, kNoId};
  }
  // The two sides of the new segment: ring from next to prev, and from prev to next (counter-clockwise).
  CavityFill planned;
  planned.chordA = prev;
  planned.chordB = next;
  for (const auto& [from, to] : {std::pair{in, ip}, std::pair{ip, in}}) {
    std::vector<VertexId> side;
    for (std::size_t j = from;; j = (j + 1) % k) {
      side.push_back(s.ring[j]);
      if (j == to) break;
    }
    if (side.size() < 3) continue;
    if (!earClip(mesh, side, planned.triangles)) return {ChordProblem::Kind::NoEar, kNoId, kNoId};
    planned.outside.resize(planned.triangles.size(), mesh.isOutside(s.triangles[from]) ? 1 : 0);
  }
  fill = std::move(planned);
  return {};
}

VertexRemoval removeVertex(Mesh& mesh, VertexId v, const RemovalStar& s, const CavityFill& fill,
                           const RemovalHooks& hooks) {
  const std::size_t k = s.ring.size();
  const std::vector<std::array<VertexId, 3>>& planned = fill.triangles;
  const std::string name = "vertex " + std::to_string(v);
  if (planned.size() + 2 != k || fill.outside.size() != planned.size() || s.triangles.size() != k)
    throw std::logic_error("the cavity of " + name + " was triangulated wrongly");

  // Write the new triangles into the first k - 2 slots of the star, then wire them to each other and to the
  // triangles round the cavity. A directed edge x->y of a new triangle meets y->x of another new one, or
  // the link edge x->y whose outer triangle holds y->x.
  VertexRemoval result;
  std::vector<TriangleId>& slots = result.cavity;
  slots.assign(s.triangles.begin(), s.triangles.begin() + static_cast<std::ptrdiff_t>(planned.size()));
  for (std::size_t m = 0; m < planned.size(); ++m) {
    Triangle& T = mesh.triangle(slots[m]);
    T.v = planned[m];
    T.n = {kNoId, kNoId, kNoId};
    mesh.setFlags(slots[m], fill.outside[m] ? std::uint8_t(1u << Mesh::kOutsideBit) : std::uint8_t(0));
  }
  const auto isChord = [&](VertexId x, VertexId y) {
    return (x == fill.chordA && y == fill.chordB) || (x == fill.chordB && y == fill.chordA);
  };
  const auto setBit = [&](TriangleId t, int i, bool on) {
    const std::uint8_t f = mesh.flags(t);
    mesh.setFlags(t, static_cast<std::uint8_t>(on ? f | (1u << i) : f & ~(1u << i)));
  };
  for (std::size_t m = 0; m < planned.size(); ++m) {
    for (int j = 0; j < 3; ++j) {
      if (mesh.triangle(slots[m]).n[j] != kNoId) continue;
      const VertexId x = planned[m][next3(j)], y = planned[m][prev3(j)];
      bool wired = false;
      for (std::size_t q = 0; q < planned.size() && !wired; ++q) {
        if (q == m) continue;
        for (int jq = 0; jq < 3; ++jq)
          if (planned[q][next3(jq)] == y && planned[q][prev3(jq)] == x) {
            mesh.link(slots[m], j, slots[q], jq);
            setBit(slots[m], j, isChord(x, y));
            setBit(slots[q], jq, isChord(x, y));
            wired = true;
            break;
          }
      }
      for (std::size_t i = 0; i < k && !wired; ++i) {
        if (s.ring[i] != x || s.ring[(i + 1) % k] != y) continue;
        const TriangleId o = s.outer[i];
        const Triangle& O = mesh.triangle(o);
        int jo = -1;
        for (int c = 0; c < 3; ++c)
          if (O.v[next3(c)] == y && O.v[prev3(c)] == x) jo = c;
        if (jo < 0) throw std::logic_error("a triangle round the cavity lost its edge");
        mesh.link(slots[m], j, o, jo);
        const bool constrained = s.linkConstrained[i] || isChord(x, y);
        setBit(slots[m], j, constrained);
        setBit(o, jo, constrained);
        wired = true;
      }
      if (!wired) throw std::logic_error("an edge of the cavity of " + name + " has no neighbour");
    }
  }
  for (std::size_t m = 0; m < planned.size(); ++m)
    for (VertexId x : planned[m]) mesh.setVertexTriangle(x, slots[m]);

  // Free the two slots left over: the last slot moves into each (highest first), so slots stay dense.
  std::vector<TriangleId> freed(s.triangles.begin() + static_cast<std::ptrdiff_t>(planned.size()),
                                s.triangles.end());
  std::sort(freed.begin(), freed.end(), std::greater<>());
  for (TriangleId f : freed) {
    const auto last = static_cast<TriangleId>(mesh.triangleSlotCount() - 1);
    if (f != last) {
      if (hooks.beforeSlotMoves) hooks.beforeSlotMoves(last);
      const Triangle moved = mesh.triangle(last);
      mesh.triangle(f) = moved;
      mesh.setFlags(f, mesh.flags(last));
      for (TriangleId nb : moved.n) mesh.relink(nb, last, f);
      for (VertexId x : moved.v)
        if (mesh.vertexTriangle(x) == last) mesh.setVertexTriangle(x, f);
      std::replace(slots.begin(), slots.end(), last, f);
    }
    mesh.truncateTriangles(last);
  }

  // Remove the vertex: the last one takes its id (its triangles, point and hint).
  const auto lastVertex = static_cast<VertexId>(mesh.vertexCount() - 1);
  result.lastVertex = lastVertex;
  if (hooks.beforeVertexMoves) hooks.beforeVertexMoves(lastVertex);
  if (v != lastVertex) {
    std::vector<std::pair<TriangleId, int>> around;
    forEachTriangleAround(mesh, lastVertex, [&](TriangleId t, int c) { around.push_back({t, c}); });
    for (const auto& [t, c] : around) {
      if (hooks.beforeCornerRenamed) hooks.beforeCornerRenamed(t);
      mesh.triangle(t).v[c] = v;
    }
    mesh.setPoint(v, mesh.point(lastVertex));
    mesh.setVertexTriangle(v, mesh.vertexTriangle(lastVertex));
  }
  mesh.truncateVertices(lastVertex);
  return result;
}

}  // namespace harley
