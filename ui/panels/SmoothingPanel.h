#pragma once
/// \file SmoothingPanel.h
/// The manual's "Poor Man's" Laplacian smoothing: a coefficient in [0,1] and a number of iterations. The
/// controls show the window's SmoothSettings (model/OperationSettings.h): showSettings sets them, and every
/// edit of one emits settingsEdited.

#include <QWidget>

#include "model/OperationSettings.h"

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
  /// The settings the controls describe, and the controls set to show `s` (without settingsEdited).
  SmoothSettings settings() const;
  void showSettings(const SmoothSettings& s);
  /// Sets the controls as a user's edit (settingsEdited follows).
  void setValues(double coefficient, int iterations);
  void setRunEnabled(bool enabled);
  /// The progress of this panel's smoothing runs.
  JobProgress* progress() { return progress_; }

 signals:
  void runRequested();
  /// A control was edited: the settings they describe now.
  void settingsEdited(const harley::ui::SmoothSettings& settings);

 private:
  void edited();
  bool showing_ = false;
  QDoubleSpinBox* coefficient_;
  QSpinBox* iterations_;
  QPushButton* run_;
  JobProgress* progress_;
};

}  // namespace harley::ui
