#include "panels/DisplayPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QVBoxLayout>

namespace harley::ui {

namespace {

// The list's entries: the kind in the high digits, the quality measure or flow scalar below.
int code(ColourBy::Kind kind, int which) { return int(kind) * 100 + which; }

}  // namespace

DisplayPanel::DisplayPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  colour_ = new QComboBox;
  colour_->setObjectName("colourBy");
  colour_->addItem(tr("Uniform"), code(ColourBy::Kind::Uniform, 0));
  for (CellMeasure m :
       {CellMeasure::MinAngle, CellMeasure::MaxAngle, CellMeasure::AspectRatio, CellMeasure::Area})
    colour_->addItem(QString::fromUtf8(cellMeasureName(m)), code(ColourBy::Kind::Quality, int(m)));
  colour_->insertSeparator(colour_->count());
  for (FlowScalar f : kFlowScalars)
    colour_->addItem(tr("%1 (solution)").arg(QString::fromUtf8(flowScalarTitle(f))),
                     code(ColourBy::Kind::Flow, int(f)));
  colour_->addItem(tr("Refinement measure (Adapt panel)"), code(ColourBy::Kind::Measure, 0));
  colour_->insertSeparator(colour_->count());
  colour_->addItem(tr("Part (partition)"), code(ColourBy::Kind::Part, 0));
  colour_->addItem(tr("Fiedler vector (Partition panel's bisection)"), code(ColourBy::Kind::Fiedler, 0));
  colour_->setToolTip(tr("What colours the cells"));
  contours_ = new QCheckBox(tr("Contour lines"));
  contours_->setObjectName("contours");
  contours_->setToolTip(
      tr("Lines of equal value of the flow scalar shown (for the refinement measure: of the scalar it is "
         "taken of), or of the Fiedler vector (dashed below its median)"));
  levels_ = new QSpinBox;
  levels_->setObjectName("contourLevels");
  levels_->setRange(1, 200);
  levels_->setValue(12);
  levels_->setToolTip(tr("How many contour levels, spread evenly over the field's range"));
  form->addRow(tr("Colour by"), colour_);
  form->addRow(contours_, levels_);
  layout->addLayout(form);
  layout->addStretch();
  connect(colour_, &QComboBox::currentIndexChanged, this, [this] { emit colourByChanged(colourBy()); });
  const auto contoursChangedNow = [this] { emit contoursChanged(contoursOn(), contourLevels()); };
  connect(contours_, &QCheckBox::toggled, this, contoursChangedNow);
  connect(levels_, &QSpinBox::valueChanged, this, contoursChangedNow);
  setSolutionAvailable(false);
}

ColourBy DisplayPanel::colourBy() const {
  const int c = colour_->currentData().toInt();
  const auto kind = ColourBy::Kind(c / 100);
  switch (kind) {
    case ColourBy::Kind::Uniform:
      return ColourBy::uniform();
    case ColourBy::Kind::Quality:
      return ColourBy::byQuality(CellMeasure(c % 100));
    case ColourBy::Kind::Flow:
      return ColourBy::byFlow(FlowScalar(c % 100));
    case ColourBy::Kind::Measure:
      return ColourBy::byMeasure(measure_);
    case ColourBy::Kind::Part:
      return ColourBy::byPart();
    case ColourBy::Kind::Fiedler:
      return ColourBy::byFiedler(fiedlerBisection_);
  }
  return ColourBy::uniform();
}

void DisplayPanel::setColourBy(const ColourBy& choice) {
  int which = 0;
  if (choice.kind == ColourBy::Kind::Quality) which = int(choice.quality);
  if (choice.kind == ColourBy::Kind::Flow) which = int(choice.flow);
  if (choice.kind == ColourBy::Kind::Measure) measure_ = choice.measure;
  if (choice.kind == ColourBy::Kind::Fiedler) fiedlerBisection_ = choice.bisection;
  const int index = colour_->findData(code(choice.kind, which));
  if (index < 0) return;
  if (index == colour_->currentIndex())
    emit colourByChanged(colourBy());
  else
    colour_->setCurrentIndex(index);
}

void DisplayPanel::setMeasure(const SolutionMeasureChoice& measure) {
  measure_ = measure;
  if (colourBy().kind == ColourBy::Kind::Measure) emit colourByChanged(colourBy());
}

void DisplayPanel::setFiedlerBisection(int node) {
  fiedlerBisection_ = node;
  if (colourBy().kind == ColourBy::Kind::Fiedler) emit colourByChanged(colourBy());
}

void DisplayPanel::setSolutionAvailable(bool available) {
  solution_ = available;
  enableEntries();
}

void DisplayPanel::setPartitionAvailable(bool parts, bool fiedler) {
  parts_ = parts;
  fiedler_ = fiedler;
  enableEntries();
}

void DisplayPanel::enableEntries() {
  // Disable (not remove) the entries without data: the choice stays selected, and shows again after an undo.
  auto* model = qobject_cast<QStandardItemModel*>(colour_->model());
  for (int k = 0; k < colour_->count(); ++k) {
    const auto kind = ColourBy::Kind(colour_->itemData(k).toInt() / 100);
    if (!model || !model->item(k) || colour_->itemData(k).isNull()) continue;
    if (kind == ColourBy::Kind::Flow || kind == ColourBy::Kind::Measure)
      model->item(k)->setEnabled(solution_);
    if (kind == ColourBy::Kind::Part) model->item(k)->setEnabled(parts_);
    if (kind == ColourBy::Kind::Fiedler) model->item(k)->setEnabled(fiedler_);
  }
  contours_->setEnabled(solution_ || fiedler_);
  levels_->setEnabled(solution_ || fiedler_);
}

bool DisplayPanel::contoursOn() const { return contours_->isChecked(); }

int DisplayPanel::contourLevels() const { return levels_->value(); }

void DisplayPanel::setContours(bool on, int levels) {
  const QSignalBlocker a(contours_), b(levels_);
  contours_->setChecked(on);
  levels_->setValue(levels);
  emit contoursChanged(contoursOn(), contourLevels());
}

}  // namespace harley::ui
