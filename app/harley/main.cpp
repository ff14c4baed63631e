// harley: the command-line mesh generator. Parses the manual's flags and runs the requested case.
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "CaseRunner.h"
#include "CommandLine.h"
#include "util/Parallel.h"

int main(int argc, char** argv) {
  using namespace harley::cli;
  std::ios::sync_with_stdio(false);
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    // As the manual says: typing the program's name shows its options.
    std::cout << usageText();
    return kExitUsage;
  }
  try {
    const CommandLine cl = parseCommandLine(args);
    if (cl.help) {
      std::cout << usageText();
      return kExitOk;
    }
    if (cl.version) {
      std::cout << "harley (HARLEY Studio) " << HARLEY_VERSION << "\n";
      return kExitOk;
    }
    try {
      harley::threadCountFromEnvironment();  // a bad HARLEY_THREADS is a usage error, as --threads is
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    harley::setThreadCount(cl.threads);
    return runCommandLine(cl, std::cin, std::cout, std::cerr);
  } catch (const UsageError& e) {
    std::cerr << "harley: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::bad_alloc&) {
    std::cerr << "harley: out of memory\n";
    return kExitInputError;
  }
}
