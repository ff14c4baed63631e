// Mesh::isValid: every invariant of the structure, checked exactly. Tests call it after every operation, so
// it reports the first broken rule in words a developer can act on.
#include <sstream>
#include <vector>

#include "geometry/Predicates.h"
#include "mesh/Mesh.h"

namespace harley {

namespace {

bool fail(std::string* why, const std::string& message) {
  if (why) *why = message;
  return false;
}

std::string tri(TriangleId t, const Triangle& T) {
  std::ostringstream s;
  s << "triangle " << t << " (";
  for (int k = 0; k < 3; ++k) {
    if (k) s << ", ";
    if (T.v[k] == kInfiniteVertex)
      s << "inf";
    else
      s << T.v[k];
  }
  s << ")";
  return s.str();
}

}  // namespace

bool Mesh::isValid(std::string* why) const {
  const std::size_t nv = points_.size();
  const std::size_t nt = triangles_.size();
  if (flags_.size() != nt) return fail(why, "flag array size differs from triangle count");
  if (vertexTriangle_.size() != nv) return fail(why, "vertex hint array size differs from vertex count");

  std::vector<char> used(nv, 0);
  std::size_t ghosts = 0, cells = 0;
  for (TriangleId t = 0; t < nt; ++t) {
    const Triangle& T = triangles_[t];
    int infinite = 0;
    for (int k = 0; k < 3; ++k) {
      const VertexId x = T.v[k];
      if (x == kInfiniteVertex) {
        ++infinite;
      } else if (x >= nv) {
        return fail(why, tri(t, T) + " has an out-of-range vertex");
      } else {
        used[x] = 1;
      }
      if (T.v[k] == T.v[next3(k)]) return fail(why, tri(t, T) + " repeats a vertex");
    }
    if (infinite > 1) return fail(why, tri(t, T) + " has more than one infinite vertex");
    if (infinite == 0) {
      ++cells;
      if (orient2d(points_[T.v[0]], points_[T.v[1]], points_[T.v[2]]) <= 0)
        return fail(why, tri(t, T) + " is not strictly counter-clockwise");
    } else {
      ++ghosts;
    }
    for (int k = 0; k < 3; ++k) {
      const TriangleId u = T.n[k];
      if (u >= nt) return fail(why, tri(t, T) + " lacks neighbour " + std::to_string(k));
      const Triangle& U = triangles_[u];
      const int back = U.neighbourIndex(t);
      if (back < 0) return fail(why, tri(t, T) + " is not a neighbour of its neighbour " + tri(u, U));
      // The shared edge must be the same two vertices, traversed in opposite directions.
      if (U.v[next3(back)] != T.v[prev3(k)] || U.v[prev3(back)] != T.v[next3(k)])
        return fail(why, tri(t, T) + " and " + tri(u, U) + " disagree about their shared edge");
      if (isConstrained(t, k) != isConstrained(u, back))
        return fail(why, tri(t, T) + " and " + tri(u, U) + " disagree about a constraint flag");
    }
  }
  for (VertexId x = 0; x < nv; ++x) {
    if (!used[x]) return fail(why, "vertex " + std::to_string(x) + " is in no triangle");
    const TriangleId h = vertexTriangle_[x];
    if (h >= nt || triangles_[h].indexOf(x) < 0)
      return fail(why, "vertex " + std::to_string(x) + " has a hint to a triangle that does not contain it");
  }
  if (nt == 0) return true;
  if (ghosts == 0) return fail(why, "no ghost triangles: the hull is not closed");
  if (infiniteTriangle_ >= nt || !triangles_[infiniteTriangle_].hasInfinite())
    return fail(why, "the infinite vertex's hint is not a ghost triangle");

  // Walk the hull once through the ghost triangles: it must visit every ghost and be convex. A ghost
  // (a, b, inf) stands outside the hull edge b -> a (domain on the left).
  std::size_t visited = 0;
  TriangleId g = infiniteTriangle_;
  do {
    const Triangle& G = triangles_[g];
    const int gi = G.indexOf(kInfiniteVertex);
    const VertexId a = G.v[next3(gi)], b = G.v[prev3(gi)];
    const TriangleId nextGhost = G.n[prev3(gi)];  // across (inf, a): the ghost of the hull edge leaving a
    const Triangle& N = triangles_[nextGhost];
    if (!N.hasInfinite()) return fail(why, tri(g, G) + " is followed by a real triangle round the hull");
    const int ni = N.indexOf(kInfiniteVertex);
    const VertexId after = N.v[next3(ni)];
    if (N.v[prev3(ni)] != a)
      return fail(why, "hull ghosts " + tri(g, G) + " and " + tri(nextGhost, N) + " do not chain");
    if (orient2d(points_[b], points_[a], points_[after]) < 0)
      return fail(why, "the hull is not convex at vertex " + std::to_string(a));
    g = nextGhost;
    if (++visited > ghosts) return fail(why, "the hull walk does not close");
  } while (g != infiniteTriangle_);
  if (visited != ghosts) return fail(why, "some ghost triangles are not on the hull walk");

  // Euler: a triangulation of nv points with h hull vertices has 2 nv - h - 2 cells.
  if (cells + ghosts + 2 != 2 * nv)
    return fail(why, "Euler relation broken: " + std::to_string(cells) + " cells, " + std::to_string(ghosts) +
                         " hull edges, " + std::to_string(nv) + " vertices");
  return true;
}

}  // namespace harley
