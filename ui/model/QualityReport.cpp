#include "model/QualityReport.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace harley::ui {

namespace {

bool smallIsBad(CellMeasure m) { return m == CellMeasure::MinAngle || m == CellMeasure::Area; }

QString number(double x) { return QString::number(x, 'g', 12); }

}  // namespace

bool worseCell(CellMeasure measure, double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && !std::isnan(b);
  return smallIsBad(measure) ? a < b : a > b;
}

QualityReport qualityReport(const Mesh& mesh, CellMeasure measure, double threshold, std::size_t worstCount) {
  QualityReport r;
  r.measure = measure;
  r.threshold = threshold;
  const std::vector<double> values = cellMeasure(mesh, measure);
  r.cells = values.size();
  r.histogram = measureHistogram(measure, values);
  for (double v : values)
    if (v < threshold) ++r.below;
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  const std::size_t n = std::min(worstCount, order.size());
  std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(n), order.end(),
                    [&](std::size_t a, std::size_t b) {
                      if (worseCell(measure, values[a], values[b])) return true;
                      if (worseCell(measure, values[b], values[a])) return false;
                      return a < b;
                    });
  order.resize(n);
  // Cell k (0-based, cell order) is the k-th real triangle in slot order.
  std::vector<TriangleId> cellSlots;
  cellSlots.reserve(values.size());
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
    if (mesh.isCell(t)) cellSlots.push_back(t);
  for (std::size_t k : order) r.worst.push_back({k + 1, cellSlots[k], values[k]});
  return r;
}

TriangleId cellSlot(const Mesh& mesh, std::size_t cell) {
  std::size_t k = 0;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
    if (mesh.isCell(t) && ++k == cell) return t;
  return kNoId;
}

QString qualityReportCsv(const QualityReport& r) {
  QString csv = QStringLiteral("kind,number,lower,upper,count,cell,value\n");
  csv += QStringLiteral("below,,,%1,%2,,\n").arg(number(r.threshold)).arg(r.below);
  const MeasureHistogram& h = r.histogram;
  for (std::size_t k = 0; k < h.counts.size(); ++k)
    csv += QStringLiteral("bin,%1,%2,%3,%4,,\n")
               .arg(k + 1)
               .arg(number(h.edges[k]), number(h.edges[k + 1]))
               .arg(h.counts[k]);
  for (std::size_t k = 0; k < r.worst.size(); ++k)
    csv +=
        QStringLiteral("worst,%1,,,,%2,%3\n").arg(k + 1).arg(r.worst[k].cell).arg(number(r.worst[k].value));
  return csv;
}

}  // namespace harley::ui
