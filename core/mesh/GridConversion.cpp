#include "mesh/GridConversion.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>

#include "mesh/GridNumbering.h"
#include "util/Errors.h"
#include "util/Parallel.h"
#include "util/Prefault.h"

namespace harley {

namespace {

// Below this many records the copy is not worth a thread.
constexpr std::size_t kParallelRecords = 1u << 16;

}  // namespace

Grid gridFromNumbering(const Mesh& mesh, const GridNumbering& numbering) {
  Grid grid;
  grid.cellCount = numbering.cellCount;
  grid.curveStart = numbering.curveStart;

  const std::size_t points = numbering.vertexOfPoint.size();
  const std::size_t pointParts = points < kParallelRecords ? 1 : threadCount();
  grid.points.reserve(points);
  prefaultSpareCapacity(grid.points, points, pointParts);  // (resize's fill is one thread's)
  grid.points.resize(points);
  runParts(pointParts, [&](std::size_t k) {
    for (std::size_t i = partBegin(points, pointParts, k), end = partBegin(points, pointParts, k + 1);
         i < end; ++i)
      grid.points[i] = mesh.point(numbering.vertexOfPoint[i]);
  });

  // The boundary edges first, then the interior ones, each part of the slots writing from the count of
  // those before it.
  const std::size_t boundary = numbering.boundary.size(), edges = numbering.edgeCount();
  const std::size_t edgeParts = edges < kParallelRecords ? 1 : threadCount();
  grid.edgeVertices.reserve(edges);
  grid.edgeCells.reserve(edges);
  prefaultSpareCapacity(grid.edgeVertices, edges, edgeParts);  // (resize's fill is one thread's)
  prefaultSpareCapacity(grid.edgeCells, edges, edgeParts);
  grid.edgeVertices.resize(edges);
  grid.edgeCells.resize(edges);
  for (std::size_t e = 0; e < boundary; ++e) {
    const GridBoundaryEdge& b = numbering.boundary[e];
    grid.edgeVertices[e] = {b.from, b.to};
    grid.edgeCells[e] = {b.cell, kNoId};
    grid.boundaryEdges.push_back(static_cast<std::uint32_t>(e));
    grid.boundaryCurve.push_back(b.curve);
  }
  const std::size_t slots = mesh.triangleSlotCount(), parts = numbering.interiorBefore.size() - 1;
  std::atomic<bool> miscounted = false;
  runParts(parts, [&](std::size_t k) {
    std::size_t e = boundary + numbering.interiorBefore[k];
    const std::size_t end = boundary + numbering.interiorBefore[k + 1];
    forEachInteriorEdge(
        mesh, numbering, partBegin(slots, parts, k), partBegin(slots, parts, k + 1),
        [&](TriangleId, int, std::uint32_t from, std::uint32_t to, std::uint32_t left, std::uint32_t right) {
          if (e == end) {  // more than counted: never into the next part's place
            miscounted = true;
            return;
          }
          grid.edgeVertices[e] = {from, to};
          grid.edgeCells[e] = {left, right};
          ++e;
        });
    if (e != end) miscounted = true;
  });
  if (miscounted) throw std::logic_error("grid conversion: the interior edges were miscounted");
  return grid;
}

Grid gridFromMesh(const Mesh& mesh) { return gridFromNumbering(mesh, numberPointCloudGrid(mesh)); }

Grid gridFromDomain(const Mesh& mesh, const std::vector<std::vector<VertexId>>& curves,
                    std::vector<VertexId>* meshVertexOfGridPoint) {
  GridNumbering numbering = numberDomainGrid(mesh, curves);
  Grid grid = gridFromNumbering(mesh, numbering);
  if (meshVertexOfGridPoint) *meshVertexOfGridPoint = std::move(numbering.vertexOfPoint);
  return grid;
}

std::vector<std::array<VertexId, 3>> gridCellCorners(const Grid& grid) {
  // An edge whose left cell is c runs counter-clockwise round c (and its right cell sees it reversed), so
  // two of c's edges give its three corners in order.
  std::vector<std::array<VertexId, 3>> corners(grid.cellCount, {kNoId, kNoId, kNoId});
  for (std::size_t e = 0; e < grid.edgeVertices.size(); ++e) {
    const auto [from, to] = grid.edgeVertices[e];
    const auto [left, right] = grid.edgeCells[e];
    for (int side = 0; side < 2; ++side) {
      const std::uint32_t c = side == 0 ? left : right;
      if (c == kNoId) continue;
      const VertexId a = side == 0 ? from : to, b = side == 0 ? to : from;  // counter-clockwise round c
      auto& k = corners[c];
      if (k[0] == kNoId) {
        k = {a, b, kNoId};
      } else if (k[2] == kNoId && k[1] == a) {
        k[2] = b;
      } else if (k[2] == kNoId && b == k[0]) {
        k = {a, k[0], k[1]};
      }
    }
  }
  for (std::uint32_t c = 0; c < grid.cellCount; ++c)
    if (corners[c][2] == kNoId)
      throw GeometryError("cell " + std::to_string(c + 1) + " of the grid is not a triangle");
  return corners;
}

}  // namespace harley
