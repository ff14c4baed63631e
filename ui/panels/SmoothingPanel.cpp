#include "panels/SmoothingPanel.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "panels/JobProgress.h"

namespace harley::ui {

SmoothingPanel::SmoothingPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  coefficient_ = new QDoubleSpinBox;
  coefficient_->setRange(0.0, 1.0);
  coefficient_->setSingleStep(0.1);
  coefficient_->setValue(0.5);
  iterations_ = new QSpinBox;
  iterations_->setRange(1, 1000);
  iterations_->setValue(3);
  form->addRow(tr("Coefficient [0,1]"), coefficient_);
  form->addRow(tr("Iterations"), iterations_);
  layout->addLayout(form);
  run_ = new QPushButton(tr("Smooth"));
  run_->setToolTip(tr("Boundary points stay fixed; a move that would fold a cell is not made"));
  layout->addWidget(run_);
  progress_ = new JobProgress;
  layout->addWidget(progress_);
  layout->addStretch();
  connect(run_, &QPushButton::clicked, this, &SmoothingPanel::runRequested);
}

double SmoothingPanel::coefficient() const { return coefficient_->value(); }
int SmoothingPanel::iterations() const { return iterations_->value(); }

void SmoothingPanel::setValues(double coefficient, int iterations) {
  coefficient_->setValue(coefficient);
  iterations_->setValue(iterations);
}

void SmoothingPanel::setRunEnabled(bool enabled) { run_->setEnabled(enabled); }

}  // namespace harley::ui
