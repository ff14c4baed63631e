#include "triangulate/Locate.h"

#include <functional>

#include "geometry/Predicates.h"
#include "mesh/Connectivity.h"

namespace harley {

WalkRandom WalkRandom::seededBy(const Point2& p) {
  WalkRandom r;
  r.kind_ = Kind::PointSeeded;
  r.state_ =
      0x9E3779B9u ^ static_cast<std::uint32_t>(std::hash<double>{}(p.x) * 31u + std::hash<double>{}(p.y));
  return r;
}

Location locate(const Mesh& mesh, const Point2& p, TriangleId hint, WalkRandom& random) {
  const std::size_t slots = mesh.triangleSlotCount();
  if (slots == 0) return {Location::Kind::Outside, kNoId, -1};
  TriangleId t = hint < slots ? hint : 0;
  TriangleId previous = kNoId;
  if (mesh.isGhost(t)) {
    // Step onto the real side; the hull edge is tested like any other, since p may lie beyond it.
    t = mesh.triangle(t).n[mesh.triangle(t).indexOf(kInfiniteVertex)];
    if (t == kNoId) return scanLocate(mesh, p);
  }
  // A remembering stochastic walk terminates with probability one; the cap only guards against bad luck
  // on pathological meshes, where a linear scan is still correct.
  const std::size_t maxSteps = 4 * slots + 64;
  for (std::size_t step = 0; step < maxSteps; ++step) {
    const Triangle& T = mesh.triangle(t);
    const int first = random.firstEdge();
    int o[3] = {1, 1, 1};
    bool moved = false;
    for (int j = 0; j < 3; ++j) {
      const int k = (first + j) % 3;
      if (T.n[k] == previous) continue;  // p is strictly on this side of the edge we came through
      o[k] = orient2d(mesh.point(T.v[next3(k)]), mesh.point(T.v[prev3(k)]), p);
      if (o[k] < 0) {
        if (T.n[k] == kNoId) return scanLocate(mesh, p);  // no ghosts: not a complete triangulation
        previous = t;
        t = T.n[k];
        moved = true;
        break;
      }
    }
    if (!moved) return classify(t, o);
    if (mesh.isGhost(t)) return {Location::Kind::Outside, t, mesh.triangle(t).indexOf(kInfiniteVertex)};
  }
  return scanLocate(mesh, p);
}

Location locate(const Mesh& mesh, const Point2& p, TriangleId hint) {
  WalkRandom random;
  return locate(mesh, p, hint, random);
}

Location scanLocate(const Mesh& mesh, const Point2& p) {
  const std::size_t slots = mesh.triangleSlotCount();
  for (TriangleId t = 0; t < slots; ++t) {
    const Triangle& T = mesh.triangle(t);
    if (T.hasInfinite()) continue;
    int o[3];
    bool inside = true;
    for (int k = 0; k < 3 && inside; ++k) {
      o[k] = orient2d(mesh.point(T.v[next3(k)]), mesh.point(T.v[prev3(k)]), p);
      inside = o[k] >= 0;
    }
    if (inside) return classify(t, o);
  }
  for (TriangleId t = 0; t < slots; ++t) {
    const Triangle& T = mesh.triangle(t);
    const int g = T.indexOf(kInfiniteVertex);
    if (g < 0) continue;
    // The ghost (x, y, inf) stands outside hull edge y -> x: p is beyond it when y, x, p turn clockwise.
    if (orient2d(mesh.point(T.v[prev3(g)]), mesh.point(T.v[next3(g)]), p) < 0)
      return {Location::Kind::Outside, t, g};
  }
  return {Location::Kind::Outside, kNoId, -1};
}

TriangleId cellContaining(const Mesh& mesh, const Point2& p, TriangleId hint) {
  const Location where = locate(mesh, p, hint);
  TriangleId best = kNoId;
  const auto consider = [&](TriangleId t) {
    if (t != kNoId && mesh.isCell(t) && (best == kNoId || t < best)) best = t;
  };
  switch (where.kind) {
    case Location::Kind::Outside:
      break;
    case Location::Kind::InTriangle:
      consider(where.triangle);
      break;
    case Location::Kind::OnEdge:
      // The closed triangles holding a point inside an edge are the edge's two.
      consider(where.triangle);
      consider(mesh.triangle(where.triangle).n[where.index]);
      break;
    case Location::Kind::OnVertex: {
      // Those holding a vertex are the triangles round it.
      const VertexId v = mesh.triangle(where.triangle).v[where.index];
      if (mesh.vertexTriangle(v) == kNoId) {
        consider(where.triangle);
        break;
      }
      forEachTriangleAround(mesh, v, [&](TriangleId t, int) { consider(t); });
      break;
    }
  }
  return best;
}

}  // namespace harley
