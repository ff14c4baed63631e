#pragma once
// The format modules a run will use (common/ModuleFormats.h), loaded before its work: a missing or broken
// module stops the run at once, with the error its file would have had, and no file written.
#include "CommandLine.h"

namespace harley::cli {

/// Loads the modules of the run's -o files (a .pvtu's: the VTK module), -os files and -is file. Throws
/// OutputError or InputError naming the file.
void loadFormatModulesFor(const CommandLine& cl);

}  // namespace harley::cli
