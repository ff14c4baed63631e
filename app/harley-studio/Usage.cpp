#include "Usage.h"

#include <cstdio>
#include <cstring>

#include "Version.h"

namespace harley::ui {

namespace {

// The batch options are BatchRun.h's; keep the two together.
constexpr const char* kUsage =
    "usage: harley-studio [FILE [SOLN]] [options]\n"
    "HARLEY Studio " HARLEY_STUDIO_VERSION
    ": the desktop application. Without options it opens the window; FILE (a point file or a\n"
    "grid, told by content) and SOLN (a solution for that grid) are opened in it.\n"
    "\n"
    "  --commands FILE          run a file of commands (docs/user-guide.md, \"Commands and the console\"),\n"
    "                           after the batch options; `open --discard FILE` there drops a mesh with\n"
    "                           unexported changes, which a plain `open` refuses to; `help` lists the\n"
    "                           commands, among them go-to-cell N, go-to-worst [RANK], mark-worst on|off,\n"
    "                           export-quality FILE (the Quality panel's report as CSV), save-history FILE\n"
    "                           (the session's commands as such a file), user-guide, command-reference\n"
    "\n"
    "Batch options (they run in this order on the real window, whatever their order here):\n"
    "  --open FILE              a point file or a grid\n"
    "  --open-grid GRID         a grid\n"
    "  --open-solution SOLN     a solution for the grid opened\n"
    "  --triangulate maxmin|minmax\n"
    "  --refine                 refine with the Refinement panel's settings\n"
    "  --min-angle DEG          ... by minimum angle instead of aspect ratio\n"
    "  --max-cells N            the cell limit of --refine and --adapt\n"
    "  --colour-by FIELD        density, pressure, mach, velocity, entropy, enthalpy, measure, min-angle,\n"
    "                           max-angle, aspect-ratio, area, part or fiedler (--colour is a synonym)\n"
    "  --contours N             contour levels (0 = off)\n"
    "  --adapt IVAL [--power P] [--max-error E]   one adaptation cycle by measure IVAL (1..10)\n"
    "  --partition DIM          2^DIM parts, after any adaptation\n"
    "  --partition-type TYPE    1|coordinate (default), 2|cuthill-mckee, 3|spectral, 4|metis\n"
    "  --refine-cut             refine each cut (Fiduccia-Mattheyses)\n"
    "  --export-part FILE  --export-pvtu FILE.pvtu   the partition's part file and .pvtu\n"
    "  --export-grid FILE  --export-solution FILE  --export-vtu FILE\n"
    "  --screenshot OUT.png     the mesh view;  --window-screenshot OUT.png  the whole window\n"
    "  --quit                   exit when done (exit status 1 on the first failure)\n"
    "\n"
    "  -h, --help               this text\n"
    "  --version                the program's version\n"
    "\n"
    "The user guide: share/doc/harley-studio/user-guide.md (docs/user-guide.md in the sources).\n";

}  // namespace

std::optional<int> answerInfoOptions(int argc, char** argv) {
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--help") == 0 || std::strcmp(argv[k], "-h") == 0) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (std::strcmp(argv[k], "--version") == 0) {
      std::printf("harley-studio %s\n", HARLEY_STUDIO_VERSION);
      return 0;
    }
  }
  return std::nullopt;
}

}  // namespace harley::ui
