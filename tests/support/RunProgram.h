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

#ifdef HARLEY_EXE
/// harley itself (a CLI test is compiled with HARLEY_EXE, its path): `harley args` in `dir`.
inline ProgramOutcome runHarley(const std::string& dir, const std::string& args) {
  return runProgram(dir, HARLEY_EXE, args);
}
#endif

/// The input flag of examples/case3.input, quoted (`-i '.../examples/case3.input'`): the three-element
/// airfoil (curves 1 to 3 the slat, the NLR 7301 main element and the flap) in a circle of radius 10
/// (curve 4).
std::string case3InputFlag();

}  // namespace harley::test
