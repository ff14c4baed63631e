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

void printGridSummary(std::ostream& out, const pipeline::GridOutcome& grid) {
  out << "Number of cells " << grid.grid.cellCount << "\n";
  out << "Number of edges " << grid.grid.edgeVertices.size() << "\n";
  out << "Number of unreachable cells was: " << grid.unreachableCells << "\n";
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

int writeAndPartition(const CommandLine& cl, const Domain& domain, std::istream& in, std::ostream& out) {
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
