#pragma once
/// \file SmoothingPanel.h
/// The manual's "Poor Man's" Laplacian smoothing: a coefficient in [0,1] and a number of iterations.

#include <QWidget>

class QDoubleSpinBox;
class QPushButton;
class QSpinBox;

namespace harley::ui {

class JobProgress;

class SmoothingPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SmoothingPanel(QWidget* parent = nullptr);
  double coefficient() const;
  int iterations() const;
  void setValues(double coefficient, int iterations);
  void setRunEnabled(bool enabled);
  /// The progress of this panel's smoothing runs.
  JobProgress* progress() { return progress_; }

 signals:
  void runRequested();

 private:
  QDoubleSpinBox* coefficient_;
  QSpinBox* iterations_;
  QPushButton* run_;
  JobProgress* progress_;
};

}  // namespace harley::ui
