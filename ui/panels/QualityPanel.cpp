#include "panels/QualityPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>
#include <memory>

#include "model/BackgroundTask.h"
#include "model/Document.h"
#include "model/MeasureHistogram.h"
#include "model/QualityReport.h"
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

// The report and the worst cells' corners (for the view's outlines), computed where the caller runs.
struct Computed {
  QualityReport report;
  std::vector<std::array<Point2, 3>> corners;
};

Computed compute(const Mesh& mesh, CellMeasure m, double threshold) {
  Computed c{qualityReport(mesh, m, threshold, QualityPanel::kWorstCells), {}};
  for (const WorstCell& w : c.report.worst) {
    const Triangle& T = mesh.triangle(w.slot);
    c.corners.push_back({mesh.point(T.v[0]), mesh.point(T.v[1]), mesh.point(T.v[2])});
  }
  return c;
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
  below_ = new QLabel;
  below_->setObjectName("belowCount");
  below_->setToolTip(tr("How many cells have the chosen measure below the value above (shown or not)"));
  layout->addWidget(below_);
  worstList_ = new QListWidget;
  worstList_->setObjectName("worstCells");
  worstList_->setMaximumHeight(150);
  worstList_->setToolTip(
      tr("The worst cells of the chosen measure, worst first (numbers as in the exported "
         "grid); click one to centre the view on it"));
  layout->addWidget(new QLabel(tr("Worst cells:")));
  layout->addWidget(worstList_);
  auto* worstRow = new QHBoxLayout;
  auto* goToWorst = new QPushButton(tr("Go to worst cell"));
  goToWorst->setObjectName("goToWorst");
  goToWorst->setToolTip(tr("Centre the view on the worst cell and outline it (the go-to-worst command)"));
  markWorstBox_ = new QCheckBox(tr("Outline in view"));
  markWorstBox_->setObjectName("markWorst");
  markWorstBox_->setToolTip(tr("Outline the listed worst cells in the view (the mark-worst command)"));
  worstRow->addWidget(goToWorst);
  worstRow->addWidget(markWorstBox_);
  layout->addLayout(worstRow);
  auto* exportCsv = new QPushButton(tr("Export report (CSV)…"));
  exportCsv->setObjectName("exportQuality");
  exportCsv->setToolTip(
      tr("Write the counts below the value, the histogram and the worst cells as a CSV "
         "file (the export-quality command)"));
  layout->addWidget(exportCsv);
  layout->addStretch();
  connect(goToWorst, &QPushButton::clicked, this, &QualityPanel::goToWorstRequested);
  connect(markWorstBox_, &QCheckBox::clicked, this, &QualityPanel::markWorstRequested);
  connect(exportCsv, &QPushButton::clicked, this, &QualityPanel::exportRequested);
  connect(worstList_, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
    emit goToCellRequested(std::size_t(item->data(Qt::UserRole).toULongLong()));
  });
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
  // The count below the value follows the value.
  connect(thresholdValue_, &QLineEdit::editingFinished, this, &QualityPanel::refreshHistogram);
  connect(document_, &Document::changed, this, &QualityPanel::refresh);
  // The worker reads the document's mesh: it ends before anything writes to it, and starts again when
  // the write does not come (a refused edit), or the panel would say it is computing for ever.
  task_->readsInPlace(*document_, [this] { refresh(); });
  refresh();
}

bool QualityPanel::statisticsPending() const { return task_->isBusy(); }

void QualityPanel::waitForStatistics() { task_->waitForResult(); }

CellMeasure QualityPanel::measure() const { return CellMeasure(measure_->currentData().toInt()); }

void QualityPanel::setMeasure(CellMeasure measure) {
  measure_->setCurrentIndex(measure_->findData(int(measure)));
}

double QualityPanel::thresholdValue() const {
  bool ok = false;
  const double value = thresholdValue_->text().toDouble(&ok);
  return ok ? value : defaultThreshold(measure());
}

QualityChoice QualityPanel::choice() const {
  return {measure(), thresholdValue(), thresholdOn_->isChecked()};
}

void QualityPanel::setMarkWorst(bool on) {
  markWorst_ = on;
  markWorstBox_->setChecked(on);
  emitMarks();
}

void QualityPanel::emitMarks() {
  emit markedCellsChanged(markWorst_ ? worstCorners_ : std::vector<std::array<Point2, 3>>{});
}

void QualityPanel::showReport(QualityReport report, std::vector<std::array<Point2, 3>> corners) {
  report_ = std::move(report);
  worstCorners_ = std::move(corners);
  histogram_->setHistogram(report_.histogram, QString::fromUtf8(cellMeasureName(report_.measure)));
  const double percent = report_.cells ? 100.0 * double(report_.below) / double(report_.cells) : 0.0;
  below_->setText(tr("%1 cells (%2%) below %3")
                      .arg(report_.below)
                      .arg(percent, 0, 'g', 3)
                      .arg(report_.threshold, 0, 'g', 6));
  worstList_->clear();
  for (const WorstCell& w : report_.worst) {
    auto* item = new QListWidgetItem(tr("cell %1: %2").arg(w.cell).arg(w.value, 0, 'g', 6));
    item->setData(Qt::UserRole, qulonglong(w.cell));
    worstList_->addItem(item);
  }
  emitMarks();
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
  refreshHistogram();
  emit thresholdChanged(threshold());
}

void QualityPanel::refresh() {
  if (!document_->hasMesh()) {
    task_->finish();
    quality_ = {};
    summary_->setText(tr("No mesh yet: triangulate the input."));
    showReport({}, {});
    histogram_->setBins({}, {});
    below_->clear();
    return;
  }
  // Read in place, also by the worker: it ends before the document changes (aboutToChange).
  const Mesh* mesh = &document_->domain().mesh;
  const CellMeasure m = measure();
  const double below = thresholdValue();
  if (mesh->cellCount() < backgroundCells_) {
    task_->finish();
    quality_ = meshQuality(*mesh);
    showSummary();
    Computed c = compute(*mesh, m, below);
    showReport(std::move(c.report), std::move(c.corners));
    return;
  }
  summary_->setText(tr("Cells: %1\nComputing the statistics…").arg(mesh->cellCount()));
  histogram_->setBins({}, {});
  task_->run([this, mesh, m, below](const std::atomic<bool>& stop) -> std::function<void()> {
    MeshQuality quality = meshQuality(*mesh);
    if (stop) return {};
    auto c = std::make_shared<Computed>(compute(*mesh, m, below));
    return [this, quality, c] {
      quality_ = quality;
      showSummary();
      showReport(std::move(c->report), std::move(c->corners));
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
  const Mesh* mesh = &document_->domain().mesh;
  if (mesh->cellCount() < backgroundCells_) {
    Computed c = compute(*mesh, measure(), thresholdValue());
    showReport(std::move(c.report), std::move(c.corners));
    return;
  }
  // The whole refresh: a newer request replaces a running one, whose summary would be lost.
  refresh();
}

}  // namespace harley::ui
