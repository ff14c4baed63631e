#include "Output.h"

#include <iomanip>
#include <ostream>
#include <sstream>

#include "CaseRunner.h"
#include "PartitionCase.h"
#include "pipeline/MeshFormats.h"
#include "util/Errors.h"
#ifdef HARLEY_WITH_VTK
#include "vtk/VtkFormats.h"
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

void printGridSummary(std::ostream& out, const pipeline::GridOutcome& grid) {
  out << "Number of cells " << grid.grid.cellCount << "\n";
  out << "Number of edges " << grid.grid.edgeVertices.size() << "\n";
  out << "Number of unreachable cells was: " << grid.unreachableCells << "\n";
}

namespace {

// The formats -o chooses from by the name's extension (a HARLEY grid for any other name).
const pipeline::MeshFormatRegistry& outputFormats() {
#ifdef HARLEY_WITH_VTK
  static const pipeline::MeshFormatRegistry formats = vtkio::allMeshFormats();
#else
  static const pipeline::MeshFormatRegistry formats = pipeline::coreMeshFormats();
#endif
  return formats;
}

}  // namespace

void writeGridOutput(const CommandLine& cl, const Mesh& mesh, const Grid& grid,
                     const pipeline::SolutionData* solution, std::ostream& out) {
  if (partitionWritesOutput(cl)) return;
  pipeline::MeshOutput output;
  output.mesh = &mesh;
  output.grid = &grid;
  output.solution = solution;
  outputFormats().forPath(cl.outputGrid).write(cl.outputGrid, output);
  out << "Grid write complete\n";
}

int writeAndPartition(const CommandLine& cl, const Domain& domain, std::istream& in, std::ostream& out) {
  const pipeline::GridOutcome grid = pipeline::gridOf(domain);
  printGridSummary(out, grid);
  writeGridOutput(cl, domain.mesh, grid.grid, nullptr, out);
  if (!cl.partition) return kExitOk;
  PartitionSubject subject;  // Case 5
  subject.grid = &grid.grid;
  return runPartitionCase(cl, subject, in, out);
}

}  // namespace harley::cli
