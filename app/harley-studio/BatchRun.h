#pragma once
// The studio's batch mode for scripts and documentation:
//   harley-studio [--open FILE] [--open-grid GRID] [--open-solution SOLN]
//                 [--triangulate maxmin|minmax] [--refine [--min-angle DEG]]
//                 [--colour-by FIELD] [--contours N]
//                 [--adapt IVAL [--power P] [--max-error E]] [--max-cells N]
//                 [--partition DIM [--partition-type TYPE] [--refine-cut]]
//                 [--export-part FILE] [--export-pvtu FILE.pvtu]
//                 [--export-grid FILE] [--export-solution FILE] [--export-vtu FILE]
//                 [--screenshot OUT.png] [--window-screenshot OUT.png] [--quit]
//   harley-studio FILE [SOLN]      (opens FILE, and SOLN on it)
//   harley-studio --commands FILE  (runs the command file, then exits: 0, or 1 at the first failure)
// Each flag is a shorthand for a command of the command language (commands/CommandRegistry.h): --refine
// --min-angle 25 --max-cells 900 is `refine min-angle 25 max-cells 900`. The actions run in the order listed
// above, whatever the order of the options, and before the lines of a --commands file. FIELD is density,
// pressure, mach, velocity, entropy, enthalpy, measure (the Adapt panel's, IVAL with --adapt), min-angle,
// max-angle, aspect-ratio, area, part or fiedler (the whole mesh's bisection; needs --partition-type
// spectral); --colour is a synonym of --colour-by. TYPE is 1|coordinate, 2|cuthill-mckee, 3|spectral or
// 4|metis; the partitioning runs after the adaptation. It drives the real window on
// whatever X display it is given (Xvfb included).
#include <QString>
#include <optional>
#include <vector>

#include "commands/CommandScript.h"
#include "model/Fields.h"
#include "model/PartitionState.h"
#include "triangulate/SwapCriterion.h"

namespace harley::ui {

class MainWindow;

struct BatchRequest {
  QString commandsFile;  ///< --commands FILE: run after the flags' commands; the program then exits
  QString open;          ///< a point file or a grid (told by content)
  QString openGrid;      ///< a grid
  QString openSolution;  ///< a solution for the grid opened
  std::optional<SwapCriterion> triangulate;
  bool refine = false;                  ///< refine with the Refinement panel's settings
  std::optional<std::size_t> maxCells;  ///< the cell limit of --refine and --adapt
  std::optional<double> minAngle;       ///< --refine by minimum angle instead of aspect ratio
  std::optional<ColourBy> colour;       ///< for Measure, the measure is the Adapt panel's when it runs
  std::optional<int> contours;          ///< contour levels; 0 = off
  std::optional<int> adapt;             ///< one adaptation cycle by this measure (1..10)
  std::optional<double> power;
  std::optional<double> maxError;
  QString exportGrid, exportSolution, exportVtu;
  std::optional<int> partition;  ///< --partition DIM: 2^DIM parts
  std::optional<PartitionMethod> partitionType;
  bool refineCut = false;
  QString exportPart, exportPvtu;
  QString screenshot;        ///< the mesh view only
  QString windowScreenshot;  ///< the whole window, panels included (for documentation)
  bool quit = false;
  bool any() const {
    return !commandsFile.isEmpty() || !open.isEmpty() || !openGrid.isEmpty() || !openSolution.isEmpty() ||
           triangulate || refine || colour || contours || adapt || partition || !exportGrid.isEmpty() ||
           !exportSolution.isEmpty() || !exportVtu.isEmpty() || !screenshot.isEmpty() ||
           !windowScreenshot.isEmpty() || quit;
  }
};

/// Parses the batch options out of the arguments; returns the error message for a bad one (empty if none).
QString parseBatchRequest(const QStringList& arguments, BatchRequest& request);

/// The command lines the flags stand for, in the fixed order of the actions (see above).
std::vector<ScriptLine> batchCommandLines(const BatchRequest& request);

/// Runs the request on a shown window: the flags' commands, then the commands file's, each to its end;
/// at the first failure says why on standard error (a file's line as FILE:LINE: COMMAND: message) and
/// returns 1; otherwise 0.
int runBatch(MainWindow& window, const BatchRequest& request);

}  // namespace harley::ui
