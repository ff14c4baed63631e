#include "panels/RefinementPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "panels/JobProgress.h"
#include "panels/PassPlot.h"

namespace harley::ui {

RefinementPanel::RefinementPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  criterion_ = new QComboBox;
  criterion_->addItem(tr("MaxMin (Delaunay)"), int(SwapCriterion::MaxMin));
  criterion_->addItem(tr("MinMax"), int(SwapCriterion::MinMax));
  criterion_->setToolTip(
      tr("The swapping after each inserted point; only MaxMin makes circumcentres truly justified"));
  measure_ = new QComboBox;
  measure_->setObjectName("measure");
  measure_->addItem(tr("Maximum aspect ratio"), int(ShapeMeasure::AspectRatio));
  measure_->addItem(tr("Minimum angle (degrees)"), int(ShapeMeasure::MinAngle));
  measure_->setToolTip(tr("The cell measure refinement drives towards the target"));
  target_ = new QDoubleSpinBox;
  target_->setObjectName("target");
  target_->setDecimals(3);
  target_->setRange(0.0, 1e6);
  target_->setValue(1.6);
  target_->setSpecialValueText(tr("none (cells only)"));
  target_->setToolTip(
      tr("Refine until every cell's measure meets this value (0: none, the cell limit "
         "alone)"));
  maxCells_ = new QSpinBox;
  maxCells_->setObjectName("maxCells");
  maxCells_->setRange(0, 100'000'000);
  maxCells_->setValue(5000);
  maxCells_->setSingleStep(1000);
  maxCells_->setSpecialValueText(tr("no limit"));
  maxCells_->setToolTip(tr("Stop before the mesh would have more cells than this (0: no limit)"));
  straight_ = new QCheckBox(tr("Keep all new boundary points on straight segments"));
  straight_->setObjectName("straightBoundary");
  straight_->setToolTip(tr("Overrides the per-curve choices below: every curve keeps its polygon"));
  cornerAngle_ = new QDoubleSpinBox;
  cornerAngle_->setObjectName("cornerAngle");
  cornerAngle_->setDecimals(1);
  cornerAngle_->setRange(0.0, 180.0);
  cornerAngle_->setSuffix(tr("°"));
  cornerAngle_->setValue(kDefaultCornerAngle);
  cornerAngle_->setToolTip(
      tr("A curve point where the boundary turns by more than this is a corner: new boundary points stay on "
         "the straight segments at corners and between them, and follow the curve's spline along smooth "
         "runs"));
  curves_ = new QTableWidget(0, 3);
  curves_->setObjectName("curveBoundaries");
  curves_->setHorizontalHeaderLabels({tr("Curve"), tr("Corners"), tr("New boundary points")});
  curves_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  curves_->verticalHeader()->hide();
  curves_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  curves_->setMinimumHeight(90);
  form->addRow(tr("Swapping"), criterion_);
  form->addRow(tr("Refine by"), measure_);
  form->addRow(tr("Target"), target_);
  form->addRow(tr("Maximum cells"), maxCells_);
  form->addRow(tr("Corner angle"), cornerAngle_);
  layout->addLayout(form);
  layout->addWidget(straight_);
  layout->addWidget(curves_);
  auto* buttons = new QHBoxLayout;
  run_ = new QPushButton(tr("Refine"));
  run_->setObjectName("refine");
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName("refineCancel");
  run_->setToolTip(tr("Refine the mesh in the background (the refine command)"));
  cancel_->setToolTip(tr("Stop the refinement; the mesh refined so far is kept (Esc)"));
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  layout->addLayout(buttons);
  table_ = new QTableWidget(0, 3);
  table_->setHorizontalHeaderLabels({tr("Points"), tr("Cells"), tr("Worst")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setMinimumHeight(110);
  layout->addWidget(table_);
  plot_ = new PassPlot;
  layout->addWidget(plot_);
  message_ = new QLabel;
  message_->setWordWrap(true);
  layout->addWidget(message_);
  progress_ = new JobProgress;
  layout->addWidget(progress_);
  connect(measure_, &QComboBox::currentIndexChanged, this, [this] {
    // Sensible defaults per measure: HARLEY's Case 3 target, or Ruppert's guaranteed angle.
    target_->setValue(measure_->currentData().toInt() == int(ShapeMeasure::MinAngle) ? 20.7 : 1.6);
  });
  connect(cornerAngle_, &QDoubleSpinBox::valueChanged, this, [this] { updateCorners(); });
  connect(straight_, &QCheckBox::toggled, curves_, &QWidget::setDisabled);
  connect(criterion_, &QComboBox::currentIndexChanged, this, &RefinementPanel::edited);
  connect(measure_, &QComboBox::currentIndexChanged, this, &RefinementPanel::edited);
  connect(target_, &QDoubleSpinBox::valueChanged, this, &RefinementPanel::edited);
  connect(maxCells_, &QSpinBox::valueChanged, this, &RefinementPanel::edited);
  connect(cornerAngle_, &QDoubleSpinBox::valueChanged, this, &RefinementPanel::edited);
  connect(straight_, &QCheckBox::toggled, this, &RefinementPanel::edited);
  connect(run_, &QPushButton::clicked, this, &RefinementPanel::runRequested);
  connect(cancel_, &QPushButton::clicked, this, &RefinementPanel::cancelRequested);
  setRunning(false);
}

RefineSettings RefinementPanel::settings() const {
  RefineSettings o;
  o.measure = ShapeMeasure(measure_->currentData().toInt());
  o.target = target_->value();
  o.maxCells = static_cast<std::size_t>(maxCells_->value());
  o.straightBoundary = straight_->isChecked();
  o.cornerAngle = cornerAngle_->value();
  for (int row = 0; row < curves_->rowCount(); ++row) {
    const auto* mode = qobject_cast<const QComboBox*>(curves_->cellWidget(row, 2));
    o.curveBoundary.push_back(mode ? CurveBoundary(mode->currentData().toInt()) : CurveBoundary::Auto);
  }
  o.criterion = SwapCriterion(criterion_->currentData().toInt());
  return o;
}

void RefinementPanel::showSettings(const RefineSettings& s) {
  showing_ = true;
  criterion_->setCurrentIndex(s.criterion == SwapCriterion::MinMax ? 1 : 0);
  measure_->setCurrentIndex(s.measure == ShapeMeasure::MinAngle ? 1 : 0);  // sets the measure's default
  target_->setValue(s.target);                                             // and then the target
  maxCells_->setValue(int(std::min<std::size_t>(s.maxCells, std::size_t(maxCells_->maximum()))));
  straight_->setChecked(s.straightBoundary);
  cornerAngle_->setValue(s.cornerAngle);
  for (std::size_t k = 0; k < s.curveBoundary.size(); ++k) setCurveBoundary(k, s.curveBoundary[k]);
  showing_ = false;
}

void RefinementPanel::edited() {
  if (!showing_) emit settingsEdited(settings());
}

void RefinementPanel::setCurves(const std::vector<std::vector<Point2>>& curves) {
  // Refinement adds points to a curve but keeps its first one: the same count and first points is the same
  // domain, refined or undone.
  bool sameDomain = curves.size() == curvePoints_.size();
  for (std::size_t k = 0; k < curves.size() && sameDomain; ++k)
    sameDomain =
        !curves[k].empty() && !curvePoints_[k].empty() && curves[k].front() == curvePoints_[k].front();
  curvePoints_ = curves;
  if (!sameDomain) {
    curves_->setRowCount(0);
    for (std::size_t k = 0; k < curves.size(); ++k) {
      const int row = curves_->rowCount();
      curves_->insertRow(row);
      const bool outer = k + 1 == curves.size();
      curves_->setItem(row, 0,
                       new QTableWidgetItem(outer ? tr("%1 (outer)").arg(k + 1) : QString::number(k + 1)));
      curves_->setItem(row, 1, new QTableWidgetItem);
      auto* mode = new QComboBox;
      mode->setObjectName(QString("curveBoundary%1").arg(k + 1));
      mode->addItem(tr("Spline on smooth runs"), int(CurveBoundary::Auto));
      mode->addItem(tr("Straight (keep the polygon)"), int(CurveBoundary::Straight));
      mode->addItem(tr("Spline throughout"), int(CurveBoundary::Smooth));
      mode->setToolTip(tr("Where refinement puts the points it adds on this curve"));
      connect(mode, &QComboBox::currentIndexChanged, this, &RefinementPanel::edited);
      curves_->setCellWidget(row, 2, mode);
    }
  }
  updateCorners();
  if (!sameDomain) edited();  // the new domain's curves, each on its default
}

void RefinementPanel::setCurveBoundary(std::size_t k, CurveBoundary mode) {
  if (k >= std::size_t(curves_->rowCount())) return;
  auto* combo = qobject_cast<QComboBox*>(curves_->cellWidget(int(k), 2));
  if (combo) combo->setCurrentIndex(combo->findData(int(mode)));
}

int RefinementPanel::curveCount() const { return curves_->rowCount(); }

int RefinementPanel::cornerCount(std::size_t k) const { return k < corners_.size() ? corners_[k] : -1; }

void RefinementPanel::setCornerAngle(double degrees) { cornerAngle_->setValue(degrees); }

void RefinementPanel::updateCorners() {
  corners_.assign(curvePoints_.size(), 0);
  for (std::size_t k = 0; k < curvePoints_.size(); ++k) {
    for (bool c : findCorners(curvePoints_[k], cornerAngle_->value())) corners_[k] += c;
    if (int(k) < curves_->rowCount()) curves_->item(int(k), 1)->setText(QString::number(corners_[k]));
  }
}

void RefinementPanel::setMeasure(ShapeMeasure m, double target) {
  measure_->setCurrentIndex(m == ShapeMeasure::MinAngle ? 1 : 0);
  target_->setValue(target);
}

void RefinementPanel::setMaxCells(std::size_t cells) { maxCells_->setValue(int(cells)); }

void RefinementPanel::setRunning(bool running) {
  running_ = running;
  run_->setEnabled(!running && runEnabled_);
  cancel_->setEnabled(running);
}

void RefinementPanel::setRunEnabled(bool enabled) {
  runEnabled_ = enabled;
  run_->setEnabled(!running_ && enabled);
}

void RefinementPanel::addPass(const RefinementPass& pass) { addPasses({pass}); }

void RefinementPanel::addPasses(const std::vector<RefinementPass>& passes) {
  for (const RefinementPass& pass : passes) {
    const int row = table_->rowCount();
    table_->insertRow(row);
    table_->setItem(row, 0, new QTableWidgetItem(QString::number(pass.points)));
    table_->setItem(row, 1, new QTableWidgetItem(QString::number(pass.cells)));
    table_->setItem(row, 2, new QTableWidgetItem(QString::number(pass.worst, 'g', 8)));
    plot_->addPoint(double(pass.cells), pass.worst);
  }
  table_->scrollToBottom();
}

void RefinementPanel::clearPasses() {
  table_->setRowCount(0);
  plot_->clear();
  message_->clear();
}

int RefinementPanel::passCount() const { return table_->rowCount(); }

void RefinementPanel::setMessage(const QString& text) { message_->setText(text); }

}  // namespace harley::ui
