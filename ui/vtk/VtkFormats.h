#pragma once
/// \file VtkFormats.h
/// The VTK layer's mesh formats for the engine's format registry (pipeline/MeshFormats.h): the .vtu, with
/// the cell-quality measures, the flow solution when there is one, and (from the grid) the boundary edges
/// as line cells after the triangles with the cell array "marker" (the curve number; 0 on a triangle).

#include "pipeline/MeshFormats.h"

namespace harley::vtkio {

/// Adds the .vtu format to `registry`.
void addVtkMeshFormats(pipeline::MeshFormatRegistry& registry);

/// The engine's formats, CGNS (pipeline/CgnsFormat.h) and VTK's: what the studio writes, and `harley`
/// through its format modules (app/common/ModuleFormats.h).
pipeline::MeshFormatRegistry allMeshFormats();

}  // namespace harley::vtkio
