#include "model/MeasureHistogram.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace harley::ui {

namespace {

constexpr int kBins = 10;

// The finite positive extremes of `values` (for a log scale), or nothing.
bool positiveRange(std::span<const double> values, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (double v : values)
    if (std::isfinite(v) && v > 0) lo = std::min(lo, v), hi = std::max(hi, v);
  return hi >= lo;
}

}  // namespace

MeasureHistogram measureHistogram(CellMeasure measure, std::span<const double> values) {
  MeasureHistogram h;
  double lo = 0.0, width = 1.0;
  switch (measure) {
    case CellMeasure::MinAngle:
      lo = 0.0, width = 6.0;
      break;
    case CellMeasure::MaxAngle:
      lo = 60.0, width = 12.0;
      break;
    case CellMeasure::AspectRatio:
    case CellMeasure::Area: {
      h.logScale = true;
      double mn = 1.0, mx = 10.0;
      if (!positiveRange(values, mn, mx)) mn = 1.0, mx = 10.0;
      if (measure == CellMeasure::AspectRatio) mn = 1.0, mx = std::max(mx, 1.0);
      if (!(mx > mn)) mx = mn * 10.0;  // one value: a decade above it
      lo = std::log10(mn);
      width = (std::log10(mx) - lo) / kBins;
      break;
    }
  }
  h.counts.assign(std::size_t(kBins), 0);
  for (double v : values) {
    if (std::isnan(v)) continue;
    const double at = h.logScale ? (v > 0 ? std::log10(v) : -std::numeric_limits<double>::infinity()) : v;
    const double x = std::floor((at - lo) / width);
    const int k = x < 0 ? 0 : x >= kBins ? kBins - 1 : int(x);
    ++h.counts[std::size_t(k)];
  }
  for (int k = 0; k <= kBins; ++k) {
    const double edge = lo + k * width;
    h.edges.push_back(h.logScale ? std::pow(10.0, edge) : edge);
  }
  for (int k = 0; k < kBins; ++k) h.labels << QString::number(h.edges[std::size_t(k)], 'g', 3);
  return h;
}

}  // namespace harley::ui
