#include "pipeline/LayerReport.h"

#include <cstdio>

namespace harley::pipeline {

std::string firstHeightLine(double firstHeight) {
  char height[32];
  std::snprintf(height, sizeof height, "%.3e", firstHeight);
  return std::string("First layer height: ") + height;
}

std::vector<std::string> wallLayerLines(const WallLayerSummary& w) {
  std::string stops = "  fronts stopped:";
  for (std::size_t k = 0; k < w.stopped.size(); ++k)
    stops += std::string(k ? ", " : " ") + layerStopName(static_cast<LayerStop>(k)) + " " +
             std::to_string(w.stopped[k]);
  return {"Boundary layer on curve " + std::to_string(w.curve) + ": " + std::to_string(w.columns) +
              " columns, " + std::to_string(w.fewestLayers) + " to " + std::to_string(w.mostLayers) +
              " layers, " + std::to_string(w.points) + " points",
          stops};
}

std::string layerStatisticsLine(const LayerStatistics& s) {
  char line[200];
  std::snprintf(line, sizeof line,
                "Boundary layer cells: %zu, first height %.4g to %.4g, growth %.4g to %.4g, largest angle "
                "%.1f (99th percentile %.1f)",
                s.cells, s.firstHeightMin, s.firstHeightMax, s.growthMin, s.growthMax, s.largestAngle,
                s.largestAngle99);
  return line;
}

std::string layerReport(const BoundaryLayerOutcome& outcome) {
  std::string text = firstHeightLine(outcome.firstHeight) + "\n";
  for (const WallLayerSummary& w : outcome.walls)
    for (const std::string& line : wallLayerLines(w)) text += line + "\n";
  return text + layerStatisticsLine(outcome.statistics) + "\n";
}

}  // namespace harley::pipeline
