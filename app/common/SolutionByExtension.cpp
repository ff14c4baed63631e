#include "SolutionByExtension.h"

#include <cctype>
#include <cstring>

#include "io/PointSolution.h"
#include "io/RestartCsv.h"
#include "io/SolutionFile.h"
#include "util/Errors.h"
#ifdef HARLEY_WITH_VTK
#include "vtk/VtkSolutionReader.h"
#include "vtk/VtkSolutionWriter.h"
#endif

namespace harley::cli {

namespace {

bool endsWith(const std::string& path, const char* ext) {
  std::string lower = path;
  for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  return lower.size() > std::strlen(ext) && lower.ends_with(ext);
}

}  // namespace

Solution readSolutionByExtension(const std::string& path, const Grid& grid, double gamma, PointForm* form) {
  if (form) *form = PointForm::Conservative;
  if (endsWith(path, ".csv")) return matchToGrid(readRestartCsv(path), grid.points);
  if (endsWith(path, ".vtu") || endsWith(path, ".vtk")) {
#ifdef HARLEY_WITH_VTK
    const PointSolution file = vtkio::readVtkSolution(path, gamma);
    if (form) *form = file.form;
    return matchToGrid(file, grid.points);
#else
    (void)gamma;
    throw InputError(path, 0, "reading a solution from a VTK file needs a build with VTK");
#endif
  }
  return readSolutionFile(path);
}

void writeSolutionByExtension(const std::string& path, const Grid& grid, const Solution& solution,
                              const SolutionEncoding& encoding, PointForm form, double gamma) {
  if (endsWith(path, ".csv")) return writeRestartCsv(path, grid.points, solution.values);
  if (endsWith(path, ".vtu")) {
#ifdef HARLEY_WITH_VTK
    return vtkio::writeVtkSolution(path, grid, solution.values, form, gamma);
#else
    (void)form;
    throw OutputError("cannot write " + path + ": a VTK solution needs a build with VTK");
#endif
  }
  writeSolutionFile(path, solution, encoding);
}

}  // namespace harley::cli
