#include "pipeline/FoamFormat.h"

#include "io/FoamMesh.h"
#include "pipeline/SolverMeshOutput.h"

namespace harley::pipeline {

namespace {

class FoamFormat : public MeshFormat {
 public:
  std::string name() const override { return "OpenFOAM polyMesh"; }
  std::vector<std::string> extensions() const override { return {"constant/polyMesh", "constant/polyMesh/"}; }
  bool opensAsDocument() const override { return false; }
  bool needsGrid() const override { return true; }
  void write(const std::string& path, const MeshOutput& output) const override {
    writeFoamPolyMesh(path, solverMeshOfOutput(path, output));
  }
};

}  // namespace

void addFoamFormat(MeshFormatRegistry& registry) { registry.add(std::make_shared<FoamFormat>()); }

}  // namespace harley::pipeline
