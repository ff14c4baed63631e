#include "Output.h"

#include <iomanip>
#include <ostream>
#include <sstream>

#include "CaseRunner.h"
#include "PartitionCase.h"
#include "io/GridFile.h"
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

Grid readGridSaying(const std::string& path, std::ostream& out) {
  out << "Begin grid read\n";
  Grid grid = readGridFile(path);
  out << "Number of cells = " << grid.cellCount << "\n"
      << "Number of nodes = " << grid.points.size() << "\n"
      << "Number of edges = " << grid.edgeVertices.size() << "\n"
      << "Number of bc edges = " << grid.boundaryEdges.size() << "\n"
      << "Number of curves = " << grid.curveCount() << "\n"
      << "Grid read complete\n";
  return grid;
}

std::vector<CurveBoundary> curveBoundaryChoices(const CommandLine& cl, std::size_t curves,
                                                const std::string& of) {
  std::vector<CurveBoundary> choices;
  for (const auto& [curve, mode] : cl.curveBoundary) {
    if (curve > curves)
      throw UsageError("--curve-boundary " + std::to_string(curve) + ": the " + of + " has " +
                       std::to_string(curves) + (curves == 1 ? " curve" : " curves"));
    choices.resize(curves, CurveBoundary::Auto);
    choices[curve - 1] = mode;
  }
  return choices;
}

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
                     const pipeline::SolutionData* solution, std::ostream& out,
                     std::span<const VertexId> meshVertexOfGridPoint, const std::vector<Marker>& markers) {
  if (partitionWritesOutput(cl)) return;
  pipeline::MeshOutput output;
  output.mesh = &mesh;
  output.grid = &grid;
  output.solution = solution;
  output.meshVertexOfGridPoint = meshVertexOfGridPoint;
  output.markers = markers;
  outputFormats().forPath(cl.outputGrid).write(cl.outputGrid, output);
  out << "Grid write complete\n";
}

int writeAndPartition(const CommandLine& cl, const Domain& domain, std::istream& in, std::ostream& out,
                      const std::vector<Marker>& markers) {
  const pipeline::GridOutcome grid = pipeline::gridOf(domain);
  printGridSummary(out, grid);
  writeGridOutput(cl, domain.mesh, grid.grid, nullptr, out, grid.meshVertexOfGridPoint, markers);
  if (!cl.partition) return kExitOk;
  PartitionSubject subject;  // Case 5
  subject.grid = &grid.grid;
  return runPartitionCase(cl, subject, in, out);
}

}  // namespace harley::cli
