#pragma once
/// \file RefinementPanel.h
/// The manual's "Enter max AR and max cells" as controls: the measure (HARLEY's aspect ratio, or the
/// minimum angle), its target, the maximum number of cells, where new boundary points go (per curve: on
/// the spline along smooth runs, straight, or smooth throughout; and the corner angle), Run and Cancel; and
/// the run's passes as a table and a plot of the worst measure against the cell count. The controls show
/// the window's RefineSettings (model/OperationSettings.h): showSettings sets them, and every edit of one
/// (the domain's new curves too) emits settingsEdited with what they describe.

#include <QWidget>
#include <vector>

#include "model/OperationSettings.h"
#include "refine/Refinement.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace harley::ui {

class JobProgress;
class PassPlot;

class RefinementPanel : public QWidget {
  Q_OBJECT
 public:
  explicit RefinementPanel(QWidget* parent = nullptr);

  /// The settings the controls describe, and the controls set to show `s` (without settingsEdited).
  RefineSettings settings() const;
  void showSettings(const RefineSettings& s);
  /// The controls' own setters, as a user's edit (settingsEdited follows).
  void setMeasure(ShapeMeasure m, double target);
  void setMaxCells(std::size_t cells);
  /// The domain's curves (outer last), listed with their corners and a boundary choice each. The same
  /// domain again (as many curves, each starting at the same point: refined, or undone) keeps the user's
  /// choices; another starts afresh.
  void setCurves(const std::vector<std::vector<Point2>>& curves);
  /// The boundary choice of curve k (0-based).
  void setCurveBoundary(std::size_t k, CurveBoundary mode);
  int curveCount() const;
  /// The number of corners of curve k at the current corner angle, as listed.
  int cornerCount(std::size_t k) const;
  void setCornerAngle(double degrees);

  void setRunning(bool running);
  void setRunEnabled(bool enabled);
  /// The progress of this panel's refinements.
  JobProgress* progress() { return progress_; }
  /// Appends one pass to the table and the plot (called on the GUI thread).
  void addPass(const RefinementPass& pass);
  /// The same for several passes at once (one table update).
  void addPasses(const std::vector<RefinementPass>& passes);
  void clearPasses();
  int passCount() const;
  void setMessage(const QString& text);

 signals:
  void runRequested();
  void cancelRequested();
  /// A control was edited (or the curves' rows were made afresh): the settings they describe now.
  void settingsEdited(const harley::ui::RefineSettings& settings);

 private:
  void edited();

  QComboBox* criterion_;
  QComboBox* measure_;
  QDoubleSpinBox* target_;
  QSpinBox* maxCells_;
  QCheckBox* straight_;
  QDoubleSpinBox* cornerAngle_;
  QTableWidget* curves_;
  std::vector<std::vector<Point2>> curvePoints_;
  std::vector<int> corners_;  // per curve, at the current corner angle
  void updateCorners();
  QPushButton* run_;
  QPushButton* cancel_;
  QTableWidget* table_;
  PassPlot* plot_;
  QLabel* message_;
  JobProgress* progress_;
  bool running_ = false;
  bool runEnabled_ = false;
  bool showing_ = false;  ///< showSettings is setting the controls: no settingsEdited
};

}  // namespace harley::ui
