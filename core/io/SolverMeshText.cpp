#include "io/SolverMeshText.h"

#include <charconv>
#include <stdexcept>

namespace harley {

void writeShortestReal(TextWriter& out, double value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  out.write(std::string_view(buffer, static_cast<std::size_t>(end - buffer)));
}

void checkSolverMesh(const SolverMesh& mesh) {
  const std::size_t n = mesh.points.size();
  for (const auto& t : mesh.triangles)
    for (const std::uint32_t v : t)
      if (v >= n) throw std::invalid_argument("solver mesh: a triangle names a point it does not have");
  for (const BoundaryEdge& e : mesh.boundary)
    if (e.a >= n || e.b >= n || e.marker >= mesh.markers.size())
      throw std::invalid_argument("solver mesh: a boundary edge names a point or marker it does not have");
}

}  // namespace harley
