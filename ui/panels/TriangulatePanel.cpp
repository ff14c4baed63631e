#include "panels/TriangulatePanel.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

#include "panels/JobProgress.h"

namespace harley::ui {

TriangulatePanel::TriangulatePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  maxmin_ = new QRadioButton(tr("MaxMin (Delaunay)"));
  minmax_ = new QRadioButton(tr("MinMax (minimise the largest angle)"));
  maxmin_->setChecked(true);
  maxmin_->setObjectName("maxmin");
  minmax_->setObjectName("minmax");
  maxmin_->setToolTip(
      tr("Swap when the fourth point lies in a triangle's circumcircle: the Delaunay "
         "triangulation, which maximises the smallest angle"));
  minmax_->setToolTip(
      tr("Swap when that lowers the larger of the two triangles' largest angles: no "
         "near-180-degree angles, for stretched meshes"));
  auto* group = new QButtonGroup(this);
  group->addButton(maxmin_);
  group->addButton(minmax_);
  layout->addWidget(maxmin_);
  layout->addWidget(minmax_);
  auto* form = new QFormLayout;
  order_ = new QComboBox;
  order_->addItem(tr("Spatial (Hilbert rounds)"), int(InsertionOrder::Spatial));
  order_->addItem(tr("File order (as HARLEY)"), int(InsertionOrder::File));
  order_->setToolTip(
      tr("The order the points are inserted in: randomised rounds along a Hilbert curve "
         "(fast), or the file's (as HARLEY did)"));
  form->addRow(tr("Insertion order"), order_);
  layout->addLayout(form);
  auto* buttons = new QHBoxLayout;
  run_ = new QPushButton(tr("Triangulate"));
  run_->setObjectName("run");
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName("cancel");
  run_->setToolTip(tr("Triangulate the input in the background (the triangulate command)"));
  cancel_->setToolTip(tr("Stop the triangulation; the document stays as it was (Esc)"));
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  layout->addLayout(buttons);
  progress_ = new JobProgress;
  layout->addWidget(progress_);
  layout->addStretch();
  connect(run_, &QPushButton::clicked, this, &TriangulatePanel::runRequested);
  connect(cancel_, &QPushButton::clicked, this, &TriangulatePanel::cancelRequested);
  connect(minmax_, &QRadioButton::toggled, this, &TriangulatePanel::edited);
  connect(order_, &QComboBox::currentIndexChanged, this, &TriangulatePanel::edited);
  setRunning(false);
}

TriangulateSettings TriangulatePanel::settings() const {
  TriangulateSettings s;
  s.criterion = minmax_->isChecked() ? SwapCriterion::MinMax : SwapCriterion::MaxMin;
  s.order = InsertionOrder(order_->currentData().toInt());
  return s;
}

void TriangulatePanel::showSettings(const TriangulateSettings& s) {
  showing_ = true;
  (s.criterion == SwapCriterion::MinMax ? minmax_ : maxmin_)->setChecked(true);
  order_->setCurrentIndex(s.order == InsertionOrder::File ? 1 : 0);
  showing_ = false;
}

void TriangulatePanel::edited() {
  if (!showing_) emit settingsEdited(settings());
}

void TriangulatePanel::setRunning(bool running) {
  running_ = running;
  run_->setEnabled(!running && runEnabled_);
  cancel_->setEnabled(running);
}

void TriangulatePanel::setRunEnabled(bool enabled) {
  runEnabled_ = enabled;
  run_->setEnabled(!running_ && enabled);
}

}  // namespace harley::ui
