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
  measure_->addItem(tr("Maximum aspect ratio"), int(RefinementMeasure::AspectRatio));
  measure_->addItem(tr("Minimum angle (degrees)"), int(RefinementMeasure::MinAngle));
  target_ = new QDoubleSpinBox;
  target_->setObjectName("target");
  target_->setDecimals(3);
  target_->setRange(0.0, 1e6);
  target_->setValue(1.6);
  target_->setSpecialValueText(tr("none (cells only)"));
  maxCells_ = new QSpinBox;
  maxCells_->setObjectName("maxCells");
  maxCells_->setRange(0, 100'000'000);
  maxCells_->setValue(5000);
  maxCells_->setSingleStep(1000);
  maxCells_->setSpecialValueText(tr("no limit"));
  straight_ = new QCheckBox(tr("Keep new boundary points on straight segments"));
  straight_->setToolTip(tr("Otherwise they follow a monotone cubic spline through the curve's points"));
  form->addRow(tr("Swapping"), criterion_);
  form->addRow(tr("Refine by"), measure_);
  form->addRow(tr("Target"), target_);
  form->addRow(tr("Maximum cells"), maxCells_);
  layout->addLayout(form);
  layout->addWidget(straight_);
  auto* buttons = new QHBoxLayout;
  run_ = new QPushButton(tr("Refine"));
  run_->setObjectName("refine");
  cancel_ = new QPushButton(tr("Cancel"));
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
  connect(measure_, &QComboBox::currentIndexChanged, this, [this] {
    // Sensible defaults per measure: HARLEY's Case 3 target, or Ruppert's guaranteed angle.
    target_->setValue(measure_->currentData().toInt() == int(RefinementMeasure::MinAngle) ? 20.7 : 1.6);
  });
  connect(run_, &QPushButton::clicked, this, &RefinementPanel::runRequested);
  connect(cancel_, &QPushButton::clicked, this, &RefinementPanel::cancelRequested);
  setRunning(false);
}

RefinementOptions RefinementPanel::options() const {
  RefinementOptions o;
  o.measure = RefinementMeasure(measure_->currentData().toInt());
  o.target = target_->value();
  o.maxCells = static_cast<std::size_t>(maxCells_->value());
  o.straightBoundary = straight_->isChecked();
  o.criterion = SwapCriterion(criterion_->currentData().toInt());
  return o;
}

void RefinementPanel::setCriterion(SwapCriterion c) {
  criterion_->setCurrentIndex(c == SwapCriterion::MinMax ? 1 : 0);
}

void RefinementPanel::setMeasure(RefinementMeasure m, double target) {
  measure_->setCurrentIndex(m == RefinementMeasure::MinAngle ? 1 : 0);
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

void RefinementPanel::addPass(const RefinementPass& pass) {
  const int row = table_->rowCount();
  table_->insertRow(row);
  table_->setItem(row, 0, new QTableWidgetItem(QString::number(pass.points)));
  table_->setItem(row, 1, new QTableWidgetItem(QString::number(pass.cells)));
  table_->setItem(row, 2, new QTableWidgetItem(QString::number(pass.worst, 'g', 8)));
  table_->scrollToBottom();
  plot_->addPoint(double(pass.cells), pass.worst);
}

void RefinementPanel::clearPasses() {
  table_->setRowCount(0);
  plot_->clear();
  message_->clear();
}

int RefinementPanel::passCount() const { return table_->rowCount(); }

void RefinementPanel::setMessage(const QString& text) { message_->setText(text); }

}  // namespace harley::ui
