#pragma once
/// \file PassPlot.h
/// The refinement's progress as a curve: the worst cell's measure against the number of cells, one point
/// per pass, on a logarithmic measure axis (aspect ratios fall from millions to about 1.5).

#include <QWidget>
#include <vector>

namespace harley::ui {

class PassPlot : public QWidget {
  Q_OBJECT
 public:
  explicit PassPlot(QWidget* parent = nullptr);
  void clear();
  void addPoint(double cells, double worst);
  std::size_t pointCount() const { return points_.size(); }
  QSize sizeHint() const override { return {260, 150}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<QPointF> points_;  // (cells, worst)
};

}  // namespace harley::ui
