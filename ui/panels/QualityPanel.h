#pragma once
/// \file QualityPanel.h
/// The current mesh's counts and shape quality: cells, edges, points, boundary edges, extreme angles, the
/// largest aspect ratio; a histogram of the measure chosen in the panel; and the quality threshold: show
/// only the cells whose chosen measure is below a value. (What colours the view is the Display panel's.)
/// A large mesh's statistics are computed off the GUI thread (model/BackgroundTask.h): the panel says so
/// until they arrive, and the window stays responsive.

#include <QWidget>
#include <optional>

#include "quality/CellQuality.h"
#include "render/DisplayOptions.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;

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
  /// Meshes of at least this many cells have their statistics computed off the GUI thread.
  static constexpr std::size_t kBackgroundCells = 50000;
  void setBackgroundCells(std::size_t cells) { backgroundCells_ = cells; }
  /// True while statistics are being computed off the GUI thread (quality() is then the previous mesh's).
  bool statisticsPending() const;
  /// Blocks, handling events, until the statistics shown are the document's (for tests and batch mode).
  void waitForStatistics();

 signals:
  void thresholdChanged(const std::optional<harley::ui::CellThreshold>& threshold);

 private:
  void refresh();
  void refreshHistogram();
  void showSummary();
  Document* document_;
  BackgroundTask* task_;
  std::size_t backgroundCells_ = kBackgroundCells;
  MeshQuality quality_;
  QLabel* summary_;
  QComboBox* measure_;
  HistogramWidget* histogram_;
  QCheckBox* thresholdOn_;
  QLineEdit* thresholdValue_;
};

}  // namespace harley::ui
