#include "mesh/GridConversion.h"

#include <algorithm>

namespace harley {

namespace {

struct HullEdge {
  VertexId from, to;  // domain on the left
  TriangleId cell;    // the real triangle on the left
};

// The hull edges in counter-clockwise order, starting at the lexicographically smallest hull vertex (so the
// numbering does not depend on the insertion order). A ghost (a, b, inf) stands outside hull edge b -> a.
std::vector<HullEdge> hullCounterClockwise(const Mesh& mesh) {
  std::vector<HullEdge> hull;
  const TriangleId start = mesh.vertexTriangle(kInfiniteVertex);
  TriangleId g = start;
  do {
    const Triangle& G = mesh.triangle(g);
    const int gi = G.indexOf(kInfiniteVertex);
    hull.push_back({G.v[prev3(gi)], G.v[next3(gi)], G.n[gi]});
    g = G.n[prev3(gi)];  // the ghost of the edge leaving a
  } while (g != start);
  const auto smallest = std::min_element(hull.begin(), hull.end(), [&](const HullEdge& p, const HullEdge& q) {
    const Point2 &a = mesh.point(p.from), &b = mesh.point(q.from);
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  std::rotate(hull.begin(), smallest, hull.end());
  return hull;
}

}  // namespace

Grid gridFromMesh(const Mesh& mesh) {
  Grid grid;
  const std::vector<HullEdge> hull = hullCounterClockwise(mesh);
  const std::size_t nv = mesh.vertexCount();

  // Vertices: the hull first, then the others in mesh order.
  std::vector<std::uint32_t> newId(nv, kNoId);
  grid.points.reserve(nv);
  for (const HullEdge& e : hull) {
    const VertexId v = e.from;
    newId[v] = static_cast<std::uint32_t>(grid.points.size());
    grid.points.push_back(mesh.point(v));
  }
  for (VertexId v = 0; v < nv; ++v) {
    if (newId[v] != kNoId) continue;
    newId[v] = static_cast<std::uint32_t>(grid.points.size());
    grid.points.push_back(mesh.point(v));
  }

  // Cells: the real triangles in slot order.
  std::vector<std::uint32_t> cellId(mesh.triangleSlotCount(), kGridNoCell);
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
    if (!mesh.isGhost(t)) cellId[t] = grid.cellCount++;

  const std::size_t edgeEstimate = 3 * nv;
  grid.edgeVertices.reserve(edgeEstimate);
  grid.edgeCells.reserve(edgeEstimate);

  // Boundary edges first, in boundary order, with the domain on their left.
  const std::size_t h = hull.size();
  for (const HullEdge& e : hull) {
    grid.boundaryEdges.push_back(static_cast<std::uint32_t>(grid.edgeVertices.size()));
    grid.boundaryCurve.push_back(1);
    grid.edgeVertices.push_back({newId[e.from], newId[e.to]});
    grid.edgeCells.push_back({cellId[e.cell], kGridNoCell});
  }

  // Interior edges, each once (from its triangle with the smaller slot), the triangle on its left.
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    const Triangle& T = mesh.triangle(t);
    if (T.hasInfinite()) continue;
    for (int i = 0; i < 3; ++i) {
      const TriangleId u = T.n[i];
      if (mesh.isGhost(u) || u < t) continue;
      grid.edgeVertices.push_back({newId[T.v[next3(i)]], newId[T.v[prev3(i)]]});
      grid.edgeCells.push_back({cellId[t], cellId[u]});
    }
  }
  grid.curveStart = {0, static_cast<std::uint32_t>(h)};
  return grid;
}

}  // namespace harley
