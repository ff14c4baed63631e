#pragma once
/// \file VtkSolutionFormats.h
/// The VTK layer's solution format for the engine's registry (pipeline/SolutionFormats.h): a .vtu's or a
/// legacy .vtk's point data read (vtk/VtkSolutionReader.h, conservative or primitive) and matched to the
/// grid's points; written as a .vtu of the grid with the solution as point data (vtk/VtkSolutionWriter.h).
/// It takes over the engine's placeholder for these names.

#include "pipeline/SolutionFormats.h"

namespace harley::vtkio {

/// Adds the VTK point-data format to `registry`.
void addVtkSolutionFormats(pipeline::SolutionFormatRegistry& registry);

/// The engine's solution formats and VTK's: what `harley`, `harley-field` and the studio read and write.
pipeline::SolutionFormatRegistry allSolutionFormats();

}  // namespace harley::vtkio
