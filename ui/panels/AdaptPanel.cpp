#include "panels/AdaptPanel.h"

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

#include "panels/JobProgress.h"
#include "panels/PassPlot.h"

namespace harley::ui {

AdaptPanel::AdaptPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  measure_ = new QComboBox;
  measure_->setObjectName("adaptMeasure");
  for (int ival = 1; ival <= 10; ++ival)
    measure_->addItem(
        QStringLiteral("%1: %2").arg(ival).arg(QString::fromStdString(solutionMeasureTitle(ival))), ival);
  measure_->setCurrentIndex(5);  // 6, density divided difference: the manual's default
  measure_->setToolTip(
      tr("Sobolev: |grad f|^2 x area of the cell. Divided difference: the largest |f_i - f_j| "
         "over the cell's edges x length^power, length = sqrt(area)"));
  power_ = new QDoubleSpinBox;
  power_->setObjectName("power");
  power_->setRange(0.0, 1.0);
  power_->setDecimals(3);
  power_->setSingleStep(0.05);
  power_->setValue(0.0);
  power_->setToolTip(tr("The divided difference's length exponent (the manual's \"Enter power[0,1]\")"));
  maxError_ = new QDoubleSpinBox;
  maxError_->setObjectName("maxError");
  maxError_->setDecimals(8);
  maxError_->setRange(0.0, 1e12);
  maxError_->setValue(0.0);
  maxError_->setSpecialValueText(tr("none (cells only)"));
  maxError_->setToolTip(
      tr("Refine until no cell's measure exceeds this (the manual's maximum error; 0: "
         "none, the cell limit alone)"));
  maxCells_ = new QSpinBox;
  maxCells_->setObjectName("adaptMaxCells");
  maxCells_->setRange(0, 100'000'000);
  maxCells_->setSingleStep(1000);
  maxCells_->setValue(10'000);
  maxCells_->setSpecialValueText(tr("no limit"));
  maxCells_->setToolTip(tr("Stop the cycle before the mesh would have more cells than this (0: no limit)"));
  criterion_ = new QComboBox;
  criterion_->addItem(tr("MaxMin (Delaunay)"), int(SwapCriterion::MaxMin));
  criterion_->addItem(tr("MinMax"), int(SwapCriterion::MinMax));
  criterion_->setToolTip(tr("The swapping after each inserted point"));
  smooth_ = new QCheckBox(tr("Smooth after each cycle"));
  smooth_->setObjectName("adaptSmooth");
  smoothCoefficient_ = new QDoubleSpinBox;
  smoothCoefficient_->setRange(0.0, 1.0);
  smoothCoefficient_->setSingleStep(0.1);
  smoothCoefficient_->setValue(0.9);
  smoothIterations_ = new QSpinBox;
  smoothIterations_->setRange(1, 1000);
  smoothIterations_->setValue(3);
  smooth_->setToolTip(tr("Smooth the adapted mesh after each cycle, with the coefficient and sweeps beside"));
  smoothCoefficient_->setToolTip(tr("The smoothing coefficient after each cycle [0, 1]"));
  smoothIterations_->setToolTip(tr("The smoothing sweeps after each cycle"));
  form->addRow(tr("Measure"), measure_);
  form->addRow(tr("Power"), power_);
  form->addRow(tr("Maximum error"), maxError_);
  form->addRow(tr("Maximum cells"), maxCells_);
  form->addRow(tr("Swapping"), criterion_);
  layout->addLayout(form);
  auto* smoothRow = new QHBoxLayout;
  smoothRow->addWidget(smooth_);
  smoothRow->addWidget(smoothCoefficient_);
  smoothRow->addWidget(smoothIterations_);
  layout->addLayout(smoothRow);
  auto* buttons = new QHBoxLayout;
  run_ = new QPushButton(tr("Adapt"));
  run_->setObjectName("adapt");
  run_->setToolTip(
      tr("Refine the current mesh where the measure is large; the solution is interpolated onto "
         "the new points from the current mesh"));
  again_ = new QPushButton(tr("Adapt again"));
  again_->setObjectName("adaptAgain");
  again_->setToolTip(tr("The next cycle on the result, its cell limit grown by the last cycle's factor"));
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName("adaptCancel");
  cancel_->setToolTip(tr("Stop the cycle; the document stays as it was (Esc)"));
  buttons->addWidget(run_);
  buttons->addWidget(again_);
  buttons->addWidget(cancel_);
  layout->addLayout(buttons);
  progress_ = new JobProgress;
  layout->addWidget(progress_);
  table_ = new QTableWidget(0, 3);
  table_->setHorizontalHeaderLabels({tr("Points"), tr("Cells"), tr("Worst measure")});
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

  // The power is the divided differences' only.
  connect(measure_, &QComboBox::currentIndexChanged, this,
          [this] { power_->setEnabled(!measure().sobolev()); });
  connect(measure_, &QComboBox::currentIndexChanged, this, &AdaptPanel::edited);
  connect(power_, &QDoubleSpinBox::valueChanged, this, &AdaptPanel::edited);
  connect(maxError_, &QDoubleSpinBox::valueChanged, this, &AdaptPanel::edited);
  connect(maxCells_, &QSpinBox::valueChanged, this, &AdaptPanel::edited);
  connect(criterion_, &QComboBox::currentIndexChanged, this, &AdaptPanel::edited);
  connect(smooth_, &QCheckBox::toggled, this, &AdaptPanel::edited);
  connect(smoothCoefficient_, &QDoubleSpinBox::valueChanged, this, &AdaptPanel::edited);
  connect(smoothIterations_, &QSpinBox::valueChanged, this, &AdaptPanel::edited);
  connect(run_, &QPushButton::clicked, this, &AdaptPanel::runRequested);
  connect(again_, &QPushButton::clicked, this, &AdaptPanel::againRequested);
  connect(cancel_, &QPushButton::clicked, this, &AdaptPanel::cancelRequested);
  power_->setEnabled(!measure().sobolev());
  setRunning(false);
}

SolutionMeasureChoice AdaptPanel::measure() const {
  SolutionMeasureChoice m;
  m.ival = measure_->currentData().toInt();
  m.power = power_->value();
  return m;
}

AdaptSettings AdaptPanel::settings() const {
  AdaptSettings s;
  s.measure = measure_->currentData().toInt();
  s.power = power_->value();
  s.maxError = maxError_->value();
  s.maxCells = static_cast<std::size_t>(maxCells_->value());
  s.criterion = SwapCriterion(criterion_->currentData().toInt());
  s.smoothAfter = smooth_->isChecked();
  s.smoothCoefficient = smoothCoefficient_->value();
  s.smoothIterations = smoothIterations_->value();
  return s;
}

void AdaptPanel::showSettings(const AdaptSettings& s) {
  showing_ = true;
  setMeasure(s.measure);
  power_->setValue(s.power);
  maxError_->setValue(s.maxError);
  setMaxCells(s.maxCells);
  setCriterion(s.criterion);
  setSmoothing(s.smoothAfter, s.smoothCoefficient, s.smoothIterations);
  showing_ = false;
}

void AdaptPanel::edited() {
  if (!showing_) emit settingsEdited(settings());
}

void AdaptPanel::setMeasure(int ival) {
  const int index = measure_->findData(ival);
  if (index >= 0) measure_->setCurrentIndex(index);
}

void AdaptPanel::setPower(double power) { power_->setValue(power); }

void AdaptPanel::setMaxError(double maxError) { maxError_->setValue(maxError); }

void AdaptPanel::setMaxCells(std::size_t cells) {
  maxCells_->setValue(int(std::min<std::size_t>(cells, std::size_t(maxCells_->maximum()))));
}

std::size_t AdaptPanel::maxCells() const { return std::size_t(maxCells_->value()); }

void AdaptPanel::setCriterion(SwapCriterion c) {
  criterion_->setCurrentIndex(c == SwapCriterion::MinMax ? 1 : 0);
}

void AdaptPanel::setSmoothing(bool on, double coefficient, int iterations) {
  smooth_->setChecked(on);
  smoothCoefficient_->setValue(coefficient);
  smoothIterations_->setValue(iterations);
}

void AdaptPanel::setAvailable(bool solution, bool adaptedResult) {
  available_ = solution;
  adaptedResult_ = adaptedResult;
  updateRunButtons();
}

void AdaptPanel::setRunning(bool running) {
  running_ = running;
  updateRunButtons();
}

void AdaptPanel::updateRunButtons() {
  run_->setEnabled(!running_ && available_);
  again_->setEnabled(!running_ && available_ && adaptedResult_);
  cancel_->setEnabled(running_);
}

void AdaptPanel::addPass(const RefinementPass& pass) { addPasses({pass}); }

void AdaptPanel::addPasses(const std::vector<RefinementPass>& passes) {
  passes_.insert(passes_.end(), passes.begin(), passes.end());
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

void AdaptPanel::clearPasses() {
  passes_.clear();
  cycleMessage_.clear();
  result_.reset();
  table_->setRowCount(0);
  plot_->clear();
  message_->clear();
}

int AdaptPanel::passCount() const { return table_->rowCount(); }

void AdaptPanel::setMessage(const QString& text) {
  cycleMessage_ = text;
  message_->setText(text);
}

void AdaptPanel::keepFor(const std::shared_ptr<const void>& result) { result_ = result; }

void AdaptPanel::showFor(const void* current) {
  const std::shared_ptr<const void> result = result_.lock();
  const bool shown = result && result.get() == current;
  if (shown == (table_->rowCount() > 0 || !message_->text().isEmpty())) return;
  table_->setRowCount(0);
  plot_->clear();
  message_->clear();
  if (!shown) return;
  // Again, as the cycle showed them.
  const std::vector<RefinementPass> passes = std::move(passes_);
  passes_.clear();
  addPasses(passes);
  message_->setText(cycleMessage_);
}

QString AdaptPanel::message() const { return message_->text(); }

}  // namespace harley::ui
