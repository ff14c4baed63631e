#pragma once
/// \file QualityPanel.h
/// The current mesh's counts and shape quality: cells, edges, points, boundary edges, extreme angles, the
/// largest aspect ratio; a histogram of the measure chosen in the panel; and the quality threshold: show
/// only the cells whose chosen measure is below a value. (What colours the view is the Display panel's.)

#include <QWidget>
#include <optional>

#include "quality/CellQuality.h"
#include "render/DisplayOptions.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;

namespace harley::ui {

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

 signals:
  void thresholdChanged(const std::optional<harley::ui::CellThreshold>& threshold);

 private:
  void refresh();
  void refreshHistogram();
  Document* document_;
  MeshQuality quality_;
  QLabel* summary_;
  QComboBox* measure_;
  HistogramWidget* histogram_;
  QCheckBox* thresholdOn_;
  QLineEdit* thresholdValue_;
};

}  // namespace harley::ui
