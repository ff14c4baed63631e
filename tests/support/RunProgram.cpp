#include "support/RunProgram.h"

#include <sys/wait.h>

#include <cstdio>

#include "support/TestData.h"

namespace harley::test {

ProgramOutcome runProgram(const std::string& dir, const std::string& program, const std::string& args,
                          const std::string& input) {
  const std::string feed =
      input.empty() ? "</dev/null" : "<<'HARLEY_TEST_INPUT'\n" + input + "HARLEY_TEST_INPUT\n";
  const std::string command = "cd '" + dir + "' && '" + program + "' " + args + " 2>&1 " + feed;
  ProgramOutcome run;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  char buffer[4096];
  std::size_t got;
  while ((got = fread(buffer, 1, sizeof buffer, pipe)) > 0) run.out.append(buffer, got);
  const int status = pclose(pipe);
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

std::string case3InputFlag() { return "-i '" + sourcePath("examples/case3.input") + "'"; }

}  // namespace harley::test
