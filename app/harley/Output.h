#pragma once
// The end every case shares: the grid's counts on the screen, the output file of -o (a HARLEY grid, or a
// .vtu when the name ends so and VTK is built in), and Case 5 when -p asks for it.
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "CommandLine.h"
#include "domain/DomainTriangulation.h"
#include "io/Grid.h"
#include "mesh/Mesh.h"
#include "pipeline/GridOutput.h"
#include "refine/Refinement.h"
#include "solution/FlowState.h"

namespace harley::cli {

/// A real as the screen output prints it (16 significant digits).
std::string real(double v);
/// "Just made another pass  points  cells  worst" (or "the final pass"), flushed.
void printPass(std::ostream& out, const RefinementPass& p);

bool wantsVtu(const std::string& path);

/// What a .vtu output carries beside the cells in Case 4.
struct OutputSolution {
  std::span<const Conserved> values;  ///< U per mesh vertex id
  double gamma = kDefaultGamma;
  std::span<const double> cellMeasure;  ///< per triangle slot
  std::string measureName;
};

/// "Number of cells N", "Number of edges N", "Number of unreachable cells was: N".
void printGridSummary(std::ostream& out, const pipeline::GridOutcome& grid);
/// Writes -o atomically unless the partition writes it (partitionWritesOutput), then says "Grid write
/// complete". Throws OutputError.
void writeGridOutput(const CommandLine& cl, const Mesh& mesh, const Grid& grid,
                     const OutputSolution* solution, std::ostream& out);
/// The end of Cases 1 to 3: the grid of `domain`, its summary, -o, and Case 5 when -p is given. Returns the
/// exit code.
int writeAndPartition(const CommandLine& cl, const Domain& domain, std::istream& in, std::ostream& out);

}  // namespace harley::cli
