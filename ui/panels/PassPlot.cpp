#include "panels/PassPlot.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace harley::ui {

PassPlot::PassPlot(QWidget* parent) : QWidget(parent) { setMinimumHeight(120); }

void PassPlot::clear() {
  points_.clear();
  update();
}

void PassPlot::addPoint(double cells, double worst) {
  points_.push_back({cells, worst});
  update();
}

void PassPlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().base());
  const QRectF area = QRectF(rect()).adjusted(36, 6, -6, -18);
  p.setPen(palette().color(QPalette::Mid));
  p.drawRect(area);
  if (points_.empty()) {
    p.setPen(palette().color(QPalette::Text));
    p.drawText(rect(), Qt::AlignCenter, tr("worst measure against cells"));
    return;
  }
  double x0 = points_.front().x(), x1 = x0, y0 = points_.front().y(), y1 = y0;
  for (const QPointF& q : points_) {
    x0 = std::min(x0, q.x());
    x1 = std::max(x1, q.x());
    y0 = std::min(y0, q.y());
    y1 = std::max(y1, q.y());
  }
  const bool logY = y0 > 0 && y1 / y0 > 20;
  const auto fy = [&](double y) { return logY ? std::log10(y) : y; };
  const double ly0 = fy(y0), ly1 = fy(y1) > fy(y0) ? fy(y1) : fy(y0) + 1;
  const double lx1 = x1 > x0 ? x1 : x0 + 1;
  const auto map = [&](const QPointF& q) {
    return QPointF(area.left() + area.width() * (q.x() - x0) / (lx1 - x0),
                   area.bottom() - area.height() * (fy(q.y()) - ly0) / (ly1 - ly0));
  };
  QPainterPath path(map(points_.front()));
  for (const QPointF& q : points_) path.lineTo(map(q));
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QPen(QColor(200, 80, 40), 2));
  p.drawPath(path);
  for (const QPointF& q : points_) p.drawEllipse(map(q), 2.5, 2.5);
  p.setPen(palette().color(QPalette::Text));
  p.drawText(QRectF(0, area.top() - 2, 34, 14), Qt::AlignRight, QString::number(y1, 'g', 3));
  p.drawText(QRectF(0, area.bottom() - 12, 34, 14), Qt::AlignRight, QString::number(y0, 'g', 3));
  p.drawText(QRectF(area.left(), area.bottom() + 2, 80, 14), Qt::AlignLeft, QString::number(x0, 'f', 0));
  p.drawText(QRectF(area.right() - 80, area.bottom() + 2, 80, 14), Qt::AlignRight,
             tr("%1 cells").arg(x1, 0, 'f', 0));
}

}  // namespace harley::ui
