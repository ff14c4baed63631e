#pragma once
/// \file TriangulatePanel.h
/// The manual's triangulation choices as controls: MaxMin or MinMax, the insertion order, Run, and the
/// progress of its triangulation (JobProgress) with Cancel.

#include <QWidget>

#include "triangulate/Triangulation.h"

class QComboBox;
class QPushButton;
class QRadioButton;

namespace harley::ui {

class JobProgress;

class TriangulatePanel : public QWidget {
  Q_OBJECT
 public:
  explicit TriangulatePanel(QWidget* parent = nullptr);

  SwapCriterion criterion() const;
  void setCriterion(SwapCriterion c);
  InsertionOrder order() const;
  void setOrder(InsertionOrder o);

  /// Reflects a running job: Run disabled, Cancel enabled, progress shown.
  void setRunning(bool running);
  /// The progress of this panel's triangulations.
  JobProgress* progress() { return progress_; }
  void setRunEnabled(bool enabled);

 signals:
  void runRequested();
  void cancelRequested();

 private:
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
