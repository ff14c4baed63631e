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
#include "io/Markers.h"
#include "mesh/Mesh.h"
#include "pipeline/GridOutput.h"
#include "pipeline/MeshFormats.h"
#include "refine/Refinement.h"
#include "solution/FlowState.h"

namespace harley::cli {

/// A real as the screen output prints it (16 significant digits).
std::string real(double v);
/// "Just made another pass  points  cells  worst" (or "the final pass"), flushed.
void printPass(std::ostream& out, const RefinementPass& p);

bool wantsVtu(const std::string& path);

/// Reads the grid of -ig, saying so as HARLEY did ("Begin grid read", its counts, "Grid read complete").
Grid readGridSaying(const std::string& path, std::ostream& out);
/// The --curve-boundary choices for a domain of `curves` curves (`of`: "input" or "grid", for the message).
/// Throws UsageError for a curve the domain does not have.
std::vector<CurveBoundary> curveBoundaryChoices(const CommandLine& cl, std::size_t curves,
                                                const std::string& of);

/// "Number of cells N", "Number of edges N", "Number of unreachable cells was: N".
void printGridSummary(std::ostream& out, const pipeline::GridOutcome& grid);
/// Writes -o atomically in the format its name selects (pipeline/MeshFormats.h: .vtu, else a HARLEY grid)
/// unless the partition writes it (partitionWritesOutput), then says "Grid write complete". A .vtu carries
/// `solution` (may be null); a solver format writes it at the grid's points through `meshVertexOfGridPoint`
/// and names the curves by `markers` (empty: curve_K). Throws OutputError.
void writeGridOutput(const CommandLine& cl, const Mesh& mesh, const Grid& grid,
                     const pipeline::SolutionData* solution, std::ostream& out,
                     std::span<const VertexId> meshVertexOfGridPoint = {},
                     const std::vector<Marker>& markers = {});
/// The end of Cases 1 to 3: the grid of `domain`, its summary, -o, and Case 5 when -p is given. Returns the
/// exit code.
int writeAndPartition(const CommandLine& cl, const Domain& domain, std::istream& in, std::ostream& out,
                      const std::vector<Marker>& markers = {});

}  // namespace harley::cli
