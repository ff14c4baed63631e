#pragma once
// The studio's batch mode for scripts and documentation:
//   harley-studio --open FILE [--triangulate maxmin|minmax] [--refine [--max-cells N] [--min-angle DEG]]
//                 [--colour MEASURE] [--screenshot OUT.png]
//                 [--window-screenshot OUT.png] [--quit]
// It drives the real window on whatever X display it is given (Xvfb included).
#include <QString>
#include <optional>

#include "quality/CellQuality.h"
#include "triangulate/SwapCriterion.h"

namespace harley::ui {

class MainWindow;

struct BatchRequest {
  QString open;
  std::optional<SwapCriterion> triangulate;
  std::optional<CellMeasure> colour;
  bool refine = false;                  ///< refine with the Refinement panel's settings
  std::optional<std::size_t> maxCells;  ///< ... with this many cells at most
  std::optional<double> minAngle;       ///< ... by minimum angle instead of aspect ratio
  QString screenshot;                   ///< the mesh view only
  QString windowScreenshot;             ///< the whole window, panels included (for documentation)
  bool quit = false;
  bool any() const {
    return !open.isEmpty() || triangulate || refine || colour || !screenshot.isEmpty() ||
           !windowScreenshot.isEmpty() || quit;
  }
};

/// Parses the batch options out of the arguments; returns the error message for a bad one (empty if none).
QString parseBatchRequest(const QStringList& arguments, BatchRequest& request);

/// Runs the request on a shown window; returns the process exit code (0 on success).
int runBatch(MainWindow& window, const BatchRequest& request);

}  // namespace harley::ui
