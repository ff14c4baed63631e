#include "pipeline/CgnsFoamFormats.h"

#include "io/CgnsFile.h"
#include "io/FoamMesh.h"
#include "pipeline/SolverMeshOutput.h"
#include "util/Errors.h"

namespace harley::pipeline {

namespace {

SolverMesh solverMeshFor(const std::string& path, const MeshOutput& output) {
  if (!output.grid) throw OutputError("cannot write " + path + ": there is no grid");
  return solverMeshOf(*output.grid, output.markers);
}

// U at each grid point, from U per mesh vertex through the mesh vertex of each grid point.
std::vector<Conserved> valuesAtGridPoints(const std::string& path, const MeshOutput& output) {
  if (output.meshVertexOfGridPoint.size() != output.grid->points.size())
    throw OutputError("cannot write " + path + ": the solution has no point numbering for the grid");
  std::vector<Conserved> values;
  values.reserve(output.meshVertexOfGridPoint.size());
  for (VertexId v : output.meshVertexOfGridPoint) values.push_back(output.solution->values[v]);
  return values;
}

class CgnsFormat : public MeshFormat {
 public:
  std::string name() const override { return "CGNS"; }
  std::vector<std::string> extensions() const override { return {".cgns"}; }
  bool opensAsDocument() const override { return false; }
  bool needsGrid() const override { return true; }
  void write(const std::string& path, const MeshOutput& output) const override {
    const SolverMesh mesh = solverMeshFor(path, output);
    if (!output.solution) return writeCgnsFile(path, mesh);
    writeCgnsFile(path, mesh, valuesAtGridPoints(path, output));
  }
};

class FoamFormat : public MeshFormat {
 public:
  std::string name() const override { return "OpenFOAM polyMesh"; }
  std::vector<std::string> extensions() const override { return {"constant/polyMesh", "constant/polyMesh/"}; }
  bool opensAsDocument() const override { return false; }
  bool needsGrid() const override { return true; }
  void write(const std::string& path, const MeshOutput& output) const override {
    writeFoamPolyMesh(path, solverMeshFor(path, output));
  }
};

}  // namespace

void addCgnsAndFoamFormats(MeshFormatRegistry& registry) {
  registry.add(std::make_shared<CgnsFormat>());
  registry.add(std::make_shared<FoamFormat>());
}

}  // namespace harley::pipeline
