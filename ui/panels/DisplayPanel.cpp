#include "panels/DisplayPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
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
  colour_->addItem(tr("Size field h (Size panel)"), code(ColourBy::Kind::Size, 0));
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
  colour_->setToolTip(tr("What colours the cells; the colour bar names it and its range"));
  levels_->setToolTip(tr("How many contour levels, spread evenly over the scalar's range"));
  edges_ = new QComboBox;
  edges_->setObjectName("edges");
  edges_->addItem(tr("Automatic"), int(EdgeMode::Automatic));
  edges_->addItem(tr("Shown"), int(EdgeMode::Shown));
  edges_->addItem(tr("Hidden"), int(EdgeMode::Hidden));
  edges_->setToolTip(tr("Cell edges. Automatic hides them when they would be less than %1 pixels apart at "
                        "the current zoom or the mesh has more than %2 cells (a solid colour otherwise)")
                         .arg(DisplayOptions::kMinEdgePixels)
                         .arg(DisplayOptions::kMaxAutoEdgeCells));
  form->addRow(tr("Edges"), edges_);
  const auto box = [](const QString& text, const char* name, const QString& tip) {
    auto* b = new QCheckBox(text);
    b->setObjectName(name);
    b->setToolTip(tip);
    return b;
  };
  vertices_ = box(tr("Vertices"), "vertices", tr("Mark the vertices of the cells shown"));
  curves_ = box(tr("Curves"), "curves", tr("Draw the boundary curves (the input's, or an opened grid's)"));
  markers_ = box(tr("Markers"), "markers",
                 tr("Colour the boundary curves by their markers, with the markers' legend (when no field is "
                    "coloured)"));
  cellNumbers_ = box(tr("Cell numbers"), "cellNumbers",
                     tr("Number the cells as the exported grid does, when at most %1 are in view")
                         .arg(DisplayOptions::kMaxNumberedCells));
  scaleBar_ = box(tr("Scale bar"), "scaleBar", tr("A bar of a round length in model units, bottom left"));
  // Two columns, and a note of fixed height: the docks' minimum heights must not grow the window.
  auto* toggles = new QGridLayout;
  toggles->addWidget(vertices_, 0, 0);
  toggles->addWidget(curves_, 0, 1);
  toggles->addWidget(cellNumbers_, 1, 0);
  toggles->addWidget(scaleBar_, 1, 1);
  toggles->addWidget(markers_, 2, 0);
  form->addRow(tr("Show"), toggles);
  layout->addLayout(form);
  note_ = new QLabel;
  note_->setObjectName("displayNote");
  note_->setWordWrap(true);
  note_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  note_->setFixedHeight(3 * note_->fontMetrics().lineSpacing());
  note_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  note_->setToolTip(tr("What the view leaves out, and why"));
  layout->addWidget(note_);
  layout->addStretch();
  setOptions(DisplayOptions{});
  const auto optionsChangedNow = [this] { emit optionsChanged(options()); };
  connect(edges_, &QComboBox::currentIndexChanged, this, optionsChangedNow);
  for (QCheckBox* b : {vertices_, curves_, markers_, cellNumbers_, scaleBar_})
    connect(b, &QCheckBox::toggled, this, optionsChangedNow);
  connect(colour_, &QComboBox::currentIndexChanged, this, [this] {
    waiting_ = -1;  // a choice of the user's (or a command's) replaces the one waiting for its data
    emit colourByChanged(colourBy());
  });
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
    case ColourBy::Kind::Size:
      return ColourBy::bySize();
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
  waiting_ = -1;
  if (index == colour_->currentIndex())
    emit colourByChanged(colourBy());
  else
    colour_->setCurrentIndex(index);
}

DisplayOptions DisplayPanel::options() const {
  DisplayOptions o;
  o.edges = EdgeMode(edges_->currentData().toInt());
  o.vertices = vertices_->isChecked();
  o.curves = curves_->isChecked();
  o.markers = markers_->isChecked();
  o.cellNumbers = cellNumbers_->isChecked();
  o.scaleBar = scaleBar_->isChecked();
  return o;
}

void DisplayPanel::setOptions(const DisplayOptions& o) {
  {
    const QSignalBlocker a(edges_), b(vertices_), c(curves_), d(cellNumbers_), e(scaleBar_), f(markers_);
    edges_->setCurrentIndex(edges_->findData(int(o.edges)));
    vertices_->setChecked(o.vertices);
    curves_->setChecked(o.curves);
    markers_->setChecked(o.markers);
    cellNumbers_->setChecked(o.cellNumbers);
    scaleBar_->setChecked(o.scaleBar);
  }
  emit optionsChanged(options());
}

void DisplayPanel::setNote(const QString& note) {
  note_->setText(note);
  note_->setToolTip(note.isEmpty() ? tr("What the view leaves out, and why") : note);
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
  // The entry shown is what the view draws: a choice without its data shows as Uniform, and comes back
  // with them (the view kept it: nothing is emitted for the Uniform shown meanwhile).
  const auto enabled = [&](int k) { return !model || !model->item(k) || model->item(k)->isEnabled(); };
  if (waiting_ < 0 && !enabled(colour_->currentIndex())) {
    waiting_ = colour_->currentIndex();
    const QSignalBlocker block(colour_);
    colour_->setCurrentIndex(colour_->findData(code(ColourBy::Kind::Uniform, 0)));
  } else if (waiting_ >= 0 && enabled(waiting_)) {
    const int back = waiting_;
    {
      const QSignalBlocker block(colour_);
      colour_->setCurrentIndex(back);
    }
    waiting_ = -1;
    emit colourByChanged(colourBy());
  }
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
