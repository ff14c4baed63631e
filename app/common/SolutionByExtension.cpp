#include "SolutionByExtension.h"

#include "pipeline/SolutionFormats.h"
#ifdef HARLEY_WITH_VTK
#include "vtk/VtkSolutionFormats.h"
#endif

namespace harley::cli {

namespace {

// The formats chosen from by a name's extension (a HARLEY solution file for any other name); without VTK
// the engine's, which refuse a .vtu or .vtk with that reason.
const pipeline::SolutionFormatRegistry& solutionFormats() {
#ifdef HARLEY_WITH_VTK
  static const pipeline::SolutionFormatRegistry formats = vtkio::allSolutionFormats();
#else
  static const pipeline::SolutionFormatRegistry formats = pipeline::coreSolutionFormats();
#endif
  return formats;
}

}  // namespace

Solution readSolutionByExtension(const std::string& path, const Grid& grid, double gamma, PointForm* form) {
  pipeline::SolutionInput read = solutionFormats().forReading(path).read(path, grid.points, gamma, nullptr);
  if (form) *form = read.form;
  return std::move(read.solution);
}

void writeSolutionByExtension(const std::string& path, const Grid& grid, const Solution& solution,
                              const SolutionEncoding& encoding, PointForm form, double gamma) {
  solutionFormats().forWriting(path).write(path, {&grid, &solution, encoding, form, gamma});
}

}  // namespace harley::cli
