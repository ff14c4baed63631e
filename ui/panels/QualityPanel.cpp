#include "panels/QualityPanel.h"

#include <QComboBox>
#include <QFormLayout>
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
  auto* form = new QFormLayout;
  colouring_ = new QComboBox;
  colouring_->setObjectName("colouring");
  colouring_->addItem(tr("Uniform"), -1);
  for (CellMeasure m :
       {CellMeasure::MinAngle, CellMeasure::MaxAngle, CellMeasure::AspectRatio, CellMeasure::Area})
    colouring_->addItem(QString::fromUtf8(cellMeasureName(m)), int(m));
  form->addRow(tr("Colour cells by"), colouring_);
  layout->addLayout(form);
  layout->addStretch();
  connect(colouring_, &QComboBox::currentIndexChanged, this, [this] {
    const int m = colouring_->currentData().toInt();
    emit colouringChanged(m < 0 ? std::nullopt : std::optional<CellMeasure>(CellMeasure(m)));
  });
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
