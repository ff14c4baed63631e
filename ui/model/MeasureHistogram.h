#pragma once
/// \file MeasureHistogram.h
/// The Quality panel's histogram of one cell measure: fixed bins where the measure has a natural range
/// (minimum angles 0..60 degrees by 6, maximum angles 60..180 by 12); for aspect ratios and areas, whose
/// values span decades, ten bins of equal width on a log scale between the smallest and the largest value
/// (aspect ratios from 1).

#include <QStringList>
#include <span>
#include <vector>

#include "quality/CellQuality.h"

namespace harley::ui {

struct MeasureHistogram {
  std::vector<std::size_t> counts;
  std::vector<double> edges;  ///< counts.size() + 1 bin edges, increasing: bin k is [edges[k], edges[k+1])
  QStringList labels;         ///< one per bin: its lower end
  bool logScale = false;      ///< the edges are equally spaced in log10
};

/// The histogram of `values` (one per cell) of `measure`. Values outside the bins go to the nearest end bin
/// (an infinite aspect ratio to the last); NaNs are not counted.
MeasureHistogram measureHistogram(CellMeasure measure, std::span<const double> values);

}  // namespace harley::ui
