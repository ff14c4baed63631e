#pragma once
/// \file PartitionPanel.h
/// Mesh partitioning (manual Case 5) as controls instead of the manual's two prompts: the dimension of
/// coloring (2^dim parts), the partitioning type (coordinate bisection, Cuthill-McKee, spectral, METIS), the
/// balance (cells or edges), cut refinement and each method's own choice (harley's --coordinate-axis,
/// --cm-split and --metis-scheme); Partition and Cancel with the run's progress. Then a row per
/// part (cells, interface vertices, neighbours and the message length to each) and the totals (cut,
/// imbalance, max degree, colours, communication cost sum(alpha + beta m) for the alpha and beta given),
/// the bisection whose Fiedler vector the view shows, and the view's partition overlays. The choices (the
/// request and the cost model) show the window's PartitionSettings (model/OperationSettings.h):
/// showSettings sets them, and every edit of one emits settingsEdited.

#include <QWidget>

#include "model/Fields.h"
#include "model/OperationSettings.h"
#include "model/PartitionState.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QVBoxLayout;

namespace harley::ui {

class JobProgress;

/// A partition in one line: "4 parts, cut 37 edges, largest part 120 cells (imbalance 1.0084), 5 exchanges
/// in 3 cycles" (the panel's message and the window's report).
QString partitionSummary(const PartitionState& state);

class PartitionPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PartitionPanel(QWidget* parent = nullptr);

  /// The settings the controls describe, and the controls set to show `s` (without settingsEdited).
  PartitionSettings settings() const;
  void showSettings(const PartitionSettings& s);
  /// The request the controls describe.
  PartitionRequest request() const;
  /// The cost model's alpha (per message) and beta (per shared vertex).
  double alpha() const;
  double beta() const;

  /// Whether there is a mesh to partition.
  void setAvailable(bool mesh);
  void setRunning(bool running);
  /// The progress of this panel's partitionings.
  JobProgress* progress() { return progress_; }
  void setMessage(const QString& text);
  QString message() const;

  /// Shows a partition's table, totals, bisections and summary (null: none, and no message; the same state
  /// again changes nothing), so the panel always describes the document's parts, after an undo too.
  void showPartition(std::shared_ptr<const PartitionState> state);
  /// The bisection chosen for the Fiedler view (-1 when there is none with a Fiedler vector).
  int fiedlerBisection() const;
  void setFiedlerBisection(int node);
  bool boundariesOn() const;
  bool communicationOn() const;
  /// The part whose row is selected (-1: none); selecting one (a click on its row, or selectPart) emits
  /// partSelected.
  int selectedPart() const;
  void selectPart(int part);

 signals:
  void runRequested();
  void cancelRequested();
  void fiedlerBisectionChanged(int node);
  void boundariesToggled(bool on);
  void communicationToggled(bool on);
  /// A part's row was selected (-1: the selection was cleared, or the parts are gone).
  void partSelected(int part);
  /// "Colour by part" or "Show Fiedler vector" was pressed.
  void colourRequested(const harley::ui::ColourBy& choice);
  /// A choice was edited: the settings the controls describe now.
  void settingsEdited(const harley::ui::PartitionSettings& settings);

 private:
  // The constructor's steps, top to bottom.
  void addRequestForm(QVBoxLayout* layout);
  void addRunControls(QVBoxLayout* layout);
  void addPartTable(QVBoxLayout* layout);
  void addTotals(QVBoxLayout* layout);
  void addCostWeights(QVBoxLayout* layout);
  void addViewControls(QVBoxLayout* layout);
  void connectControls();
  void edited();
  bool showing_ = false;
  void updateButtons();
  void updateMethodChoices();
  void updateCost();

  QSpinBox* dimension_;
  QComboBox* method_;
  QComboBox* balance_;
  QCheckBox* refineCut_;
  QComboBox* axis_;
  QComboBox* cmSplit_;
  QComboBox* metisScheme_;
  QComboBox* spectralSolver_;
  QPushButton* run_;
  QPushButton* cancel_;
  JobProgress* progress_;
  QTableWidget* table_;
  QLabel *cut_, *imbalance_, *maxDegree_, *colours_, *cost_;
  QDoubleSpinBox *alpha_, *beta_;
  QComboBox* bisection_;
  QCheckBox *boundaries_, *communication_;
  QPushButton *showParts_, *showFiedler_;
  QLabel* message_;
  std::shared_ptr<const PartitionState> state_;
  bool running_ = false;
  bool available_ = false;
};

}  // namespace harley::ui
