#pragma once
/// \file TriangulatePanel.h
/// The manual's triangulation choices as controls: MaxMin or MinMax, the insertion order, Run, and the
/// progress of its triangulation (JobProgress) with Cancel. The controls show the window's
/// TriangulateSettings (model/OperationSettings.h): showSettings sets them, and every edit of one emits
/// settingsEdited.

#include <QWidget>

#include "model/OperationSettings.h"

class QComboBox;
class QPushButton;
class QRadioButton;

namespace harley::ui {

class JobProgress;

class TriangulatePanel : public QWidget {
  Q_OBJECT
 public:
  explicit TriangulatePanel(QWidget* parent = nullptr);

  /// The settings the controls describe, and the controls set to show `s` (without settingsEdited).
  TriangulateSettings settings() const;
  void showSettings(const TriangulateSettings& s);

  /// Reflects a running job: Run disabled, Cancel enabled, progress shown.
  void setRunning(bool running);
  /// The progress of this panel's triangulations.
  JobProgress* progress() { return progress_; }
  void setRunEnabled(bool enabled);

 signals:
  void runRequested();
  void cancelRequested();
  /// A control was edited: the settings they describe now.
  void settingsEdited(const harley::ui::TriangulateSettings& settings);

 private:
  void edited();
  bool showing_ = false;
  QRadioButton* maxmin_;
  QRadioButton* minmax_;
  QComboBox* order_;
  QPushButton* run_;
  QPushButton* cancel_;
  JobProgress* progress_;
  bool running_ = false;
  bool runEnabled_ = false;
};

}  // namespace harley::ui
