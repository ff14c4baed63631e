#include "Output.h"

#include <iomanip>
#include <ostream>
#include <sstream>

#include "CaseRunner.h"
#include "PartitionCase.h"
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

void printGridSummary(std::ostream& out, const pipeline::GridOutcome& grid) {
  out << "Number of cells " << grid.grid.cellCount << "\n";
  out << "Number of edges " << grid.grid.edgeVertices.size() << "\n";
  out << "Number of unreachable cells was: " << grid.unreachableCells << "\n";
}

namespace {

void writeMeshFile(const std::string& path, const Mesh& mesh, const Grid& grid,
                   const OutputSolution* solution) {
  if (!wantsVtu(path)) {
    writeGridFile(path, grid);
    return;
  }
#ifdef HARLEY_WITH_VTK
  if (!solution) {
    vtkio::writeVtu(path, mesh);
    return;
  }
  vtkio::VtuSolution s;
  s.values = solution->values;
  s.gamma = solution->gamma;
  s.cellMeasure = solution->cellMeasure;
  s.measureName = solution->measureName;
  vtkio::writeVtu(path, mesh, s);
#else
  (void)mesh, (void)solution;
  throw OutputError("cannot write " + path + ": .vtu output needs a build with VTK");
#endif
}

}  // namespace

void writeGridOutput(const CommandLine& cl, const Mesh& mesh, const Grid& grid,
                     const OutputSolution* solution, std::ostream& out) {
  if (partitionWritesOutput(cl)) return;
  writeMeshFile(cl.outputGrid, mesh, grid, solution);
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
