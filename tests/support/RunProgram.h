#pragma once
// Running one of the project's programs as a user would, for the CLI tests: in a directory, with standard
// input from a text (or /dev/null), standard output and error captured together, in order.
#include <string>

namespace harley::test {

struct ProgramOutcome {
  int exitCode = -1;  ///< -1 when the program did not exit normally (a signal)
  std::string out;    ///< standard output and standard error together
};

/// Runs `program args` (args as a shell would split them) in `dir`; `input` is fed on standard input
/// (nothing: /dev/null).
ProgramOutcome runProgram(const std::string& dir, const std::string& program, const std::string& args,
                          const std::string& input = "");

}  // namespace harley::test
