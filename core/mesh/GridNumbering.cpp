#include "mesh/GridNumbering.h"

#include <algorithm>
#include <atomic>
#include <string>

#include "mesh/Connectivity.h"
#include "util/Errors.h"
#include "util/Parallel.h"
#include "util/Prefault.h"

namespace harley {

namespace {

// Below this many triangle slots the numbering is not worth a thread.
constexpr std::size_t kParallelSlots = 1u << 16;

std::size_t partsFor(const Mesh& mesh) {
  return mesh.triangleSlotCount() < kParallelSlots ? 1 : threadCount();
}

// The hull's vertices in counter-clockwise order, starting at the lexicographically smallest (so the
// numbering does not depend on the insertion order). A ghost (a, b, inf) stands outside hull edge b -> a.
std::vector<VertexId> hullCounterClockwise(const Mesh& mesh) {
  std::vector<VertexId> hull;
  const TriangleId start = mesh.vertexTriangle(kInfiniteVertex);
  TriangleId g = start;
  do {
    const Triangle& G = mesh.triangle(g);
    const int gi = G.indexOf(kInfiniteVertex);
    if (gi < 0) break;  // not a ghost: the mesh is invalid (isValid says why); stop rather than read past it
    hull.push_back(G.v[prev3(gi)]);
    g = G.n[prev3(gi)];  // the ghost of the edge leaving a
  } while (g != start);
  const auto smallest = std::min_element(hull.begin(), hull.end(), [&](VertexId p, VertexId q) {
    const Point2 &a = mesh.point(p), &b = mesh.point(q);
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  std::rotate(hull.begin(), smallest, hull.end());
  return hull;
}

// The cells numbered in slot order, on every thread: each part counts its slots' cells, then numbers them
// from the total of the parts before it, so the numbers are the loop in order's.
void numberCells(const Mesh& mesh, GridNumbering& numbering) {
  const std::size_t slots = mesh.triangleSlotCount();
  const std::size_t parts = partsFor(mesh);
  std::vector<std::uint32_t>& cellId = numbering.cellOfSlot;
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
  numbering.cellCount = first[parts];
}

// The curves' vertices first, curve by curve; then the interior vertices (those of some cell not numbered
// yet: a domain's mesh also holds vertices outside it, such as the corners of the box round its curves) in
// mesh order, on every thread, each part numbering its vertices from the count of those before.
void numberPoints(const Mesh& mesh, const std::vector<std::vector<VertexId>>& curves,
                  GridNumbering& numbering) {
  const std::size_t nv = mesh.vertexCount(), slots = mesh.triangleSlotCount();
  const std::size_t parts = partsFor(mesh);
  std::vector<std::uint32_t>& newId = numbering.pointOfVertex;
  newId.reserve(nv);
  prefaultSpareCapacity(newId, nv, parts);
  newId.assign(nv, kNoId);
  std::vector<VertexId>& vertexOf = numbering.vertexOfPoint;
  vertexOf.reserve(nv);
  numbering.curveStart.push_back(0);
  for (const std::vector<VertexId>& curve : curves) {
    for (VertexId v : curve) {
      newId[v] = static_cast<std::uint32_t>(vertexOf.size());
      vertexOf.push_back(v);
    }
    numbering.curveStart.push_back(static_cast<std::uint32_t>(vertexOf.size()));
  }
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
  first[0] = vertexOf.size();
  for (std::size_t k = 0; k < parts; ++k) first[k + 1] += first[k];
  prefaultSpareCapacity(vertexOf, first[parts], parts);  // (resize's fill is one thread's)
  vertexOf.resize(first[parts]);
  runParts(parts, [&](std::size_t k) {
    std::size_t next = first[k];
    for (std::size_t v = partBegin(nv, parts, k), end = partBegin(nv, parts, k + 1); v < end; ++v) {
      if (!numbered(v)) continue;
      newId[v] = static_cast<std::uint32_t>(next);
      vertexOf[next++] = static_cast<VertexId>(v);
    }
  });
}

// The boundary edges, curve by curve in boundary order, each with the cell on its left (the domain side).
void numberBoundary(const Mesh& mesh, const std::vector<std::vector<VertexId>>& curves,
                    GridNumbering& numbering) {
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const std::vector<VertexId>& curve = curves[k];
    for (std::size_t p = 0; p < curve.size(); ++p) {
      const VertexId from = curve[p], to = curve[(p + 1) % curve.size()];
      const EdgeRef e = findEdge(mesh, from, to);
      if (!e.found() || !mesh.isCell(e.triangle))
        throw GeometryError("boundary curve " + std::to_string(k + 1) +
                            " is not an edge chain of the mesh with the domain on its left");
      numbering.boundary.push_back({numbering.pointOfVertex[from], numbering.pointOfVertex[to],
                                    numbering.cellOfSlot[e.triangle], static_cast<std::uint32_t>(k + 1)});
    }
  }
}

// Each part's interior-edge count, from one pass over the triangles in slot order that looks no neighbour
// up: a cell counts its neighbours in later slots, and a slot that is not a cell (a ghost, a triangle
// outside) takes one off the count of each cell among its neighbours in earlier slots, the edges that are
// not interior after all. Only the neighbours of the slots that are not cells are looked up (a cloud's
// ghosts: a few hundred), where asking of every edge whether its far side is a cell took a cache miss an
// edge.
void countInteriorEdges(const Mesh& mesh, GridNumbering& numbering) {
  const std::size_t slots = mesh.triangleSlotCount();
  const std::size_t parts = partsFor(mesh);
  const std::vector<std::uint32_t>& cellId = numbering.cellOfSlot;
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
  numbering.interiorBefore.assign(parts + 1, 0);
  for (std::size_t k = 0; k < parts; ++k) {
    std::ptrdiff_t edges = 0;
    for (std::size_t j = 0; j < parts; ++j) edges += counted[j][k];
    numbering.interiorBefore[k + 1] = numbering.interiorBefore[k] + static_cast<std::size_t>(edges);
  }
}

}  // namespace

GridNumbering numberDomainGrid(const Mesh& mesh, const std::vector<std::vector<VertexId>>& curves) {
  GridNumbering numbering;
  numberPoints(mesh, curves, numbering);
  numberCells(mesh, numbering);
  numberBoundary(mesh, curves, numbering);
  countInteriorEdges(mesh, numbering);
  return numbering;
}

GridNumbering numberPointCloudGrid(const Mesh& mesh) {
  return numberDomainGrid(mesh, {hullCounterClockwise(mesh)});
}

}  // namespace harley
