#pragma once
/// \file AdaptPanel.h
/// Solution-adaptive refinement (manual Case 4) as controls instead of the manual's prompts: the refinement
/// measure (the ten of the usage block), the divided difference's power, the maximum error and the maximum
/// number of cells, MaxMin or MinMax swapping, optional smoothing after each cycle; Adapt, Adapt again (the
/// next cycle on the result, the cell limit grown by the last cycle's factor) and Cancel; the run's progress,
/// its passes as a table and the worst measure against the cell count. The controls show the window's
/// AdaptSettings (model/OperationSettings.h): showSettings sets them, and every edit of one emits
/// settingsEdited with what they describe.

#include <QWidget>
#include <memory>
#include <vector>

#include "mesh/Mesh.h"
#include "model/OperationSettings.h"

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

class AdaptPanel : public QWidget {
  Q_OBJECT
 public:
  explicit AdaptPanel(QWidget* parent = nullptr);

  /// The settings the controls describe, and the controls set to show `s` (without settingsEdited).
  AdaptSettings settings() const;
  void showSettings(const AdaptSettings& s);
  /// The measure and its power as chosen (gamma is the solution's, set by the caller).
  SolutionMeasureChoice measure() const;

  /// The controls' own setters, as a user's edit (settingsEdited follows).
  void setMeasure(int ival);
  void setPower(double power);
  void setMaxError(double maxError);
  void setMaxCells(std::size_t cells);
  std::size_t maxCells() const;
  void setCriterion(SwapCriterion c);
  void setSmoothing(bool on, double coefficient, int iterations);

  /// Whether the document has a solution to adapt to, and whether its mesh is an adaptation's result.
  void setAvailable(bool solution, bool adaptedResult);
  void setRunning(bool running);
  /// The progress of this panel's adaptation cycles.
  JobProgress* progress() { return progress_; }
  /// Appends one pass to the table and the plot (called on the GUI thread).
  void addPass(const RefinementPass& pass);
  /// The same for several passes at once (one table update).
  void addPasses(const std::vector<RefinementPass>& passes);
  void clearPasses();
  int passCount() const;
  void setMessage(const QString& text);
  QString message() const;
  /// The passes and the message describe the cycle whose result is known by `result` (call before it is
  /// committed): a token of that result alone, its solution state (each cycle makes a new one, and undo and
  /// redo bring back the very one).
  void keepFor(const std::shared_ptr<const void>& result);
  /// The document's state is `current` now: the passes and the message are shown while it is the cycle's
  /// result, and hidden otherwise (after an undo or another file), to come back with it (a redo).
  void showFor(const void* current);

 signals:
  void runRequested();
  void againRequested();
  void cancelRequested();
  /// A control was edited: the settings they describe now.
  void settingsEdited(const harley::ui::AdaptSettings& settings);

 private:
  void updateRunButtons();
  void edited();

  QComboBox* measure_;
  QDoubleSpinBox* power_;
  QDoubleSpinBox* maxError_;
  QSpinBox* maxCells_;
  QComboBox* criterion_;
  QCheckBox* smooth_;
  QDoubleSpinBox* smoothCoefficient_;
  QSpinBox* smoothIterations_;
  QPushButton* run_;
  QPushButton* again_;
  QPushButton* cancel_;
  JobProgress* progress_;
  QTableWidget* table_;
  // The last cycle's passes and message, and the mesh it made (nothing while it runs or after a failure).
  std::vector<RefinementPass> passes_;
  QString cycleMessage_;
  std::weak_ptr<const void> result_;
  PassPlot* plot_;
  QLabel* message_;
  bool running_ = false;
  bool available_ = false;
  bool adaptedResult_ = false;
  bool showing_ = false;  ///< showSettings is setting the controls: no settingsEdited
};

}  // namespace harley::ui
