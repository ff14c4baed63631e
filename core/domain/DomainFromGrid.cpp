#include "domain/DomainFromGrid.h"

#include <string>

#include "mesh/GridConversion.h"
#include "util/Errors.h"

namespace harley {

Domain domainFromGrid(const Grid& grid) {
  const std::size_t curveCount = grid.curveCount();
  if (curveCount == 0) throw GeometryError("the grid has no boundary curve");

  // The outside first: the constrained triangulation of the curves alone (in the file every curve already
  // has the domain on its left: the outer counter-clockwise, the inner ones clockwise).
  std::vector<std::vector<Point2>> curves(curveCount);
  std::vector<bool> counterClockwise(curveCount, false);
  for (std::size_t k = 0; k < curveCount; ++k) {
    curves[k].assign(grid.points.begin() + grid.curveStart[k], grid.points.begin() + grid.curveStart[k + 1]);
    counterClockwise[k] = k + 1 == curveCount;
  }
  const Domain frame = triangulateDomain(curves, counterClockwise, {}, {});
  const Mesh& outside = frame.mesh;

  Domain domain;
  Mesh& mesh = domain.mesh;
  mesh.reserve(grid.points.size() + 4, grid.cellCount + outside.triangleSlotCount());
  for (const Point2& p : grid.points) mesh.addVertex(p);
  std::vector<VertexId> renumber(outside.vertexCount(), kNoId);
  for (std::size_t k = 0; k < curveCount; ++k)
    for (std::size_t i = 0; i < frame.curves[k].vertices.size(); ++i)
      renumber[frame.curves[k].vertices[i]] = grid.curveStart[k] + static_cast<VertexId>(i);
  for (VertexId v = 0; v < outside.vertexCount(); ++v)
    if (renumber[v] == kNoId) renumber[v] = mesh.addVertex(outside.point(v));  // the box's corners
  const auto newId = [&](VertexId v) { return v == kInfiniteVertex ? kInfiniteVertex : renumber[v]; };

  // The cells, as the grid has them, joined across its interior edges.
  for (const auto& c : gridCellCorners(grid)) mesh.addTriangle(c[0], c[1], c[2]);
  const auto opposite = [&](TriangleId c, VertexId a, VertexId b) {
    const Triangle& t = mesh.triangle(c);
    const int ia = t.indexOf(a);
    if (ia < 0 || t.v[next3(ia)] != b) throw GeometryError("the grid's cells and edges disagree");
    return prev3(ia);
  };
  std::vector<TriangleId> cellLeavingVertex(grid.points.size(),
                                            kNoId);  // the cell left of the boundary edge from v
  for (std::size_t e = 0; e < grid.edgeVertices.size(); ++e) {
    const auto [from, to] = grid.edgeVertices[e];
    const auto [left, right] = grid.edgeCells[e];
    if (right != kNoId)
      mesh.link(left, opposite(left, from, to), right, opposite(right, to, from));
    else
      cellLeavingVertex[from] = left;
  }

  // The outside's triangles (outside-flagged, and the ghosts), joined to each other as they were and to the
  // cells across the boundary edges.
  std::vector<TriangleId> moved(outside.triangleSlotCount(), kNoId);
  for (TriangleId t = 0; t < outside.triangleSlotCount(); ++t) {
    if (outside.isCell(t)) continue;
    const Triangle& T = outside.triangle(t);
    moved[t] = mesh.addTriangle(newId(T.v[0]), newId(T.v[1]), newId(T.v[2]));
    if (!T.hasInfinite()) mesh.setOutside(moved[t], true);
  }
  for (TriangleId t = 0; t < outside.triangleSlotCount(); ++t) {
    if (moved[t] == kNoId) continue;
    const Triangle& T = outside.triangle(t);
    for (int i = 0; i < 3; ++i) {
      if (moved[T.n[i]] != kNoId) {
        mesh.triangle(moved[t]).n[i] = moved[T.n[i]];
        continue;
      }
      // Across a boundary edge p -> q of the outside triangle lies the cell on the left of q -> p.
      const VertexId p = newId(T.v[next3(i)]), q = newId(T.v[prev3(i)]);
      const TriangleId cell = cellLeavingVertex[q];
      if (cell == kNoId) throw GeometryError("the grid's boundary edges do not close its curves");
      mesh.link(moved[t], i, cell, opposite(cell, q, p));
      mesh.setConstrained(moved[t], i, true);
    }
  }
  domain.curves.resize(curveCount);
  domain.markers = markersForCurves({}, curveCount);  // curve K is b_bc K: curve_K until a sidecar names it
  for (std::size_t k = 0; k < curveCount; ++k)
    for (VertexId v = grid.curveStart[k]; v < grid.curveStart[k + 1]; ++v)
      domain.curves[k].vertices.push_back(v);
  std::string why;
  if (!mesh.isValid(&why)) throw GeometryError("the grid's cells do not form a valid triangulation: " + why);
  return domain;
}

}  // namespace harley
