#pragma once
/// \file ModuleFormats.h
/// harley's format registries: the engine's own formats, and stand-ins for those of its format modules
/// (FormatModuleLoader.h): CGNS always, VTK's when the build has VTK. A stand-in has the module's format's
/// name, extensions and properties, so lookups and listings are the same as the studio's registries
/// (vtkio::allMeshFormats, vtkio::allSolutionFormats; ModuleFormatsTest compares them) without loading
/// anything; its first read or write loads the module and hands the work to the module's own format.
/// A module that cannot be loaded is an OutputError ("cannot write PATH: the ... module ... could not be
/// loaded: ...") or an InputError naming the file, and nothing is written.

#include <string>

#include "pipeline/MeshFormats.h"
#include "pipeline/SolutionFormats.h"
#include "vtk/PvtuWriter.h"

namespace harley::cli {

pipeline::MeshFormatRegistry moduleMeshFormats();
pipeline::SolutionFormatRegistry moduleSolutionFormats();

/// When `format` is one of the stand-ins, loads its module now, with the errors its write or read would
/// give for `path`; for any other format, nothing. So a run stops before its work, not after it.
void loadModuleToWrite(const pipeline::MeshFormat& format, const std::string& path);
void loadModuleToWrite(const pipeline::SolutionFormat& format, const std::string& path);
void loadModuleToRead(const pipeline::SolutionFormat& format, const std::string& path);
/// Loads the VTK module now, with writePartitionedVtk's errors for `path`.
void loadVtkModuleToWrite(const std::string& path);

/// A partitioned grid as VTK XML through the VTK module: a .pvtu and its pieces when `pvtu`, else one .vtu.
void writePartitionedVtk(const std::string& path, const vtkio::PartitionedGrid& grid, bool pvtu);

}  // namespace harley::cli
