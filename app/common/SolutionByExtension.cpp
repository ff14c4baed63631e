#include "SolutionByExtension.h"

#include "common/FormatChoice.h"

namespace harley::cli {

Solution readSolutionByExtension(const std::string& path, const Grid& grid, double gamma, PointForm* form) {
  pipeline::SolutionInput read =
      solutionFormatsOfThisBuild().forReading(path).read(path, grid.points, gamma, nullptr);
  if (form) *form = read.form;
  return std::move(read.solution);
}

void writeSolutionByExtension(const std::string& path, const Grid& grid, const Solution& solution,
                              const SolutionEncoding& encoding, PointForm form, double gamma) {
  solutionFormatsOfThisBuild().forWriting(path).write(path, {&grid, &solution, encoding, form, gamma});
}

}  // namespace harley::cli
