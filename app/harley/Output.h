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

/// The markers of a domain of `curves` curves read from `input`: `start` (the file's own names, or none)
/// grown with defaults, then the sidecar `input.markers` when it exists, then the --marker flags. Throws
/// InputError for a bad sidecar line or a curve the domain does not have, ImpossibleRequest for a bad name.
std::vector<Marker> resolveMarkers(const CommandLine& cl, const std::string& input, std::size_t curves,
                                   std::vector<Marker> start = {});

/// Reads the grid of -ig (a HARLEY grid, or an .su2 or .msh mesh), saying so as HARLEY did ("Begin grid
/// read", its counts, "Grid read complete"); `markers` receives its curves' markers (resolveMarkers).
Grid readGridSaying(const CommandLine& cl, const std::string& path, std::ostream& out,
                    std::vector<Marker>& markers);
/// The --curve-boundary choices for a domain of `curves` curves (`of`: "input" or "grid", for the message).
/// Throws UsageError for a curve the domain does not have.
std::vector<CurveBoundary> curveBoundaryChoices(const CommandLine& cl, std::size_t curves,
                                                const std::string& of);

/// "Number of cells N", "Number of edges N", "Number of unreachable cells was: N".
void printGridSummary(std::ostream& out, const pipeline::GridOutcome& grid);
void printGridSummary(std::ostream& out, std::size_t cells, std::size_t edges, std::size_t unreachableCells);
/// Writes every -o atomically in the format its name selects (pipeline/MeshFormats.h), all from `output`
/// (its mesh, grid, markers, solution), except a first -o the partition writes (partitionWritesOutput),
/// then says "Grid write complete". Throws OutputError.
void writeGridOutput(const CommandLine& cl, pipeline::MeshOutput output, std::ostream& out);
/// True when some -o is a .vtu (which needs the mesh, not only the grid).
bool anyVtuOutput(const CommandLine& cl);
/// The end of Cases 1 to 3: the grid of `domain`, its summary, -o, and Case 5 when -p is given. Returns the
/// exit code.
int writeAndPartition(const CommandLine& cl, const Domain& domain, std::istream& in, std::ostream& out);

}  // namespace harley::cli
