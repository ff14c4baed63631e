#include "mesh/GridConversion.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>

#include "mesh/Connectivity.h"
#include "util/Errors.h"
#include "util/Parallel.h"
#include "util/Prefault.h"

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
    if (gi < 0) break;  // not a ghost: the mesh is invalid (isValid says why); stop rather than read past it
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

// Below this many triangle slots the numbering is not worth a thread.
constexpr std::size_t kParallelSlots = 1u << 16;

// The cells numbered in slot order, on every thread: each part counts its slots' cells, then numbers them
// from the total of the parts before it, so the numbers are the loop in order's.
std::vector<std::uint32_t> numberCells(const Mesh& mesh, std::uint32_t& cellCount) {
  const std::size_t slots = mesh.triangleSlotCount();
  const std::size_t parts = slots < kParallelSlots ? 1 : threadCount();
  std::vector<std::uint32_t> cellId;
  cellId.reserve(slots);
  prefaultSpareCapacity(cellId, slots, parts);  // (the fill below is one thread's)
  cellId.assign(slots, kNoId);
  std::vector<std::uint32_t> first(parts + 1, 0);
  runParts(parts, [&](std::size_t k) {
    for (std::size_t t = partBegin(slots, parts, k), end = partBegin(slots, parts, k + 1); t < end; ++t)
      first[k + 1] += mesh.isCell(static_cast<TriangleId>(t)) ? 1 : 0;
  });
  for (std::size_t k = 0; k < parts; ++k) first[k + 1] += first[k];
  runParts(parts, [&](std::size_t k) {
    std::uint32_t next = first[k];
    for (std::size_t t = partBegin(slots, parts, k), end = partBegin(slots, parts, k + 1); t < end; ++t)
      if (mesh.isCell(static_cast<TriangleId>(t))) cellId[t] = next++;
  });
  cellCount = first[parts];
  return cellId;
}

// Interior vertices: those of some cell (a domain's mesh also holds vertices outside it, such as the
// corners of the box round its curves) not numbered yet, numbered after the grid's points in mesh order;
// on every thread, each part numbering its vertices from the count of those before.
void appendInteriorVertices(const Mesh& mesh, std::vector<std::uint32_t>& newId, Grid& grid) {
  const std::size_t nv = mesh.vertexCount(), slots = mesh.triangleSlotCount();
  const std::size_t parts = slots < kParallelSlots ? 1 : threadCount();
  std::vector<char> inCell(nv, 0);
  runParts(parts, [&](std::size_t k) {
    for (std::size_t t = partBegin(slots, parts, k), end = partBegin(slots, parts, k + 1); t < end; ++t)
      if (mesh.isCell(static_cast<TriangleId>(t)))
        for (VertexId v : mesh.triangle(static_cast<TriangleId>(t)).v)  // parts may mark a vertex both
          std::atomic_ref<char>(inCell[v]).store(1, std::memory_order_relaxed);
  });
  const auto numbered = [&](std::size_t v) { return newId[v] == kNoId && inCell[v]; };
  std::vector<std::size_t> first(parts + 1, 0);
  runParts(parts, [&](std::size_t k) {
    for (std::size_t v = partBegin(nv, parts, k), end = partBegin(nv, parts, k + 1); v < end; ++v)
      first[k + 1] += numbered(v) ? 1 : 0;
  });
  first[0] = grid.points.size();
  for (std::size_t k = 0; k < parts; ++k) first[k + 1] += first[k];
  prefaultSpareCapacity(grid.points, first[parts], parts);  // (resize's fill is one thread's)
  grid.points.resize(first[parts]);
  runParts(parts, [&](std::size_t k) {
    std::size_t next = first[k];
    for (std::size_t v = partBegin(nv, parts, k), end = partBegin(nv, parts, k + 1); v < end; ++v) {
      if (!numbered(v)) continue;
      newId[v] = static_cast<std::uint32_t>(next);
      grid.points[next++] = mesh.point(static_cast<VertexId>(v));
    }
  });
}

// Interior edges, each once (from its cell with the smaller slot), the cell on its left first, in slot
// order, appended to the grid's edges; on every thread, each part writing from the count of those before.
void appendInteriorEdges(const Mesh& mesh, const std::vector<std::uint32_t>& newId,
                         const std::vector<std::uint32_t>& cellId, Grid& grid) {
  const std::size_t slots = mesh.triangleSlotCount();
  const std::size_t parts = slots < kParallelSlots ? 1 : threadCount();
  // A neighbour is a cell exactly when it has a cell number: one read of cellId, which the edge needs
  // anyway, rather than the neighbour's triangle and flags (two more cache misses an edge).
  const auto interior = [&](TriangleId t, int i) {
    const TriangleId u = mesh.triangle(t).n[i];
    return u > t && u != kNoId && cellId[u] != kNoId;
  };
  // Each part's count, from one pass over the triangles in slot order that looks no neighbour up: a cell
  // counts its neighbours in later slots, and a slot that is not a cell (a ghost, a triangle outside)
  // takes one off the count of each cell among its neighbours in earlier slots, the edges that are not
  // interior after all. Only the neighbours of the slots that are not cells are looked up (a cloud's
  // ghosts: a few hundred), where asking of every edge whether its far side is a cell took a cache miss an
  // edge.
  const auto partOf = [&](std::size_t t) {
    std::size_t k = 0;
    while (t >= partBegin(slots, parts, k + 1)) ++k;
    return k;
  };
  std::vector<std::vector<std::ptrdiff_t>> counted(parts, std::vector<std::ptrdiff_t>(parts, 0));
  runParts(parts, [&](std::size_t k) {
    std::vector<std::ptrdiff_t>& count = counted[k];
    for (std::size_t s = partBegin(slots, parts, k), end = partBegin(slots, parts, k + 1); s < end; ++s) {
      const auto t = static_cast<TriangleId>(s);
      const Triangle& T = mesh.triangle(t);
      if (cellId[t] != kNoId) {
        for (const TriangleId u : T.n) count[k] += u > t && u != kNoId ? 1 : 0;
        continue;
      }
      for (const TriangleId u : T.n)
        if (u < t && cellId[u] != kNoId) --count[partOf(u)];
    }
  });
  std::vector<std::size_t> first(parts + 1, 0);
  first[0] = grid.edgeVertices.size();
  for (std::size_t k = 0; k < parts; ++k) {
    std::ptrdiff_t edges = 0;
    for (std::size_t j = 0; j < parts; ++j) edges += counted[j][k];
    first[k + 1] = first[k] + static_cast<std::size_t>(edges);
  }
  prefaultSpareCapacity(grid.edgeVertices, first[parts], parts);  // (resize's fill is one thread's)
  prefaultSpareCapacity(grid.edgeCells, first[parts], parts);
  grid.edgeVertices.resize(first[parts]);
  grid.edgeCells.resize(first[parts]);
  std::atomic<bool> miscounted = false;
  runParts(parts, [&](std::size_t k) {
    std::size_t e = first[k];
    for (std::size_t s = partBegin(slots, parts, k), end = partBegin(slots, parts, k + 1); s < end; ++s) {
      const auto t = static_cast<TriangleId>(s);
      if (cellId[t] == kNoId) continue;
      const Triangle& T = mesh.triangle(t);
      for (int i = 0; i < 3; ++i) {
        if (!interior(t, i)) continue;
        grid.edgeVertices[e] = {newId[T.v[next3(i)]], newId[T.v[prev3(i)]]};
        grid.edgeCells[e] = {cellId[t], cellId[T.n[i]]};
        ++e;
      }
    }
    if (e != first[k + 1]) miscounted = true;
  });
  if (miscounted) throw std::logic_error("grid conversion: the interior edges were miscounted");
}

}  // namespace

Grid gridFromMesh(const Mesh& mesh) {
  std::vector<VertexId> hull;
  for (const HullEdge& e : hullCounterClockwise(mesh)) hull.push_back(e.from);
  return gridFromDomain(mesh, {hull});
}

Grid gridFromDomain(const Mesh& mesh, const std::vector<std::vector<VertexId>>& curves,
                    std::vector<VertexId>* meshVertexOfGridPoint) {
  Grid grid;
  const std::size_t nv = mesh.vertexCount();

  // Vertices: the curves' first, curve by curve, then the others in mesh order.
  const std::size_t parts = mesh.triangleSlotCount() < kParallelSlots ? 1 : threadCount();
  std::vector<std::uint32_t> newId;
  newId.reserve(nv);
  prefaultSpareCapacity(newId, nv, parts);
  newId.assign(nv, kNoId);
  grid.points.reserve(nv);
  grid.curveStart.push_back(0);
  for (const std::vector<VertexId>& curve : curves) {
    for (VertexId v : curve) {
      newId[v] = static_cast<std::uint32_t>(grid.points.size());
      grid.points.push_back(mesh.point(v));
    }
    grid.curveStart.push_back(static_cast<std::uint32_t>(grid.points.size()));
  }
  appendInteriorVertices(mesh, newId, grid);

  if (meshVertexOfGridPoint) {
    meshVertexOfGridPoint->assign(grid.points.size(), kNoId);
    for (VertexId v = 0; v < nv; ++v)
      if (newId[v] != kNoId) (*meshVertexOfGridPoint)[newId[v]] = v;
  }

  // Cells: the mesh's cells in slot order.
  const std::vector<std::uint32_t> cellId = numberCells(mesh, grid.cellCount);

  const std::size_t edgeEstimate = 3 * nv;
  grid.edgeVertices.reserve(edgeEstimate);
  grid.edgeCells.reserve(edgeEstimate);

  // Boundary edges first, in boundary order, each with the cell on its left (the domain side).
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const std::vector<VertexId>& curve = curves[k];
    for (std::size_t p = 0; p < curve.size(); ++p) {
      const VertexId from = curve[p], to = curve[(p + 1) % curve.size()];
      const EdgeRef e = findEdge(mesh, from, to);
      if (!e.found() || !mesh.isCell(e.triangle))
        throw GeometryError("boundary curve " + std::to_string(k + 1) +
                            " is not an edge chain of the mesh with the domain on its left");
      grid.boundaryEdges.push_back(static_cast<std::uint32_t>(grid.edgeVertices.size()));
      grid.boundaryCurve.push_back(static_cast<std::uint32_t>(k + 1));
      grid.edgeVertices.push_back({newId[from], newId[to]});
      grid.edgeCells.push_back({cellId[e.triangle], kNoId});
    }
  }

  appendInteriorEdges(mesh, newId, cellId, grid);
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
