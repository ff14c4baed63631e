#include "mesh/Connectivity.h"

#include <vector>

namespace harley {

EdgeRef findEdge(const Mesh& mesh, VertexId u, VertexId w) {
  EdgeRef found;
  forEachTriangleAround(mesh, u, [&](TriangleId t, int k) {
    if (mesh.triangle(t).v[next3(k)] == w) found = {t, prev3(k)};
  });
  return found;
}

std::size_t unreachableCellCount(const Mesh& mesh) {
  const std::size_t slots = mesh.triangleSlotCount();
  TriangleId start = 0;
  while (start < slots && !mesh.isCell(start)) ++start;
  if (start == slots) return 0;
  std::vector<char> seen(slots, 0);
  std::vector<TriangleId> stack{start};
  seen[start] = 1;
  std::size_t reached = 1;
  while (!stack.empty()) {
    const TriangleId t = stack.back();
    stack.pop_back();
    for (TriangleId u : mesh.triangle(t).n) {
      if (seen[u] || !mesh.isCell(u)) continue;
      seen[u] = 1;
      ++reached;
      stack.push_back(u);
    }
  }
  return mesh.cellCount() - reached;
}

std::vector<bool> cellVertexFlags(const Mesh& mesh) {
  std::vector<bool> used(mesh.vertexCount(), false);
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
    if (mesh.isCell(t))
      for (const VertexId v : mesh.triangle(t).v) used[v] = true;
  return used;
}

}  // namespace harley
