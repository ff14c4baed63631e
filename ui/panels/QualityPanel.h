#pragma once
/// \file QualityPanel.h
/// The current mesh's counts and shape quality: cells, edges, points, boundary edges, extreme angles, the
/// largest aspect ratio; a histogram of the measure chosen in the panel; and the quality threshold: show
/// only the cells whose chosen measure is below a value; the report on that measure (model/QualityReport.h):
/// the cells below the value, the worst cells listed (a click goes to one), "Go to worst cell", outlining
/// the worst in the view, and its CSV export. The buttons ask the window to run their commands
/// (go-to-cell, go-to-worst, mark-worst, export-quality). (What colours the view is the Display panel's.)
/// A large mesh's statistics are computed off the GUI thread (model/BackgroundTask.h): the panel says so
/// until they arrive, and the window stays responsive.

#include <QWidget>
#include <optional>

#include "model/DisplaySettings.h"
#include "model/QualityReport.h"
#include "quality/CellQuality.h"
#include "render/DisplayOptions.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;

namespace harley::ui {

class BackgroundTask;
class Document;
class HistogramWidget;

class QualityPanel : public QWidget {
  Q_OBJECT
 public:
  explicit QualityPanel(Document* document, QWidget* parent = nullptr);
  /// The summary shown (for tests; empty counts without a mesh).
  const MeshQuality& quality() const { return quality_; }
  /// The measure the histogram and the threshold use.
  CellMeasure measure() const;
  void setMeasure(CellMeasure measure);
  /// The threshold asked for (nullopt when off or its value is not a number).
  std::optional<CellThreshold> threshold() const;
  void setThreshold(bool on, double below);
  const HistogramWidget* histogram() const { return histogram_; }
  /// The threshold's value whether it is on or not (its measure's default when not a number).
  double thresholdValue() const;
  /// The measure, the threshold's value and whether it is on, as the display settings keep them (the
  /// quality commands read them there: ui/DisplayBinding.h).
  QualityChoice choice() const;
  /// The report shown (empty without a mesh, the previous mesh's while statistics are pending).
  const QualityReport& report() const { return report_; }
  /// How many worst cells the report lists.
  static constexpr std::size_t kWorstCells = 10;
  /// Whether the worst cells are outlined in the view (mark-worst).
  void setMarkWorst(bool on);
  bool markWorst() const { return markWorst_; }
  /// Meshes of at least this many cells have their statistics computed off the GUI thread.
  static constexpr std::size_t kBackgroundCells = 50000;
  void setBackgroundCells(std::size_t cells) { backgroundCells_ = cells; }
  /// True while statistics are being computed off the GUI thread (quality() is then the previous mesh's).
  bool statisticsPending() const;
  /// Blocks, handling events, until the statistics shown are the document's (for tests and batch mode).
  void waitForStatistics();

 signals:
  void thresholdChanged(const std::optional<harley::ui::CellThreshold>& threshold);
  /// The worst cells to outline in the view (empty: none), on every new report and mark-worst change.
  void markedCellsChanged(const std::vector<std::array<harley::Point2, 3>>& cells);
  /// The user asks for a command: go to cell `cell` (1-based), to the worst, outline the worst or not,
  /// export the report.
  void goToCellRequested(std::size_t cell);
  void goToWorstRequested();
  void markWorstRequested(bool on);
  void exportRequested();

 private:
  void refresh();
  void refreshHistogram();
  void showSummary();
  void showReport(QualityReport report, std::vector<std::array<Point2, 3>> worstCorners);
  void emitMarks();
  Document* document_;
  BackgroundTask* task_;
  std::size_t backgroundCells_ = kBackgroundCells;
  MeshQuality quality_;
  QLabel* summary_;
  QComboBox* measure_;
  HistogramWidget* histogram_;
  QCheckBox* thresholdOn_;
  QLineEdit* thresholdValue_;
  QualityReport report_;
  std::vector<std::array<Point2, 3>> worstCorners_;
  bool markWorst_ = false;
  QLabel* below_;
  QListWidget* worstList_;
  QCheckBox* markWorstBox_;
};

}  // namespace harley::ui
