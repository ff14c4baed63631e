#include "pipeline/SolverMeshOutput.h"

#include <algorithm>
#include <stdexcept>

namespace harley::pipeline {

namespace {

// Each cell's triangle from the grid's edges: an edge a -> b has its left cell's corners in the order a, b
// (counter-clockwise) and its right cell's in the order b, a; the third corner is the one another edge of
// the cell adds.
std::vector<std::array<std::uint32_t, 3>> trianglesOf(const Grid& grid) {
  constexpr std::uint32_t kUnset = kNoId;
  std::vector<std::array<std::uint32_t, 3>> triangles(grid.cellCount, {kUnset, kUnset, kUnset});
  const auto note = [&](std::uint32_t cell, std::uint32_t from, std::uint32_t to) {
    if (cell == kNoId) return;
    if (cell >= grid.cellCount) throw std::logic_error("a grid edge names a cell the grid does not have");
    std::array<std::uint32_t, 3>& t = triangles[cell];
    if (t[0] == kUnset) {
      t[0] = from;
      t[1] = to;
    } else if (t[2] == kUnset) {
      for (std::uint32_t v : {from, to})
        if (v != t[0] && v != t[1]) t[2] = v;
    }
  };
  for (std::size_t e = 0; e < grid.edgeVertices.size(); ++e) {
    const auto [a, b] = grid.edgeVertices[e];
    note(grid.edgeCells[e][0], a, b);
    note(grid.edgeCells[e][1], b, a);
  }
  for (const auto& t : triangles)
    if (t[2] == kUnset) throw std::logic_error("a grid cell without three corners");
  return triangles;
}

}  // namespace

SolverMesh solverMeshOf(const Grid& grid, std::vector<Marker> markers) {
  SolverMesh mesh;
  mesh.points = grid.points;
  mesh.triangles = trianglesOf(grid);
  mesh.markers = markersForCurves(std::move(markers), std::max<std::size_t>(grid.curveCount(), 1));
  mesh.boundary.reserve(grid.boundaryEdges.size());
  for (std::size_t k = 0; k < grid.boundaryEdges.size(); ++k) {
    const std::uint32_t e = grid.boundaryEdges[k];
    auto [a, b] = grid.edgeVertices[e];
    if (grid.edgeCells[e][0] == kNoId) std::swap(a, b);  // the domain on the left
    const std::uint32_t curve = k < grid.boundaryCurve.size() ? grid.boundaryCurve[k] : 1;
    mesh.boundary.push_back({a, b, curve == 0 ? 0 : curve - 1});
  }
  std::stable_sort(mesh.boundary.begin(), mesh.boundary.end(),
                   [](const BoundaryEdge& x, const BoundaryEdge& y) { return x.marker < y.marker; });
  return mesh;
}

SolverMesh solverMeshOf(const Domain&, const GridOutcome& grid) { return solverMeshOf(grid.grid); }

std::vector<Conserved> valuesAtGridPoints(std::span<const Conserved> perMeshVertex,
                                          std::span<const VertexId> meshVertexOfGridPoint) {
  std::vector<Conserved> out;
  out.reserve(meshVertexOfGridPoint.size());
  for (VertexId v : meshVertexOfGridPoint) out.push_back(perMeshVertex[v]);
  return out;
}

}  // namespace harley::pipeline
