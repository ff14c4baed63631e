#pragma once
// Runs the case a command line asks for and prints what HARLEY printed.
#include <iosfwd>

#include "CommandLine.h"

namespace harley::cli {

/// Exit codes: 0 success, 1 bad input, an impossible request (ImpossibleRequest) or failed output, 2 usage
/// error (a malformed command line) or a capability not available yet.
inline constexpr int kExitOk = 0;
inline constexpr int kExitInputError = 1;
inline constexpr int kExitUsage = 2;

int runCommandLine(const CommandLine& cl, std::istream& in, std::ostream& out, std::ostream& err);

}  // namespace harley::cli
