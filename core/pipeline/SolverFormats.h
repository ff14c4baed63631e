#pragma once
/// \file SolverFormats.h
/// The solver formats in the mesh-format registry (MeshFormats.h): each writes the SolverMesh of the run's
/// grid (SolverMeshOutput.h) with its markers. SU2 `.su2` (io/Su2File.h); Gmsh `.msh`, version 4.1 or
/// MeshOutput::mshVersion (io/GmshFile.h); Medit `.mesh`, with `.sol` beside it when there is a solution
/// (io/MeditFile.h); Triangle `.node`, with `.ele` and `.poly` beside it (io/TriangleFile.h) and the
/// marker sidecar `BASE.poly.markers` when the markers are not all default, so `-i BASE.poly` names them.

#include "pipeline/MeshFormats.h"

namespace harley::pipeline {

void addSolverMeshFormats(MeshFormatRegistry& registry);

}  // namespace harley::pipeline
