#include "panels/QualityPanel.h"

#include <QLabel>
#include <QVBoxLayout>

#include "model/Document.h"
#include "panels/HistogramWidget.h"

namespace harley::ui {

QualityPanel::QualityPanel(Document* document, QWidget* parent) : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);
  summary_ = new QLabel;
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  summary_->setObjectName("summary");
  layout->addWidget(summary_);
  layout->addWidget(new QLabel(tr("Minimum angles (degrees)")));
  histogram_ = new HistogramWidget;
  layout->addWidget(histogram_);
  layout->addStretch();
  connect(document_, &Document::changed, this, &QualityPanel::refresh);
  refresh();
}

void QualityPanel::refresh() {
  if (!document_->hasMesh()) {
    quality_ = {};
    summary_->setText(tr("No mesh yet: triangulate the input."));
    histogram_->setBins({}, {});
    return;
  }
  quality_ = meshQuality(*document_->mesh().mesh);
  summary_->setText(tr("Cells: %1\nEdges: %2\nPoints: %3\nBoundary edges: %4\n"
                       "Minimum angle: %5°\nMaximum angle: %6°\nMaximum aspect ratio: %7")
                        .arg(quality_.cells)
                        .arg(quality_.edges)
                        .arg(quality_.points)
                        .arg(quality_.boundaryEdges)
                        .arg(quality_.minAngle, 0, 'f', 3)
                        .arg(quality_.maxAngle, 0, 'f', 3)
                        .arg(quality_.maxAspectRatio, 0, 'g', 6));
  QStringList labels;
  for (int k = 0; k < int(quality_.minAngleHistogram.size()); ++k) labels << QString::number(6 * k);
  histogram_->setBins({quality_.minAngleHistogram.begin(), quality_.minAngleHistogram.end()}, labels);
}

}  // namespace harley::ui
