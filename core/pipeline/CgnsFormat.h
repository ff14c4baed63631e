#pragma once
/// \file CgnsFormat.h
/// CGNS (`.cgns`, io/CgnsFile.h) for the registry (pipeline/MeshFormats.h): the solver mesh of the run's
/// grid (SolverMeshOutput.h) with MeshOutput::markers, and the solution at the grid's points.
///
/// It and io/CgnsFile are the library `harley_cgns`, not `harley_core`: libcgns brings HDF5 and its own
/// dependencies (some forty shared libraries), which a run that writes no CGNS file should not load. The
/// studio and the tests link it; `harley` opens it as a module when a `.cgns` name is written
/// (docs/dev/architecture.md, "Format modules").

#include "pipeline/MeshFormats.h"

namespace harley::pipeline {

void addCgnsFormat(MeshFormatRegistry& registry);

/// The engine's formats (coreMeshFormats) with CGNS added.
MeshFormatRegistry coreMeshFormatsWithCgns();

}  // namespace harley::pipeline
