#pragma once
/// \file PointSolution.h
/// A flow solution as another solver writes it (issue 18): U at points given by their coordinates, in the
/// file's order, not the grid's (SU2's restart_flow.csv, a .vtu or .vtk's point data). matchToGrid puts
/// it in grid order by coordinates.

#include <cstddef>
#include <string>
#include <vector>

#include "geometry/Point.h"
#include "io/Solution.h"

namespace harley {

/// How a file gives the state: conservative (SU2's Density, Momentum, Energy) or primitive (foamToVTK's
/// rho, U, p). A solution written back for the same solver (`-os FILE.vtu`) keeps the form it came in.
enum class PointForm { Conservative, Primitive };

struct PointSolution {
  std::string fileName;  ///< for messages
  PointForm form = PointForm::Conservative;
  std::vector<Point2> points;
  std::vector<Conserved> values;  ///< one per point
};

/// How near a file's point must be to a grid point to be it: 1e-6 of the grid's extent (the larger side of
/// its bounding box). A solver's text (SU2 writes 15 significant digits) or single-precision points (a
/// .vtk of foamToVTK) do not give the grid's doubles back exactly.
inline constexpr double kPointMatchTolerance = 1e-6;

/// The solution at each of `gridPoints`, from the nearest file point within the tolerance; a file point
/// repeated (at another z, as a one-cell-thick OpenFOAM mesh has it) is the same point. Points of the file
/// no grid point takes are ignored. Throws InputError naming the file and the first grid point (1-based)
/// that has no file point, with its coordinates.
Solution matchToGrid(const PointSolution& file, const std::vector<Point2>& gridPoints);

}  // namespace harley
