#pragma once
/// \file FoamFormat.h
/// The OpenFOAM polyMesh for the registry (pipeline/MeshFormats.h): a name ending in `constant/polyMesh`
/// (io/FoamMesh.h), the solver mesh of the run's grid (SolverMeshOutput.h) with MeshOutput::markers.
/// CGNS, the other solver format of this layer, is pipeline/CgnsFormat.h, in a library of its own.

#include "pipeline/MeshFormats.h"

namespace harley::pipeline {

void addFoamFormat(MeshFormatRegistry& registry);

}  // namespace harley::pipeline
