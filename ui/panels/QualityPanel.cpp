#include "panels/QualityPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

#include "model/BackgroundTask.h"
#include "model/Document.h"
#include "model/MeasureHistogram.h"
#include "panels/HistogramWidget.h"

namespace harley::ui {

namespace {

constexpr CellMeasure kMeasures[] = {CellMeasure::MinAngle, CellMeasure::MaxAngle, CellMeasure::AspectRatio,
                                     CellMeasure::Area};

double defaultThreshold(CellMeasure m) {
  switch (m) {
    case CellMeasure::MinAngle:
      return 30.0;
    case CellMeasure::MaxAngle:
      return 90.0;
    case CellMeasure::AspectRatio:
      return 2.0;
    case CellMeasure::Area:
      return 1.0;
  }
  return 1.0;
}

}  // namespace

QualityPanel::QualityPanel(Document* document, QWidget* parent)
    : QWidget(parent), document_(document), task_(new BackgroundTask(this)) {
  auto* layout = new QVBoxLayout(this);
  summary_ = new QLabel;
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  summary_->setObjectName("summary");
  layout->addWidget(summary_);
  measure_ = new QComboBox;
  measure_->setObjectName("histogramMeasure");
  for (CellMeasure m : kMeasures) measure_->addItem(QString::fromUtf8(cellMeasureName(m)), int(m));
  measure_->setToolTip(tr("The cell measure the histogram shows and the threshold below uses"));
  auto* measureRow = new QHBoxLayout;
  measureRow->addWidget(new QLabel(tr("Histogram of")));
  measureRow->addWidget(measure_, 1);
  layout->addLayout(measureRow);
  histogram_ = new HistogramWidget;
  histogram_->setToolTip(
      tr("How many cells have each value of the chosen measure (each bar's lower end below)"));
  layout->addWidget(histogram_);
  auto* thresholdRow = new QHBoxLayout;
  thresholdOn_ = new QCheckBox(tr("Show only cells below"));
  thresholdOn_->setObjectName("threshold");
  thresholdOn_->setToolTip(
      tr("Hide every cell whose chosen measure is at or above the value, to find the "
         "bad ones (e.g. minimum angles below 20 degrees)"));
  thresholdValue_ = new QLineEdit(QString::number(defaultThreshold(CellMeasure::MinAngle)));
  thresholdValue_->setObjectName("thresholdValue");
  thresholdValue_->setToolTip(
      tr("The value, in the measure's units (degrees for angles); any number, "
         "e.g. 1e-12 for areas"));
  thresholdRow->addWidget(thresholdOn_);
  thresholdRow->addWidget(thresholdValue_, 1);
  layout->addLayout(thresholdRow);
  layout->addStretch();
  const auto thresholdNow = [this] { emit thresholdChanged(threshold()); };
  connect(measure_, &QComboBox::currentIndexChanged, this, [this, thresholdNow] {
    {
      const QSignalBlocker block(thresholdValue_);
      thresholdValue_->setText(QString::number(defaultThreshold(measure())));
    }
    refreshHistogram();
    thresholdNow();
  });
  connect(thresholdOn_, &QCheckBox::toggled, this, thresholdNow);
  connect(thresholdValue_, &QLineEdit::editingFinished, this, thresholdNow);
  connect(document_, &Document::changed, this, &QualityPanel::refresh);
  // The worker reads the snapshot's mesh: it ends before an edit writes to it.
  connect(document_, &Document::aboutToEditInPlace, task_, &BackgroundTask::finish, Qt::DirectConnection);
  refresh();
}

bool QualityPanel::statisticsPending() const { return task_->isBusy(); }

void QualityPanel::waitForStatistics() { task_->waitForResult(); }

CellMeasure QualityPanel::measure() const { return CellMeasure(measure_->currentData().toInt()); }

void QualityPanel::setMeasure(CellMeasure measure) {
  measure_->setCurrentIndex(measure_->findData(int(measure)));
}

std::optional<CellThreshold> QualityPanel::threshold() const {
  bool ok = false;
  const double value = thresholdValue_->text().toDouble(&ok);
  if (!thresholdOn_->isChecked() || !ok) return std::nullopt;
  return CellThreshold{measure(), value};
}

void QualityPanel::setThreshold(bool on, double below) {
  {
    const QSignalBlocker a(thresholdOn_), b(thresholdValue_);
    thresholdOn_->setChecked(on);
    thresholdValue_->setText(QString::number(below, 'g', 12));
  }
  emit thresholdChanged(threshold());
}

void QualityPanel::refresh() {
  if (!document_->hasMesh()) {
    task_->finish();
    quality_ = {};
    summary_->setText(tr("No mesh yet: triangulate the input."));
    histogram_->setBins({}, {});
    return;
  }
  const std::shared_ptr<const Mesh> mesh = document_->mesh().mesh;
  const CellMeasure m = measure();
  if (mesh->cellCount() < backgroundCells_) {
    task_->finish();
    quality_ = meshQuality(*mesh);
    showSummary();
    const MeasureHistogram h = measureHistogram(m, cellMeasure(*mesh, m));
    histogram_->setBins(h.counts, h.labels);
    return;
  }
  summary_->setText(tr("Cells: %1\nComputing the statistics…").arg(mesh->cellCount()));
  histogram_->setBins({}, {});
  task_->run([this, mesh, m](const std::atomic<bool>& stop) -> std::function<void()> {
    MeshQuality quality = meshQuality(*mesh);
    if (stop) return {};
    MeasureHistogram h = measureHistogram(m, cellMeasure(*mesh, m));
    return [this, quality, h = std::move(h)] {
      quality_ = quality;
      showSummary();
      histogram_->setBins(h.counts, h.labels);
    };
  });
}

void QualityPanel::showSummary() {
  summary_->setText(tr("Cells: %1\nEdges: %2\nPoints: %3\nBoundary edges: %4\n"
                       "Minimum angle: %5°\nMaximum angle: %6°\nMaximum aspect ratio: %7")
                        .arg(quality_.cells)
                        .arg(quality_.edges)
                        .arg(quality_.points)
                        .arg(quality_.boundaryEdges)
                        .arg(quality_.minAngle, 0, 'f', 3)
                        .arg(quality_.maxAngle, 0, 'f', 3)
                        .arg(quality_.maxAspectRatio, 0, 'g', 6));
}

void QualityPanel::refreshHistogram() {
  if (!document_->hasMesh()) return;
  const std::shared_ptr<const Mesh> mesh = document_->mesh().mesh;
  const CellMeasure m = measure();
  if (mesh->cellCount() < backgroundCells_) {
    const MeasureHistogram h = measureHistogram(m, cellMeasure(*mesh, m));
    histogram_->setBins(h.counts, h.labels);
    return;
  }
  // The whole refresh: a newer request replaces a running one, whose summary would be lost.
  refresh();
}

}  // namespace harley::ui
