#pragma once
/// \file CgnsFoamFormats.h
/// The solver mesh formats of this layer for the registry (pipeline/MeshFormats.h): CGNS (`.cgns`,
/// io/CgnsFile.h) and the OpenFOAM polyMesh (a name ending in `constant/polyMesh`, io/FoamMesh.h). Each
/// writes the solver mesh of the run's grid (SolverMeshOutput.h) with MeshOutput::markers.

#include "pipeline/MeshFormats.h"

namespace harley::pipeline {

void addCgnsAndFoamFormats(MeshFormatRegistry& registry);

}  // namespace harley::pipeline
