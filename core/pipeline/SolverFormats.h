#pragma once
/// \file SolverFormats.h
/// The solver mesh formats of this layer for the registry (pipeline/MeshFormats.h): CGNS (`.cgns`,
/// io/CgnsFile.h) and the OpenFOAM polyMesh (a name ending in `constant/polyMesh`, io/FoamMesh.h). Each
/// writes MeshOutput::solverMesh, or the grid's own solver mesh with default markers when there is none.

#include "pipeline/MeshFormats.h"

namespace harley::pipeline {

void addSolverFormats(MeshFormatRegistry& registry);

}  // namespace harley::pipeline
