#include "Output.h"

#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "CaseRunner.h"
#include "PartitionCase.h"
#include "common/FormatChoice.h"
#include "io/GridFile.h"
#include "io/MarkerFile.h"
#include "pipeline/FormatRegistry.h"
#include "pipeline/MeshFormats.h"
#include "pipeline/SolverMeshInput.h"
#include "util/Errors.h"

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

// Any case, as the format registry picks the writer: x.Vtu is a .vtu.
bool wantsVtu(const std::string& path) {
  return pipeline::endsInExtension(pipeline::lowerCaseName(path), ".vtu");
}

std::vector<Marker> resolveMarkers(const CommandLine& cl, const std::string& input, std::size_t curves,
                                   std::vector<Marker> start) {
  std::vector<Marker> markers = markersForCurves(std::move(start), curves);
  const std::string sidecar = markerSidecarPath(input);
  if (std::filesystem::exists(sidecar)) applyMarkers(markers, readMarkerFile(sidecar), sidecar);
  std::vector<MarkerAssignment> flags;
  for (const std::string& flag : cl.markerFlags) {
    try {
      flags.push_back(parseMarkerFlag(flag));
    } catch (const std::invalid_argument& e) {
      throw ImpossibleRequest(e.what());
    }
  }
  applyMarkers(markers, flags, "--marker");
  return markers;
}

Grid readGridSaying(const CommandLine& cl, const std::string& path, std::ostream& out,
                    std::vector<Marker>& markers) {
  out << "Begin grid read\n";
  Grid grid;
  if (pipeline::isSolverMeshPath(path)) {
    pipeline::GridRead read = pipeline::readSolverMeshGrid(path);
    grid = std::move(read.grid);
    markers = resolveMarkers(cl, path, grid.curveCount(), std::move(read.markers));
  } else {
    grid = readGridFile(path);
    markers = resolveMarkers(cl, path, grid.curveCount());
  }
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
      throw ImpossibleRequest("--curve-boundary " + std::to_string(curve) + ": there is no curve " +
                              std::to_string(curve) + " (the " + of + " has " + std::to_string(curves) +
                              (curves == 1 ? " curve)" : " curves)"));
    choices.resize(curves, CurveBoundary::Auto);
    choices[curve - 1] = mode;
  }
  return choices;
}

void printGridSummary(std::ostream& out, std::size_t cells, std::size_t edges, std::size_t unreachableCells) {
  out << "Number of cells " << cells << "\n";
  out << "Number of edges " << edges << "\n";
  out << "Number of unreachable cells was: " << unreachableCells << "\n";
}

void printGridSummary(std::ostream& out, const pipeline::GridOutcome& grid) {
  printGridSummary(out, grid.grid.cellCount, grid.grid.edgeVertices.size(), grid.unreachableCells);
}

void writeGridOutput(const CommandLine& cl, pipeline::MeshOutput output, std::ostream& out) {
  output.mshVersion = cl.mshVersion;
  const std::vector<std::string> paths = outputPaths(cl);
  bool wrote = false;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    if (k == 0 && partitionWritesOutput(cl)) continue;
    meshFormatsOfThisBuild().forPath(paths[k]).write(paths[k], output);
    wrote = true;
  }
  if (wrote) out << "Grid write complete\n";
}

bool anyVtuOutput(const CommandLine& cl) {
  for (const std::string& path : outputPaths(cl))
    if (wantsVtu(path)) return true;
  return false;
}

// Whether every file the run writes can be written from the grid's numbering alone (a HARLEY grid,
// straight from the mesh), so that the grid need not be built.
bool outputsNeedOnlyTheNumbering(const CommandLine& cl) {
  if (cl.partition) return false;
  for (const std::string& path : outputPaths(cl))
    if (!meshFormatsOfThisBuild().forPath(path).writesFromNumbering()) return false;
  return true;
}

int writeAndPartition(const CommandLine& cl, const Domain& domain, std::istream& in, std::ostream& out) {
  if (outputsNeedOnlyTheNumbering(cl)) {
    const pipeline::GridNumberingOutcome numbered = pipeline::gridNumberingOf(domain);
    printGridSummary(out, numbered.numbering.cellCount, numbered.numbering.edgeCount(),
                     numbered.unreachableCells);
    pipeline::MeshOutput output;
    output.mesh = &domain.mesh;
    output.numbering = &numbered.numbering;
    output.markers = numbered.markers;
    writeGridOutput(cl, output, out);
    return kExitOk;
  }
  const pipeline::GridOutcome grid = pipeline::gridOf(domain);
  printGridSummary(out, grid);
  pipeline::MeshOutput output;
  output.mesh = &domain.mesh;
  output.grid = &grid.grid;
  output.markers = grid.markers;
  output.meshVertexOfGridPoint = grid.meshVertexOfGridPoint;
  writeGridOutput(cl, output, out);
  if (!cl.partition) return kExitOk;
  PartitionSubject subject;  // Case 5
  subject.grid = &grid.grid;
  return runPartitionCase(cl, subject, in, out);
}

}  // namespace harley::cli
