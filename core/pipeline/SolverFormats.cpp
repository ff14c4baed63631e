#include "pipeline/SolverFormats.h"

#include "io/CgnsFile.h"
#include "io/FoamMesh.h"
#include "pipeline/SolverMeshOutput.h"
#include "util/Errors.h"

namespace harley::pipeline {

namespace {

// The output's solver mesh: the one given, else made here (into `made`) from the grid.
const SolverMesh& solverMeshFor(const std::string& path, const MeshOutput& output, SolverMesh& made) {
  if (output.solverMesh) return *output.solverMesh;
  if (!output.grid) throw OutputError("cannot write " + path + ": there is no grid");
  made = solverMeshOf(*output.grid);
  return made;
}

class CgnsFormat : public MeshFormat {
 public:
  std::string name() const override { return "CGNS"; }
  std::vector<std::string> extensions() const override { return {".cgns"}; }
  bool opensAsDocument() const override { return false; }
  bool needsGrid() const override { return true; }
  void write(const std::string& path, const MeshOutput& output) const override {
    SolverMesh made;
    const SolverMesh& mesh = solverMeshFor(path, output, made);
    if (!output.solution) return writeCgnsFile(path, mesh);
    if (output.meshVertexOfGridPoint.size() != mesh.points.size())
      throw OutputError("cannot write " + path + ": the solution has no point numbering for the grid");
    writeCgnsFile(path, mesh, valuesAtGridPoints(output.solution->values, output.meshVertexOfGridPoint));
  }
};

class FoamFormat : public MeshFormat {
 public:
  std::string name() const override { return "OpenFOAM polyMesh"; }
  std::vector<std::string> extensions() const override { return {"constant/polymesh", "constant/polymesh/"}; }
  bool opensAsDocument() const override { return false; }
  bool needsGrid() const override { return true; }
  void write(const std::string& path, const MeshOutput& output) const override {
    SolverMesh made;
    writeFoamPolyMesh(path, solverMeshFor(path, output, made));
  }
};

}  // namespace

void addSolverFormats(MeshFormatRegistry& registry) {
  registry.add(std::make_shared<CgnsFormat>());
  registry.add(std::make_shared<FoamFormat>());
}

}  // namespace harley::pipeline
