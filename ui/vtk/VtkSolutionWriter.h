#pragma once
/// \file VtkSolutionWriter.h
/// A solution written back for the solver it came from (`harley -a ... -os FILE.vtu`, issue 18): the grid's
/// points (z = 0) and triangles as an XML unstructured grid, with the solution as point data in the form
/// VtkSolutionReader reads, conservative as SU2 names them (`Density`, the vector `Momentum`, `Energy`) or
/// primitive as foamToVTK does (`rho`, the vector `U`, `p`, from the gamma given).

#include <span>
#include <string>

#include "io/Grid.h"
#include "io/PointSolution.h"

namespace harley::vtkio {

/// Writes atomically through VTK's XML writer. Throws OutputError naming the path, std::invalid_argument
/// when values has not one entry per grid point.
void writeVtkSolution(const std::string& path, const Grid& grid, std::span<const Conserved> values,
                      PointForm form, double gamma);

}  // namespace harley::vtkio
