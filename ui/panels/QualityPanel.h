#pragma once
/// \file QualityPanel.h
/// The current mesh's counts and shape quality: cells, edges, points, boundary edges, extreme angles, the
/// largest aspect ratio, a histogram of minimum angles, and the choice of measure colouring the view.

#include <QWidget>
#include <optional>

#include "quality/CellQuality.h"

class QComboBox;
class QLabel;

namespace harley::ui {

class Document;
class HistogramWidget;

class QualityPanel : public QWidget {
  Q_OBJECT
 public:
  explicit QualityPanel(Document* document, QWidget* parent = nullptr);
  /// The summary shown (for tests; empty counts without a mesh).
  const MeshQuality& quality() const { return quality_; }

 signals:
  void colouringChanged(std::optional<harley::CellMeasure> measure);

 private:
  void refresh();
  Document* document_;
  MeshQuality quality_;
  QLabel* summary_;
  HistogramWidget* histogram_;
  QComboBox* colouring_;
};

}  // namespace harley::ui
