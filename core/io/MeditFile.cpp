#include "io/MeditFile.h"

#include "io/AtomicFile.h"
#include "io/SolverMeshText.h"

namespace harley {

namespace {

void writeMedit(TextWriter& out, const SolverMesh& mesh) {
  checkSolverMesh(mesh);
  std::vector<std::uint32_t> ref(mesh.points.size(), 0);
  for (const BoundaryEdge& e : mesh.boundary)
    for (const std::uint32_t v : {e.a, e.b})
      if (ref[v] == 0) ref[v] = e.marker + 1;
  out.write("MeshVersionFormatted 2\n\nDimension 2\n\nVertices\n");
  out.writeInt(static_cast<long long>(mesh.points.size()));
  out.write('\n');
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    writeShortestReal(out, mesh.points[v].x);
    out.write(' ');
    writeShortestReal(out, mesh.points[v].y);
    out.write(' ');
    out.writeInt(ref[v]);
    out.write('\n');
  }
  out.write("\nEdges\n");
  out.writeInt(static_cast<long long>(mesh.boundary.size()));
  out.write('\n');
  for (const BoundaryEdge& e : mesh.boundary) {
    out.writeInt(e.a + 1LL);
    out.write(' ');
    out.writeInt(e.b + 1LL);
    out.write(' ');
    out.writeInt(e.marker + 1LL);
    out.write('\n');
  }
  out.write("\nTriangles\n");
  out.writeInt(static_cast<long long>(mesh.triangles.size()));
  out.write('\n');
  for (const auto& t : mesh.triangles) {
    for (const std::uint32_t v : t) {
      out.writeInt(v + 1LL);
      out.write(' ');
    }
    out.write("1\n");
  }
  out.write("\nEnd\n");
}

void writeSolution(TextWriter& out, std::span<const Conserved> values) {
  out.write("MeshVersionFormatted 2\n\nDimension 2\n\nSolAtVertices\n");
  out.writeInt(static_cast<long long>(values.size()));
  out.write("\n4 1 1 1 1\n");
  for (const Conserved& u : values) {
    for (const double x : {u.rho, u.rhoU, u.rhoV}) {
      writeShortestReal(out, x);
      out.write(' ');
    }
    writeShortestReal(out, u.E);
    out.write('\n');
  }
  out.write("\nEnd\n");
}

}  // namespace

std::string formatMedit(const SolverMesh& mesh) {
  StringWriter out;
  writeMedit(out, mesh);
  return out.take();
}

void writeMeditFile(const std::string& path, const SolverMesh& mesh) {
  AtomicFileWriter out(path);
  writeMedit(out, mesh);
  out.commit();
}

std::string formatMeditSolution(std::span<const Conserved> values) {
  StringWriter out;
  writeSolution(out, values);
  return out.take();
}

void writeMeditSolution(const std::string& path, std::span<const Conserved> values) {
  AtomicFileWriter out(path);
  writeSolution(out, values);
  out.commit();
}

std::string meditSolutionPath(const std::string& meshPath) {
  const std::string ext = ".mesh";
  if (meshPath.size() > ext.size() && meshPath.ends_with(ext))
    return meshPath.substr(0, meshPath.size() - ext.size()) + ".sol";
  return meshPath + ".sol";
}

}  // namespace harley
