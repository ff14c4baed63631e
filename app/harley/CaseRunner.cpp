#include "CaseRunner.h"

#include <ostream>
#include <vector>

#include "io/GridFile.h"
#include "io/PointFile.h"
#include "mesh/GridConversion.h"
#include "triangulate/Triangulation.h"
#include "util/Errors.h"

namespace harley::cli {

namespace {

// Flags for capabilities that later versions build: they are accepted by the parser (so scripts written
// for HARLEY get a clear answer) and refused here.
const char* unavailableCapability(const CommandLine& cl) {
  if (cl.adapt) return "-a (solution-adaptive refinement)";
  if (!cl.inputGrid.empty()) return "-ig (reading an initial grid for adaptation)";
  if (!cl.inputSolution.empty()) return "-is (reading a solution for adaptation)";
  if (cl.outputSolutionGiven) return "-os (writing an interpolated solution)";
  if (cl.refineMeasure) return "-r (solution refinement measures)";
  if (cl.partition) return "-p (mesh partitioning)";
  return nullptr;
}

// Cells the flood fill from the first cell does not reach through shared edges: the manual's
// "unreachable cells", a check that the written mesh is one connected piece.
std::size_t unreachableCells(const Grid& grid) {
  if (grid.cellCount == 0) return 0;
  std::vector<std::vector<std::uint32_t>> adjacent(grid.cellCount);
  for (const auto& c : grid.edgeCells)
    if (c[0] != kGridNoCell && c[1] != kGridNoCell) {
      adjacent[c[0]].push_back(c[1]);
      adjacent[c[1]].push_back(c[0]);
    }
  std::vector<char> seen(grid.cellCount, 0);
  std::vector<std::uint32_t> stack{0};
  seen[0] = 1;
  std::size_t reached = 1;
  while (!stack.empty()) {
    const std::uint32_t c = stack.back();
    stack.pop_back();
    for (std::uint32_t d : adjacent[c])
      if (!seen[d]) {
        seen[d] = 1;
        ++reached;
        stack.push_back(d);
      }
  }
  return grid.cellCount - reached;
}

int triangulateCloud(const CommandLine& cl, const PointInput& input, std::ostream& out) {
  out << "Reading curve 1 Number of points " << input.interior.size() << "\n";
  TriangulationOptions options;
  options.criterion = cl.minmax ? SwapCriterion::MinMax : SwapCriterion::MaxMin;
  options.order = cl.order;
  const PointCloudTriangulation result = triangulatePointCloud(input.interior, options);
  if (result.duplicateCount > 0)
    out << "Merged " << result.duplicateCount << " duplicate points (exact copies of earlier points)\n";
  const Grid grid = gridFromMesh(result.mesh);
  out << "Number of cells " << grid.cellCount << "\n";
  out << "Number of edges " << grid.edgeVertices.size() << "\n";
  out << "Number of unreachable cells was: " << unreachableCells(grid) << "\n";
  writeGridFile(cl.outputGrid, grid);
  out << "Grid write complete\n";
  return kExitOk;
}

}  // namespace

int runCommandLine(const CommandLine& cl, std::ostream& out, std::ostream& err) {
  if (const char* what = unavailableCapability(cl)) {
    err << "harley: " << what << " is not available yet in this version\n";
    return kExitUsage;
  }
  if (cl.inputPoints.empty()) {
    err << "harley: no input point file given (use -i FILE; harley --help lists the options)\n";
    return kExitUsage;
  }
  out << (cl.minmax ? "You have chosen a Min-Max triangulation\n" : "You have chosen a Max-Min triangulation\n");
  try {
    const PointInput input = readPointFile(cl.inputPoints);
    if (!input.curves.empty()) {
      err << "harley: " << cl.inputPoints << ": the file has " << input.curves.size()
          << " boundary curves; constrained and Steiner triangulation of curves (Cases 2 and 3) is not "
             "available yet in this version\n";
      return kExitUsage;
    }
    return triangulateCloud(cl, input, out);
  } catch (const InputError& e) {
    err << "harley: " << e.what() << "\n";
  } catch (const GeometryError& e) {
    err << "harley: " << cl.inputPoints << ": " << e.what() << "\n";
  } catch (const OutputError& e) {
    err << "harley: " << e.what() << "\n";
  }
  return kExitInputError;
}

}  // namespace harley::cli
