#pragma once
/// \file VtkSolutionReader.h
/// A flow solution from another solver's VTK file (`harley -is FILE.vtu|FILE.vtk`, issue 18): the point
/// data of an XML unstructured grid (.vtu) or of a legacy VTK file (.vtk, any data set, as OpenFOAM's
/// foamToVTK writes it), either conservative as SU2 writes them (`Density`, the vector `Momentum`,
/// `Energy`) or primitive as foamToVTK writes them (`rho`, the vector `U`, `p`), converted with the
/// given gamma. The points keep the file's order (z dropped); io/PointSolution.h matches them to a grid.

#include <string>

#include "io/PointSolution.h"

namespace harley::vtkio {

/// Reads `path` by its extension (.vtu or .vtk). Throws InputError naming the file when it cannot be read,
/// has no points, or has neither set of arrays (the message lists the point arrays it has).
PointSolution readVtkSolution(const std::string& path, double gamma);

}  // namespace harley::vtkio
