#include "SolutionByExtension.h"

#include <cctype>
#include <cstring>

#include "io/PointSolution.h"
#include "io/RestartCsv.h"
#include "io/SolutionFile.h"
#include "util/Errors.h"
#ifdef HARLEY_WITH_VTK
#include "vtk/VtkSolutionReader.h"
#endif

namespace harley::cli {

namespace {

bool endsWith(const std::string& path, const char* ext) {
  std::string lower = path;
  for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  return lower.size() > std::strlen(ext) && lower.ends_with(ext);
}

}  // namespace

Solution readSolutionByExtension(const std::string& path, const Grid& grid, double gamma) {
  if (endsWith(path, ".csv")) return matchToGrid(readRestartCsv(path), grid.points);
  if (endsWith(path, ".vtu") || endsWith(path, ".vtk")) {
#ifdef HARLEY_WITH_VTK
    return matchToGrid(vtkio::readVtkSolution(path, gamma), grid.points);
#else
    (void)gamma;
    throw InputError(path, 0, "reading a solution from a VTK file needs a build with VTK");
#endif
  }
  return readSolutionFile(path);
}

}  // namespace harley::cli
