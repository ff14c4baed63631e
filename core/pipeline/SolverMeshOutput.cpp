#include "pipeline/SolverMeshOutput.h"

#include <algorithm>

#include "mesh/GridConversion.h"

namespace harley::pipeline {

SolverMesh solverMeshOf(const Grid& grid, std::span<const Marker> markers) {
  SolverMesh mesh;
  mesh.points = grid.points;
  for (const auto& c : gridCellCorners(grid)) mesh.triangles.push_back({c[0], c[1], c[2]});
  mesh.markers =
      markersForCurves({markers.begin(), markers.end()}, std::max<std::size_t>(grid.curveCount(), 1));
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

}  // namespace harley::pipeline
