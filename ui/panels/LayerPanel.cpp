#include "panels/LayerPanel.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>

#include "panels/JobProgress.h"
#include "pipeline/LayerReport.h"
#include "util/Errors.h"

namespace harley::ui {

namespace {

// A number box: any real (the engine checks the value; a value it refuses is said where it is used).
QLineEdit* numberBox(const char* name, const QString& tip) {
  auto* box = new QLineEdit;
  box->setObjectName(name);
  box->setToolTip(tip);
  return box;
}

double numberIn(const QLineEdit* box, double fallback) {
  bool ok = false;
  const double x = box->text().toDouble(&ok);
  return ok ? x : fallback;
}

}  // namespace

LayerPanel::LayerPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  walls_ = new QListWidget;
  walls_->setObjectName("layerWalls");
  walls_->setToolTip(tr("The wall curves: check the curves the layer grows from (the layers command)"));
  walls_->setMaximumHeight(120);
  layout->addWidget(new QLabel(tr("Walls")));
  layout->addWidget(walls_);
  pick_ = new QCheckBox(tr("Pick walls in the view"));
  pick_->setObjectName("layerPick");
  pick_->setToolTip(tr("A click on a curve in the view switches it as a wall"));
  layout->addWidget(pick_);

  auto* heightBox = new QGroupBox(tr("First layer height"));
  auto* heightForm = new QFormLayout(heightBox);
  byHeight_ = new QRadioButton(tr("Given"));
  byHeight_->setObjectName("layerByHeight");
  byYPlus_ = new QRadioButton(tr("From y+"));
  byYPlus_->setObjectName("layerByYPlus");
  byHeight_->setToolTip(tr("The first height as given (first-height H)"));
  byYPlus_->setToolTip(tr("The first height from y+ at the Reynolds number and reference length (yplus)"));
  auto* modes = new QHBoxLayout;
  modes->addWidget(byHeight_);
  modes->addWidget(byYPlus_);
  heightForm->addRow(modes);
  firstHeight_ = numberBox("layerFirstHeight", tr("The wall to the first layer point (first-height H)"));
  yplus_ = numberBox("layerYPlus", tr("The y+ of the first cell"));
  reynolds_ = numberBox("layerReynolds", tr("The Reynolds number on the reference length"));
  refLength_ = numberBox("layerRefLength", tr("The reference length, in the mesh's units (chords: 1)"));
  heightForm->addRow(tr("Height"), firstHeight_);
  heightForm->addRow(tr("y+"), yplus_);
  heightForm->addRow(tr("Reynolds number"), reynolds_);
  heightForm->addRow(tr("Reference length"), refLength_);
  height_ = new QLabel;
  height_->setObjectName("layerHeight");
  height_->setWordWrap(true);
  height_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  height_->setToolTip(tr("Cf = (2 log10 Re - 0.65)^-2.3, H = y+ L / (Re sqrt(Cf / 2))"));
  heightForm->addRow(height_);
  layout->addWidget(heightBox);

  auto* form = new QFormLayout;
  growth_ = numberBox("layerGrowth", tr("Layer j (from 0) is H R^j high, R >= 1"));
  maxLayers_ = new QSpinBox;
  maxLayers_->setObjectName("layerMaxLayers");
  maxLayers_->setRange(0, 1'000'000);
  maxLayers_->setSpecialValueText(tr("no limit"));
  maxLayers_->setToolTip(tr("At most this many layers per wall point"));
  thickness_ = numberBox("layerThickness", tr("At most this thick (0: no limit)"));
  fan_ = new QSpinBox;
  fan_->setObjectName("layerFan");
  fan_->setRange(0, 1000);
  fan_->setToolTip(tr("Fan cells per pi of turning at convex corners and trailing edges (0: none)"));
  form->addRow(tr("Growth ratio"), growth_);
  form->addRow(tr("Most layers"), maxLayers_);
  form->addRow(tr("Thickness"), thickness_);
  form->addRow(tr("Fan cells per pi"), fan_);
  layout->addLayout(form);

  auto* buttons = new QHBoxLayout;
  grow_ = new QPushButton(tr("Grow"));
  grow_->setObjectName("layerGrow");
  grow_->setToolTip(tr("Grows the boundary layer on the domain mesh (grow-layers), as harley --layers"));
  clear_ = new QPushButton(tr("Clear"));
  clear_->setObjectName("layerClear");
  clear_->setToolTip(tr("The settings back to their defaults (clear-layers)"));
  buttons->addWidget(grow_);
  buttons->addWidget(clear_);
  layout->addLayout(buttons);
  progress_ = new JobProgress;
  layout->addWidget(progress_);
  message_ = new QLabel;
  message_->setObjectName("layerMessage");
  message_->setWordWrap(true);
  layout->addWidget(message_);
  report_ = new QLabel;
  report_->setObjectName("layerReport");
  report_->setWordWrap(true);
  report_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(report_);
  layout->addStretch();
  setReport({});

  connect(grow_, &QPushButton::clicked, this, &LayerPanel::growRequested);
  connect(clear_, &QPushButton::clicked, this, &LayerPanel::clearRequested);
  connect(walls_, &QListWidget::itemChanged, this, [this] {
    if (showing_) return;
    std::vector<std::size_t> checked;
    for (int k = 0; k < walls_->count(); ++k)
      if (walls_->item(k)->checkState() == Qt::Checked) checked.push_back(std::size_t(k + 1));
    emit wallsEdited(checked);
  });
  connect(walls_, &QListWidget::currentRowChanged, this, &LayerPanel::wallSelected);
  for (QLineEdit* box : {firstHeight_, yplus_, reynolds_, refLength_, growth_, thickness_})
    connect(box, &QLineEdit::textEdited, this, &LayerPanel::edited);
  for (QRadioButton* mode : {byHeight_, byYPlus_})
    connect(mode, &QRadioButton::toggled, this, &LayerPanel::edited);
  connect(maxLayers_, &QSpinBox::valueChanged, this, &LayerPanel::edited);
  connect(fan_, &QSpinBox::valueChanged, this, &LayerPanel::edited);
}

LayerSettings LayerPanel::settings() const {
  LayerSettings s = shown_;
  s.fromYPlus = byYPlus_->isChecked();
  s.firstHeight = numberIn(firstHeight_, s.firstHeight);
  s.yplus = numberIn(yplus_, s.yplus);
  s.reynolds = numberIn(reynolds_, s.reynolds);
  s.refLength = numberIn(refLength_, s.refLength);
  s.growth = numberIn(growth_, s.growth);
  s.maxLayers = std::size_t(maxLayers_->value());
  s.thickness = numberIn(thickness_, s.thickness);
  s.fan = fan_->value();
  return s;
}

void LayerPanel::edited() {
  updateHeight();
  if (!showing_) emit settingsEdited(settings());
}

void LayerPanel::showSettings(const LayerSettings& s) {
  showing_ = true;
  shown_ = s;
  (s.fromYPlus ? byYPlus_ : byHeight_)->setChecked(true);
  const auto show = [](QLineEdit* box, double x) {
    if (numberIn(box, x + 1) != x) box->setText(QString::number(x, 'g', 15));
  };
  show(firstHeight_, s.firstHeight);
  show(yplus_, s.yplus);
  show(reynolds_, s.reynolds);
  show(refLength_, s.refLength);
  show(growth_, s.growth);
  show(thickness_, s.thickness);
  maxLayers_->setValue(int(s.maxLayers));
  fan_->setValue(s.fan);
  for (int k = 0; k < walls_->count(); ++k) {
    const bool wall = std::find(s.walls.begin(), s.walls.end(), std::size_t(k + 1)) != s.walls.end();
    walls_->item(k)->setCheckState(wall ? Qt::Checked : Qt::Unchecked);
  }
  updateHeight();
  showing_ = false;
}

void LayerPanel::setCurves(const QStringList& labels) {
  if (labels == labels_) return;  // the same curves (most changes of the document): the list stays
  labels_ = labels;
  const QSignalBlocker block(walls_);  // no wall edited, no wall selected: the list is only refilled
  const int current = walls_->currentRow();
  walls_->clear();
  for (const QString& label : labels) {
    auto* item = new QListWidgetItem(label, walls_);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Unchecked);
  }
  if (current >= 0 && current < walls_->count()) walls_->setCurrentRow(current);
  showSettings(shown_);
}

bool LayerPanel::picking() const { return pick_->isChecked(); }

void LayerPanel::updateHeight() {
  const bool yplus = byYPlus_->isChecked();
  firstHeight_->setEnabled(!yplus);
  for (QLineEdit* box : {yplus_, reynolds_, refLength_}) box->setEnabled(yplus);
  try {
    height_->setText(
        QString::fromStdString(pipeline::firstHeightLine(pipeline::firstLayerHeight(settings().request()))));
  } catch (const ImpossibleRequest& e) {
    height_->setText(QString::fromStdString(e.what()));
  }
}

QString LayerPanel::heightText() const { return height_->text(); }

void LayerPanel::setReport(const QString& text) {
  report_->setText(text.isEmpty() ? tr("No boundary layer in the mesh.") : text);
}

QString LayerPanel::reportText() const { return report_->text(); }

void LayerPanel::setMessage(const QString& text) { message_->setText(text); }

}  // namespace harley::ui
