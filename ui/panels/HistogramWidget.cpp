#include "panels/HistogramWidget.h"

#include <QPainter>
#include <algorithm>
#include <cmath>

#include "model/MeasureHistogram.h"

namespace harley::ui {

HistogramWidget::HistogramWidget(QWidget* parent) : QWidget(parent) { setMinimumHeight(170); }

void HistogramWidget::setBins(std::vector<std::size_t> counts, QStringList labels) {
  counts_ = std::move(counts);
  labels_ = std::move(labels);
  axisTitle_.clear();
  update();
}

void HistogramWidget::setHistogram(const MeasureHistogram& h, const QString& title) {
  counts_ = h.counts;
  labels_.clear();
  for (double edge : h.edges) labels_ << QString::number(edge, 'g', 3);
  axisTitle_ = h.logScale ? tr("%1 (log scale)").arg(title) : title;
  update();
}

void HistogramWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().base());
  p.setPen(palette().text().color());
  if (counts_.empty()) {
    p.drawText(rect(), Qt::AlignCenter, tr("no mesh"));
    return;
  }
  const QFontMetrics fm = fontMetrics();
  const int line = fm.height();
  const std::size_t top = std::max<std::size_t>(1, *std::max_element(counts_.begin(), counts_.end()));
  const int axisWidth = fm.horizontalAdvance(QString::number(top)) + 6;
  // Room for: the counts above the bars, the edges and the title below the axis.
  const QRect plot = rect().adjusted(axisWidth + 2, line + 4, -fm.horizontalAdvance("0000") / 2,
                                     -(2 * line + 6 - (axisTitle_.isEmpty() ? line : 0)));
  p.drawLine(plot.bottomLeft(), plot.bottomRight());
  p.drawLine(plot.bottomLeft(), plot.topLeft());
  p.drawText(QRect(0, plot.top() - line / 2, axisWidth, line), Qt::AlignRight | Qt::AlignVCenter,
             QString::number(top));
  p.drawText(QRect(0, plot.bottom() - line / 2, axisWidth, line), Qt::AlignRight | Qt::AlignVCenter, "0");
  const double barWidth = double(plot.width()) / double(counts_.size());
  const bool edges = labels_.size() == qsizetype(counts_.size()) + 1;
  const int labelWidth = fm.horizontalAdvance("0.000");
  const int every = std::max(1, int(std::ceil(labelWidth / std::max(1.0, barWidth))));
  for (std::size_t k = 0; k < counts_.size(); ++k) {
    const int h = int(double(plot.height()) * double(counts_[k]) / double(top));
    const QRectF bar(plot.left() + k * barWidth + 1, plot.bottom() - h, barWidth - 2, h);
    p.fillRect(bar, QColor(90, 140, 210));
    if (counts_[k] > 0 && barWidth >= fm.horizontalAdvance(QString::number(counts_[k])) - 4)
      p.drawText(QRectF(bar.left() - 4, bar.top() - line - 1, bar.width() + 8, line),
                 Qt::AlignHCenter | Qt::AlignBottom, QString::number(counts_[k]));
  }
  const int labels = int(labels_.size());
  for (int k = 0; k < labels; k += every) {
    const double x = plot.left() + k * barWidth + (edges ? 0.0 : 0.5 * barWidth);
    p.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + 3));
    p.drawText(QRectF(x - labelWidth, plot.bottom() + 3, 2 * labelWidth, line),
               Qt::AlignHCenter | Qt::AlignTop, labels_[k]);
  }
  if (!axisTitle_.isEmpty())
    p.drawText(QRect(plot.left(), plot.bottom() + 3 + line, plot.width(), line), Qt::AlignHCenter,
               axisTitle_);
}

}  // namespace harley::ui
