#include "model/MeasureHistogram.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace harley::ui {

MeasureHistogram measureHistogram(CellMeasure measure, std::span<const double> values) {
  double lo = 0.0, width = 1.0;
  int bins = 10;
  bool openTop = false;
  switch (measure) {
    case CellMeasure::MinAngle:
      lo = 0.0, width = 6.0;
      break;
    case CellMeasure::MaxAngle:
      lo = 60.0, width = 12.0;
      break;
    case CellMeasure::AspectRatio:
      lo = 1.0, width = 1.0, openTop = true;
      break;
    case CellMeasure::Area: {
      double mn = std::numeric_limits<double>::infinity(), mx = -mn;
      for (double v : values)
        if (std::isfinite(v)) mn = std::min(mn, v), mx = std::max(mx, v);
      if (!(mx >= mn)) mn = 0.0, mx = 1.0;
      lo = mn;
      width = mx > mn ? (mx - mn) / bins : 1.0;
      break;
    }
  }
  MeasureHistogram h;
  h.counts.assign(std::size_t(bins), 0);
  for (double v : values) {
    if (std::isnan(v)) continue;
    const double x = std::floor((v - lo) / width);
    const int k = x < 0 ? 0 : x >= bins ? bins - 1 : int(x);
    ++h.counts[std::size_t(k)];
  }
  for (int k = 0; k < bins; ++k) {
    const double edge = lo + k * width;
    if (openTop && k == bins - 1)
      h.labels << QStringLiteral("\u2265%1").arg(edge, 0, 'g', 3);
    else
      h.labels << QString::number(edge, 'g', 3);
  }
  return h;
}

}  // namespace harley::ui
