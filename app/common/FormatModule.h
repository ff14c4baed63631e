#pragma once
/// \file FormatModule.h
/// The contract between `harley` and its format modules (app/format-modules, docs/dev/architecture.md,
/// "Format modules"): a module is a shared object with one C entry point, kFormatModuleEntry, that adds its
/// formats to the tables `harley` hands it. harley opens a module (common/FormatModuleLoader.h) the first
/// time a run reads or writes one of its formats, so a run that does not maps neither VTK nor libcgns.
///
/// Both sides are this project's, built by the same compiler from the same sources; the contract version
/// keeps a module of another build from being used.

#include "pipeline/MeshFormats.h"
#include "pipeline/SolutionFormats.h"
#include "vtk/PvtuWriter.h"  // plain data: vtkio::PartitionedGrid (no VTK header)

namespace harley::formatmodule {

/// Raised whenever Tables or a format's interface changes.
inline constexpr int kContractVersion = 1;

/// The name of the entry point: `extern "C" bool harley_format_module_add(harley::formatmodule::Tables*)`,
/// which returns false (adding nothing) when `contractVersion` is not its own.
inline constexpr const char* kFormatModuleEntry = "harley_format_module_add";

/// A partitioned grid written as VTK XML (Case 5, vtk/PvtuWriter.h).
using PartitionedGridWriter = void (*)(const std::string& path, const vtkio::PartitionedGrid& grid);

/// What a module adds to: the registries (the latest added format takes an extension, as in every
/// registry) and the partition writers (the VTK module's).
struct Tables {
  int contractVersion = kContractVersion;
  pipeline::MeshFormatRegistry* meshFormats = nullptr;
  pipeline::SolutionFormatRegistry* solutionFormats = nullptr;
  PartitionedGridWriter writePartitionedVtu = nullptr;
  PartitionedGridWriter writePvtu = nullptr;
};

using Entry = bool (*)(Tables*);

}  // namespace harley::formatmodule
