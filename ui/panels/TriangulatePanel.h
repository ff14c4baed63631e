#pragma once
/// \file TriangulatePanel.h
/// The manual's triangulation choices as controls: MaxMin or MinMax, the insertion order, Run, and the
/// running job's progress with Cancel.

#include <QWidget>

#include "triangulate/Triangulation.h"

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QRadioButton;

namespace harley::ui {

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
  void setProgress(const QString& stage, qulonglong done, qulonglong total);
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
  QProgressBar* progress_;
  QLabel* stage_;
  bool running_ = false;
  bool runEnabled_ = false;
};

}  // namespace harley::ui
