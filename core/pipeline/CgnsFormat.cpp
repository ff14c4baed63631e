#include "pipeline/CgnsFormat.h"

#include "io/CgnsFile.h"
#include "pipeline/SolverMeshOutput.h"
#include "util/Errors.h"

namespace harley::pipeline {

namespace {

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
    const SolverMesh mesh = solverMeshOfOutput(path, output);
    if (!output.solution) return writeCgnsFile(path, mesh);
    writeCgnsFile(path, mesh, valuesAtGridPoints(path, output));
  }
};

}  // namespace

void addCgnsFormat(MeshFormatRegistry& registry) { registry.add(std::make_shared<CgnsFormat>()); }

MeshFormatRegistry coreMeshFormatsWithCgns() {
  MeshFormatRegistry r = coreMeshFormats();
  addCgnsFormat(r);
  return r;
}

}  // namespace harley::pipeline
