#include "Output.h"

#include <iomanip>
#include <ostream>
#include <sstream>

#include "io/GridFile.h"
#include "util/Errors.h"
#ifdef HARLEY_WITH_VTK
#include "vtk/VtuWriter.h"
#endif

namespace harley::cli {

std::string real(double v) {
  std::ostringstream s;
  s << std::setprecision(16) << v;
  return s.str();
}

void printPass(std::ostream& out, const RefinementPass& p) {
  out << (p.final ? "Just made the final pass " : "Just made another pass ") << p.points << " " << p.cells
      << " " << real(p.worst) << "\n"
      << std::flush;
}

bool wantsVtu(const std::string& path) { return path.ends_with(".vtu") || path.ends_with(".VTU"); }

void writeMeshOutput(const std::string& path, const Mesh& mesh, const Grid& grid) {
  if (!wantsVtu(path)) {
    writeGridFile(path, grid);
    return;
  }
#ifdef HARLEY_WITH_VTK
  vtkio::writeVtu(path, mesh);
#else
  (void)mesh;
  throw OutputError("cannot write " + path + ": .vtu output needs a build with VTK");
#endif
}

}  // namespace harley::cli
