#include "panels/HistogramWidget.h"

#include <QPainter>
#include <algorithm>

namespace harley::ui {

HistogramWidget::HistogramWidget(QWidget* parent) : QWidget(parent) { setMinimumHeight(120); }

void HistogramWidget::setBins(std::vector<std::size_t> counts, QStringList labels) {
  counts_ = std::move(counts);
  labels_ = std::move(labels);
  update();
}

void HistogramWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().base());
  if (counts_.empty()) {
    p.drawText(rect(), Qt::AlignCenter, tr("no mesh"));
    return;
  }
  const int labelHeight = fontMetrics().height() + 2;
  const QRect plot = rect().adjusted(4, 4, -4, -labelHeight);
  const std::size_t top = std::max<std::size_t>(1, *std::max_element(counts_.begin(), counts_.end()));
  const double barWidth = double(plot.width()) / double(counts_.size());
  for (std::size_t k = 0; k < counts_.size(); ++k) {
    const int h = int(double(plot.height()) * double(counts_[k]) / double(top));
    const QRectF bar(plot.left() + k * barWidth + 1, plot.bottom() - h, barWidth - 2, h);
    p.fillRect(bar, QColor(90, 140, 210));
    if (k < std::size_t(labels_.size()) && k % 2 == 0)
      p.drawText(QRectF(plot.left() + k * barWidth, plot.bottom() + 2, 2 * barWidth, labelHeight),
                 Qt::AlignLeft | Qt::AlignTop, labels_[int(k)]);
  }
}

}  // namespace harley::ui
