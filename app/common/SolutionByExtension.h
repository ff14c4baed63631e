#pragma once
// A flow solution for a grid, read (and written) by the file's extension (`-is` of harley, `--l1-error` of
// harley-field): another solver's point data (SU2's restart_flow.csv, a .vtu or .vtk as SU2 or OpenFOAM's
// foamToVTK writes it) matched to the grid's points by coordinates, or else a HARLEY solution file
// (formats.md section 3). Both programs choose from the one registry of solution formats
// (pipeline/SolutionFormats.h, with VTK's: vtk/VtkSolutionFormats.h), which the studio uses too.
#include <string>

#include "io/Grid.h"
#include "io/PointSolution.h"
#include "io/Solution.h"

namespace harley::cli {

/// Throws InputError naming the file (and the first grid point without a file point), as the readers do;
/// a .vtu or .vtk in a build without VTK is refused with that reason.
/// `form`, when given, is set to the form the file gave the state in (a HARLEY file and a .csv are
/// conservative).
Solution readSolutionByExtension(const std::string& path, const Grid& grid, double gamma,
                                 PointForm* form = nullptr);

/// Writes `solution` (one value per grid point) by the path's extension: .csv SU2's restart_flow.csv, .vtu
/// the grid with point data in `form`, anything else a HARLEY solution file in `encoding`. Throws
/// OutputError naming the path (a .vtu in a build without VTK too).
void writeSolutionByExtension(const std::string& path, const Grid& grid, const Solution& solution,
                              const SolutionEncoding& encoding, PointForm form, double gamma);

}  // namespace harley::cli
