#include "Usage.h"

#include <cstdio>
#include <cstring>

#include "BatchRun.h"
#include "Version.h"

namespace harley::ui {

namespace {

constexpr const char* kUsage =
    "usage: harley-studio [FILE [SOLN]] [batch flags] [--commands FILE [--verbose]] [--quit]\n"
    "HARLEY Studio " HARLEY_STUDIO_VERSION
    ": the desktop application. Without options it opens the window; FILE (a point file or a\n"
    "grid, told by content) and SOLN (a solution for that grid) are opened in it.\n"
    "\n"
    "  --commands FILE          run a file of commands, one a line (docs/user-guide.md, \"Commands and the\n"
    "                           console\"), after the batch flags, then exit: 0, or 1 at the first failure\n"
    "                           with FILE:LINE: COMMAND: message; a plain `open` there refuses to drop a\n"
    "                           mesh with unexported changes (`open --discard FILE` drops them)\n"
    "  --verbose                print each command and its result on standard output\n"
    "  --quit                   exit when the batch flags are done (exit status 1 on the first failure)\n"
    "  -h, --help               this text\n"
    "  --version                the program's version\n"
    "\n";

}  // namespace

std::optional<int> answerVersion(int argc, char** argv) {
  for (int k = 1; k < argc; ++k)
    if (std::strcmp(argv[k], "--version") == 0) {
      std::printf("harley-studio %s\n", HARLEY_STUDIO_VERSION);
      return 0;
    }
  return std::nullopt;
}

bool asksForHelp(int argc, char** argv) {
  for (int k = 1; k < argc; ++k)
    if (std::strcmp(argv[k], "--help") == 0 || std::strcmp(argv[k], "-h") == 0) return true;
  return false;
}

QString usageText(const CommandRegistry& registry) {
  return QString::fromUtf8(kUsage) + batchUsage(registry) +
         "\nIt needs an X display (or xvfb-run -a); exit status 2 for a bad option or value.\n"
         "The user guide: share/doc/harley-studio/user-guide.md (docs/user-guide.md in the sources).\n";
}

}  // namespace harley::ui
