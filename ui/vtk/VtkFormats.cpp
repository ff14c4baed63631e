#include "vtk/VtkFormats.h"

#include "util/Errors.h"
#include "vtk/VtuWriter.h"

namespace harley::vtkio {

namespace {

class VtuFormat : public pipeline::MeshFormat {
 public:
  std::string name() const override { return "VTK unstructured grid"; }
  std::vector<std::string> extensions() const override { return {".vtu"}; }
  bool opensAsDocument() const override { return false; }
  bool needsGrid() const override { return false; }
  void write(const std::string& path, const pipeline::MeshOutput& output) const override {
    if (!output.mesh) throw OutputError("cannot write " + path + ": there is no mesh");
    if (!output.solution) {
      writeVtu(path, *output.mesh, output.observer);
      return;
    }
    VtuSolution s;
    s.values = output.solution->values;
    s.gamma = output.solution->gamma;
    s.cellMeasure = output.solution->cellMeasure;
    s.measureName = output.solution->measureName;
    writeVtu(path, *output.mesh, s, output.observer);
  }
};

}  // namespace

void addVtkMeshFormats(pipeline::MeshFormatRegistry& registry) {
  registry.add(std::make_shared<VtuFormat>());
}

pipeline::MeshFormatRegistry allMeshFormats() {
  pipeline::MeshFormatRegistry r = pipeline::coreMeshFormats();
  addVtkMeshFormats(r);
  return r;
}

}  // namespace harley::vtkio
