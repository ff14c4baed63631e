#include "pipeline/SolverFormats.h"

#include "io/GmshFile.h"
#include "io/MarkerFile.h"
#include "io/MeditFile.h"
#include "io/Su2File.h"
#include "io/TriangleFile.h"
#include "pipeline/SolverMeshOutput.h"
#include "util/Errors.h"

namespace harley::pipeline {

namespace {

// A solver format: the mesh made from the grid, then the format's own writer.
class SolverFormat : public MeshFormat {
 public:
  bool opensAsDocument() const override { return false; }
  bool needsGrid() const override { return true; }
  void write(const std::string& path, const MeshOutput& output) const override {
    if (!output.grid || output.grid->points.empty())
      throw OutputError("cannot write " + path + ": there is no grid");
    writeMesh(path, solverMeshOf(*output.grid, output.markers), output);
  }

 protected:
  virtual void writeMesh(const std::string& path, const SolverMesh& mesh, const MeshOutput& output) const = 0;
};

class Su2Format : public SolverFormat {
 public:
  std::string name() const override { return "SU2 mesh"; }
  std::vector<std::string> extensions() const override { return {".su2"}; }
  void writeMesh(const std::string& path, const SolverMesh& mesh, const MeshOutput&) const override {
    writeSu2File(path, mesh);
  }
};

class MshFormat : public SolverFormat {
 public:
  std::string name() const override { return "Gmsh mesh"; }
  std::vector<std::string> extensions() const override { return {".msh"}; }
  void writeMesh(const std::string& path, const SolverMesh& mesh, const MeshOutput& output) const override {
    writeMshFile(path, mesh, output.mshVersion);
  }
};

class MeditFormat : public SolverFormat {
 public:
  std::string name() const override { return "Medit mesh"; }
  std::vector<std::string> extensions() const override { return {".mesh"}; }
  void writeMesh(const std::string& path, const SolverMesh& mesh, const MeshOutput& output) const override {
    std::vector<Conserved> values;
    if (output.solution && output.mesh) {
      // The solution per mesh vertex, taken in the grid's order.
      const std::vector<VertexId> vertex =
          meshVertexOfGridPoints(*output.mesh, *output.grid, output.meshVertexOfGridPoint);
      values.reserve(vertex.size());
      for (const VertexId v : vertex) values.push_back(output.solution->values[v]);
    }
    writeMeditFile(path, mesh);
    if (!values.empty()) writeMeditSolution(meditSolutionPath(path), values);
  }
};

class TriangleFormat : public SolverFormat {
 public:
  std::string name() const override { return "Triangle files"; }
  std::vector<std::string> extensions() const override { return {".node"}; }
  void writeMesh(const std::string& path, const SolverMesh& mesh, const MeshOutput&) const override {
    const std::string base = triangleBaseName(path);
    writeTriangleFiles(base, mesh);
    if (!allDefaultMarkers(mesh.markers)) writeMarkerFile(markerSidecarPath(base + ".poly"), mesh.markers);
  }
};

}  // namespace

void addSolverMeshFormats(MeshFormatRegistry& registry) {
  registry.add(std::make_shared<Su2Format>());
  registry.add(std::make_shared<MshFormat>());
  registry.add(std::make_shared<MeditFormat>());
  registry.add(std::make_shared<TriangleFormat>());
}

}  // namespace harley::pipeline
