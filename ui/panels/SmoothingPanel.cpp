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
  coefficient_->setObjectName("smoothCoefficient");
  coefficient_->setRange(0.0, 1.0);
  coefficient_->setSingleStep(0.1);
  coefficient_->setValue(0.5);
  coefficient_->setToolTip(
      tr("How far each vertex moves towards its neighbours' centroid in one sweep "
         "(0: not at all, 1: all the way)"));
  iterations_ = new QSpinBox;
  iterations_->setObjectName("smoothIterations");
  iterations_->setRange(1, 1000);
  iterations_->setValue(3);
  iterations_->setToolTip(tr("How many sweeps over the mesh's free vertices"));
  form->addRow(tr("Coefficient [0,1]"), coefficient_);
  form->addRow(tr("Iterations"), iterations_);
  layout->addLayout(form);
  run_ = new QPushButton(tr("Smooth"));
  run_->setObjectName("smoothRun");
  run_->setToolTip(tr("Boundary points stay fixed; a move that would fold a cell is not made"));
  layout->addWidget(run_);
  progress_ = new JobProgress;
  layout->addWidget(progress_);
  layout->addStretch();
  connect(run_, &QPushButton::clicked, this, &SmoothingPanel::runRequested);
  connect(coefficient_, &QDoubleSpinBox::valueChanged, this, &SmoothingPanel::edited);
  connect(iterations_, &QSpinBox::valueChanged, this, &SmoothingPanel::edited);
}

SmoothSettings SmoothingPanel::settings() const {
  SmoothSettings s;
  s.coefficient = coefficient_->value();
  s.iterations = iterations_->value();
  return s;
}

void SmoothingPanel::showSettings(const SmoothSettings& s) {
  showing_ = true;
  setValues(s.coefficient, s.iterations);
  showing_ = false;
}

void SmoothingPanel::edited() {
  if (!showing_) emit settingsEdited(settings());
}

double SmoothingPanel::coefficient() const { return coefficient_->value(); }
int SmoothingPanel::iterations() const { return iterations_->value(); }

void SmoothingPanel::setValues(double coefficient, int iterations) {
  coefficient_->setValue(coefficient);
  iterations_->setValue(iterations);
}

void SmoothingPanel::setRunEnabled(bool enabled) { run_->setEnabled(enabled); }

}  // namespace harley::ui
