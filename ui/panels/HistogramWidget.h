#pragma once
/// \file HistogramWidget.h
/// A small bar chart painted with QPainter (the histogram of the cells' minimum angles).

#include <QStringList>
#include <QWidget>
#include <vector>

namespace harley::ui {

class HistogramWidget : public QWidget {
  Q_OBJECT
 public:
  explicit HistogramWidget(QWidget* parent = nullptr);
  /// One count per bin, with the bins' labels (shown below every other bar).
  void setBins(std::vector<std::size_t> counts, QStringList labels);
  const std::vector<std::size_t>& counts() const { return counts_; }
  QSize sizeHint() const override { return {260, 140}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<std::size_t> counts_;
  QStringList labels_;
};

}  // namespace harley::ui
