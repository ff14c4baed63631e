#include "mesh/MeshGridFile.h"

#include <algorithm>
#include <atomic>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "io/AtomicFile.h"
#include "io/GridRecords.h"
#include "io/ParallelFormat.h"

namespace harley {

namespace {

// The interior edges are formatted in windows of this many triangle slots (about 1.5 edges a slot, 12
// bytes an edge record).
constexpr std::size_t kSlotsPerWindow = 1u << 15;

// The boundary edges' records of a section, then the interior edges' in slot order, windows of slots
// formatted on every thread, emitWindow(text, first slot, last slot) writing a window's.
template <class Boundary, class Window>
void emitEdgeSection(TextWriter& out, const Mesh& mesh, const GridNumbering& numbering,
                     const Boundary& boundary, const Window& emitWindow) {
  for (const GridBoundaryEdge& b : numbering.boundary) boundary(out, b);
  const std::size_t slots = mesh.triangleSlotCount();
  const std::size_t windows = (slots + kSlotsPerWindow - 1) / kSlotsPerWindow;
  emitWindowsInParallel(out, windows, kSlotsPerWindow * 24, [&](TextWriter& text, std::size_t w) {
    emitWindow(text, w * kSlotsPerWindow, std::min(slots, (w + 1) * kSlotsPerWindow));
  });
}

void emitGridOfMesh(TextWriter& out, const Mesh& mesh, const GridNumbering& numbering) {
  const std::size_t points = numbering.vertexOfPoint.size();
  writeGridHeader(out, {numbering.cellCount, numbering.edgeCount(), numbering.boundary.size(), points});
  emitRecordsInParallel(out, points, [&](TextWriter& text, std::size_t i) {
    writeGridPoint(text, mesh.point(numbering.vertexOfPoint[i]));
  });
  // e_to_c. Each slot's interior sides are marked as they go (bit i: the edge opposite corner i), so the
  // vertices' section reads them in order rather than asking again of each neighbour whether it is a cell.
  std::vector<std::uint8_t> interiorSides(mesh.triangleSlotCount(), 0);
  std::atomic<std::size_t> written = 0;
  emitEdgeSection(
      out, mesh, numbering,
      [](TextWriter& text, const GridBoundaryEdge& b) { writeGridIdPair(text, b.cell, kNoId); },
      [&](TextWriter& text, std::size_t first, std::size_t last) {
        std::size_t edges = 0;
        forEachInteriorEdge(
            mesh, numbering, first, last,
            [&](TriangleId t, int i, std::uint32_t, std::uint32_t, std::uint32_t left, std::uint32_t right) {
              writeGridIdPair(text, left, right);
              interiorSides[t] |= static_cast<std::uint8_t>(1u << i);
              ++edges;
            });
        written += edges;
      });
  // The header gave the numbering's count: a file whose sections disagree with it is not written.
  if (written != numbering.interiorEdgeCount())
    throw std::logic_error("grid writer: the interior edges were miscounted");
  // e_to_v.
  const std::vector<std::uint32_t>& pointOf = numbering.pointOfVertex;
  emitEdgeSection(
      out, mesh, numbering,
      [](TextWriter& text, const GridBoundaryEdge& b) { writeGridIdPair(text, b.from, b.to); },
      [&](TextWriter& text, std::size_t first, std::size_t last) {
        for (std::size_t s = first; s < last; ++s) {
          const std::uint8_t sides = interiorSides[s];
          if (sides == 0) continue;
          const Triangle& T = mesh.triangle(static_cast<TriangleId>(s));
          for (int i = 0; i < 3; ++i)
            if ((sides >> i) & 1u) writeGridIdPair(text, pointOf[T.v[next3(i)]], pointOf[T.v[prev3(i)]]);
        }
      });
  // The boundary edges are the first edges.
  std::vector<std::uint32_t> boundaryEdges(numbering.boundary.size()), boundaryCurve;
  std::iota(boundaryEdges.begin(), boundaryEdges.end(), 0u);
  boundaryCurve.reserve(numbering.boundary.size());
  for (const GridBoundaryEdge& b : numbering.boundary) boundaryCurve.push_back(b.curve);
  writeGridBoundary(out, boundaryEdges, boundaryCurve, numbering.curveStart);
}

}  // namespace

void writeGridFileOfMesh(const std::string& path, const Mesh& mesh, const GridNumbering& numbering) {
  AtomicFileWriter out(path);
  emitGridOfMesh(out, mesh, numbering);
  out.commit();
}

std::string formatGridOfMesh(const Mesh& mesh, const GridNumbering& numbering) {
  StringWriter out(numbering.vertexOfPoint.size() * 40 + numbering.edgeCount() * 30 + 64);
  emitGridOfMesh(out, mesh, numbering);
  return out.take();
}

}  // namespace harley
