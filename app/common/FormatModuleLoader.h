#pragma once
/// \file FormatModuleLoader.h
/// harley's format modules (FormatModule.h), each opened with dlopen the first time it is asked for and
/// kept for the rest of the run. A module is found by the executable's own path (/proc/self/exe, never the
/// current directory): beside it (the build tree, where app/format-modules puts the modules next to
/// harley), else in the installed layout's ${CMAKE_INSTALL_LIBDIR}/harley relative to
/// ${CMAKE_INSTALL_BINDIR}. The environment variable HARLEY_FORMAT_MODULE_DIR, when set and not empty, names
/// the one folder looked in instead (for the tests).

#include <stdexcept>
#include <string>

#include "common/FormatModule.h"

namespace harley::cli {

enum class FormatModuleId { Vtk, Cgns };

/// A module that could not be loaded. what() is "the VTK formats module PATH could not be loaded: REASON"
/// (dlerror()'s text, or what else went wrong), for a caller to put after the file it was reading or
/// writing.
class FormatModuleUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a loaded module added: its formats and writers.
struct LoadedFormatModule {
  pipeline::MeshFormatRegistry meshFormats;
  pipeline::SolutionFormatRegistry solutionFormats;
  formatmodule::PartitionedGridWriter writePartitionedVtu = nullptr;
  formatmodule::PartitionedGridWriter writePvtu = nullptr;
};

/// The module, loaded on the first call (thread-safe). Throws FormatModuleUnavailable, on every call, when
/// it cannot be loaded.
const LoadedFormatModule& formatModule(FormatModuleId id);

/// The file the module is loaded from (it need not exist).
std::string formatModulePath(FormatModuleId id);

}  // namespace harley::cli
