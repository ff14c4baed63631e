#pragma once
/// \file DisplayOptions.h
/// What the mesh view draws besides the cells and their colours: the Display panel's and the View menu's
/// toggles (one struct, so both controls and the view agree), and the quality threshold.

#include <optional>

#include "quality/CellQuality.h"

namespace harley::ui {

/// Cell edges: drawn, hidden, or decided by the view (hidden when they would be denser than
/// DisplayOptions::kMinEdgePixels at the current zoom, or the mesh has more than kMaxAutoEdgeCells cells).
enum class EdgeMode { Automatic, Shown, Hidden };

struct DisplayOptions {
  /// Automatic edges need this many device pixels between edges on average...
  static constexpr double kMinEdgePixels = 4.0;
  /// ...and at most this many cells (more edges cost too much per frame in software OpenGL).
  static constexpr long long kMaxAutoEdgeCells = 300000;
  /// Cell numbers are drawn only when at most this many cells are in view.
  static constexpr long long kMaxNumberedCells = 200;

  EdgeMode edges = EdgeMode::Automatic;
  bool vertices = false;
  bool curves = true;
  /// The boundary curves coloured by their markers, with the markers' legend (when no field has it).
  bool markers = false;
  bool cellNumbers = false;
  bool scaleBar = true;

  bool operator==(const DisplayOptions&) const = default;
};

/// Show only the cells whose `measure` is below `below`.
struct CellThreshold {
  CellMeasure measure = CellMeasure::MinAngle;
  double below = 30.0;
  bool operator==(const CellThreshold&) const = default;
};

}  // namespace harley::ui
