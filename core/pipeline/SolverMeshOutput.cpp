#include "pipeline/SolverMeshOutput.h"

#include <bit>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

#include "mesh/GridConversion.h"
#include "util/Errors.h"

namespace harley::pipeline {

SolverMesh solverMeshOfOutput(const std::string& path, const MeshOutput& output) {
  if (!output.grid) throw OutputError("cannot write " + path + ": there is no grid");
  return solverMeshOf(*output.grid, output.markers);
}

SolverMesh solverMeshOf(const Grid& grid, std::span<const Marker> markers) {
  SolverMesh out;
  out.points = grid.points;
  for (const auto& c : gridCellCorners(grid)) out.triangles.push_back({c[0], c[1], c[2]});
  out.boundary.reserve(grid.boundaryEdges.size());
  for (std::size_t i = 0; i < grid.boundaryEdges.size(); ++i) {
    // A boundary edge has its cell on the left (formats.md): from -> to runs with the domain on the left.
    const auto [from, to] = grid.edgeVertices[grid.boundaryEdges[i]];
    out.boundary.push_back({from, to, grid.boundaryCurve[i] - 1});
  }
  out.markers = markersForCurves({markers.begin(), markers.end()}, grid.curveCount());
  return out;
}

std::vector<VertexId> meshVertexOfGridPoints(const Mesh& mesh, const Grid& grid,
                                             std::span<const VertexId> given) {
  if (given.size() == grid.points.size()) return {given.begin(), given.end()};
  const auto key = [](const Point2& p) {
    return std::bit_cast<std::uint64_t>(p.x) * 0x9E3779B97F4A7C15ull ^ std::bit_cast<std::uint64_t>(p.y);
  };
  std::unordered_multimap<std::uint64_t, VertexId> byPlace;
  byPlace.reserve(mesh.vertexCount());
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) byPlace.emplace(key(mesh.point(v)), v);
  std::vector<VertexId> out;
  out.reserve(grid.points.size());
  for (const Point2& p : grid.points) {
    VertexId found = kNoId;
    const auto [first, last] = byPlace.equal_range(key(p));
    for (auto it = first; it != last; ++it)
      if (mesh.point(it->second).x == p.x && mesh.point(it->second).y == p.y) found = it->second;
    if (found == kNoId) throw std::logic_error("a grid point is not a vertex of its mesh");
    out.push_back(found);
  }
  return out;
}

}  // namespace harley::pipeline
