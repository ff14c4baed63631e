#pragma once
/// \file QualityPanel.h
/// The current mesh's counts and shape quality: cells, edges, points, boundary edges, extreme angles, the
/// largest aspect ratio and a histogram of minimum angles. (What colours the view is the Display panel's.)

#include <QWidget>

#include "quality/CellQuality.h"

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

 private:
  void refresh();
  Document* document_;
  MeshQuality quality_;
  QLabel* summary_;
  HistogramWidget* histogram_;
};

}  // namespace harley::ui
