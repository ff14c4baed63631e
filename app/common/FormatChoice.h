#pragma once
// The format registries of this build, for the programs in app/ (harley's -o, -is and -os; harley-field's
// solution files). harley, compiled with HARLEY_FORMAT_MODULES, takes common/ModuleFormats.h's: the
// engine's formats and stand-ins that load the CGNS and VTK formats as modules when a run uses them.
// harley-field links VTK itself: VTK's registries (vtk/VtkFormats.h, vtk/VtkSolutionFormats.h, each the
// engine's formats with VTK's added) when it is compiled with HARLEY_WITH_VTK, else the engine's
// (pipeline/MeshFormats.h, pipeline/SolutionFormats.h), which refuse a .vtu or .vtk solution with that
// reason. Each registry is made once, on first use.
//
// Inline, not in a .cpp: a program that asks only for the solution formats (harley-field) then links no
// mesh writer (CGNS, OpenFOAM, ...). The macros are defined for the whole program target
// (app/harley/CMakeLists.txt, app/harley-field/CMakeLists.txt), so every file of a program sees the same
// choice. The studio is always built with VTK, and its library (harley_ui) does not include app/: it takes
// VTK's registries itself, once each (ui/model/ExportPlan.h's meshFormats(), model/GridSnapshot.cpp).
#include "pipeline/MeshFormats.h"
#include "pipeline/SolutionFormats.h"
#if defined(HARLEY_FORMAT_MODULES)
#include "common/ModuleFormats.h"
#elif defined(HARLEY_WITH_VTK)
#include "vtk/VtkFormats.h"
#include "vtk/VtkSolutionFormats.h"
#endif

namespace harley::cli {

namespace formatchoice {
#if defined(HARLEY_FORMAT_MODULES)
inline pipeline::MeshFormatRegistry makeMeshFormats() { return moduleMeshFormats(); }
inline pipeline::SolutionFormatRegistry makeSolutionFormats() { return moduleSolutionFormats(); }
#elif defined(HARLEY_WITH_VTK)
inline pipeline::MeshFormatRegistry makeMeshFormats() { return vtkio::allMeshFormats(); }
inline pipeline::SolutionFormatRegistry makeSolutionFormats() { return vtkio::allSolutionFormats(); }
#else
inline pipeline::MeshFormatRegistry makeMeshFormats() { return pipeline::coreMeshFormats(); }
inline pipeline::SolutionFormatRegistry makeSolutionFormats() { return pipeline::coreSolutionFormats(); }
#endif
}  // namespace formatchoice

/// The mesh formats `-o` chooses from by the name's extension (a HARLEY grid for any other name).
inline const pipeline::MeshFormatRegistry& meshFormatsOfThisBuild() {
  static const pipeline::MeshFormatRegistry formats = formatchoice::makeMeshFormats();
  return formats;
}

/// The solution formats `-is`, `-os` and `--l1-error` choose from by the name's extension (a HARLEY
/// solution file for any other name).
inline const pipeline::SolutionFormatRegistry& solutionFormatsOfThisBuild() {
  static const pipeline::SolutionFormatRegistry formats = formatchoice::makeSolutionFormats();
  return formats;
}

}  // namespace harley::cli
