#pragma once
/// \file MeasureHistogram.h
/// The Quality panel's histogram of one cell measure: fixed bins where the measure has a natural range
/// (minimum angles 0..60 degrees by 6, maximum angles 60..180 by 12, aspect ratios 1..10 by 1 with the
/// last bin "10 and above"), ten equal bins between the extremes for areas.

#include <QStringList>
#include <span>
#include <vector>

#include "quality/CellQuality.h"

namespace harley::ui {

struct MeasureHistogram {
  std::vector<std::size_t> counts;
  QStringList labels;  ///< one per bin: its lower end ("≥10" for the open last bin of aspect ratios)
};

/// The histogram of `values` (one per cell) of `measure`. Values outside the bins go to the nearest end bin.
MeasureHistogram measureHistogram(CellMeasure measure, std::span<const double> values);

}  // namespace harley::ui
