#include "vtk/VtkSolutionFormats.h"

#include "vtk/VtkSolutionReader.h"
#include "vtk/VtkSolutionWriter.h"

namespace harley::vtkio {

namespace {

class VtkPointDataFormat : public pipeline::SolutionFormat {
 public:
  std::string name() const override { return "VTK point data"; }
  std::vector<std::string> extensions() const override { return {".vtu", ".vtk"}; }
  std::vector<std::string> writtenExtensions() const override { return {".vtu"}; }
  bool atItsOwnPoints() const override { return true; }
  pipeline::SolutionInput read(const std::string& path, const std::vector<Point2>& gridPoints, double gamma,
                               ProgressObserver*) const override {
    const PointSolution file = readVtkSolution(path, gamma);
    return {matchToGrid(file, gridPoints), file.form};
  }
  void write(const std::string& path, const pipeline::SolutionOutput& output) const override {
    writeVtkSolution(path, *output.grid, output.solution->values, output.form, output.gamma);
  }
};

}  // namespace

void addVtkSolutionFormats(pipeline::SolutionFormatRegistry& registry) {
  registry.add(std::make_shared<VtkPointDataFormat>());
}

pipeline::SolutionFormatRegistry allSolutionFormats() {
  pipeline::SolutionFormatRegistry r = pipeline::coreSolutionFormats();
  addVtkSolutionFormats(r);
  return r;
}

}  // namespace harley::vtkio
