#pragma once
/// \file HistogramWidget.h
/// The Quality panel's bar chart, painted with QPainter: a count axis (0 and the largest count) at the
/// left, each bar's count above it, the bins' edges along the bottom axis (every other one when crowded)
/// and the axis's title under them ("Aspect ratio (log scale)").

#include <QStringList>
#include <QWidget>
#include <vector>

namespace harley::ui {

struct MeasureHistogram;

class HistogramWidget : public QWidget {
  Q_OBJECT
 public:
  explicit HistogramWidget(QWidget* parent = nullptr);
  /// One count per bin, with the bins' labels (their lower ends).
  void setBins(std::vector<std::size_t> counts, QStringList labels);
  /// A histogram with its edges and scale, under the axis title `title` (the measure's name).
  void setHistogram(const MeasureHistogram& histogram, const QString& title);
  const std::vector<std::size_t>& counts() const { return counts_; }
  /// The bottom axis's title as drawn (the measure, and "(log scale)" for a log histogram).
  const QString& axisTitle() const { return axisTitle_; }
  QSize sizeHint() const override { return {300, 190}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<std::size_t> counts_;
  QStringList labels_;  ///< the bins' edges: counts_.size() + 1 of them, or one per bin
  QString axisTitle_;
};

}  // namespace harley::ui
