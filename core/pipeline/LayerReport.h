#pragma once
/// \file LayerReport.h
/// The boundary layer's screen lines (issue 19), written once for `harley` (which prints them after the
/// layer is grown) and the studio (its yplus and grow-layers commands and its Boundary layer panel say
/// the same words): the first height used, each wall's columns, layers and where its fronts stopped, and
/// the layer's measured statistics.

#include <string>
#include <vector>

#include "pipeline/BoundaryLayers.h"

namespace harley::pipeline {

/// "First layer height: 4.465e-06" (%.3e).
std::string firstHeightLine(double firstHeight);

/// "Boundary layer on curve K: C columns, A to B layers, P points" and
/// "  fronts stopped: requested N, outer size N, gap N, fold N, collision N, neighbour N".
std::vector<std::string> wallLayerLines(const WallLayerSummary& wall);

/// "Boundary layer cells: N, first height A to B, growth A to B, largest angle X (99th percentile Y)".
std::string layerStatisticsLine(const LayerStatistics& statistics);

/// All of them, one per line (each ending in a newline), as harley prints them.
std::string layerReport(const BoundaryLayerOutcome& outcome);

}  // namespace harley::pipeline
