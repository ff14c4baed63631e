#include "panels/SizePanel.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>
#include <iterator>

#include "panels/HistogramWidget.h"
#include "size/SizeSpecText.h"
#include "util/Errors.h"

namespace harley::ui {

namespace {

// The part lines of a size-field file's text (its header left out).
QStringList partLines(const SizeSpec& spec) {
  QStringList lines = QString::fromStdString(sizeFieldText(spec)).split('\n', Qt::SkipEmptyParts);
  lines.removeFirst();
  return lines;
}

QPushButton* button(const QString& text, const char* name, const QString& tip) {
  auto* b = new QPushButton(text);
  b->setObjectName(name);
  b->setToolTip(tip);
  return b;
}

}  // namespace

SizePanel::SizePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel(
      tr("The parts of the size field h(x, y), combined by minimum and graded. Double-click a part to edit "
         "it; its box switches it on or off."));
  intro->setWordWrap(true);
  layout->addWidget(intro);
  parts_ = new QListWidget;
  parts_->setObjectName("sizeParts");
  parts_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  parts_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  layout->addWidget(parts_);

  auto* addRow = new QHBoxLayout;
  line_ = new QLineEdit;
  line_->setObjectName("sizePartLine");
  line_->setPlaceholderText(tr("attractor curve:2:0.01:0.1:0.5:2"));
  line_->setToolTip(
      tr("A part as harley's flag takes it, without the dashes: size-max H, size-min H, attractor "
         "curve:K:HMIN:D1:HMAX:D2, size-box X0,Y0,X1,Y1:H:W, size-disc X,Y,R:H:W, size-expr \"EXPR\", "
         "curve-spacing K:H, grading R"));
  addRow->addWidget(line_, 1);
  QPushButton* add = button(tr("Add"), "sizeAdd", tr("Run the part's command (the line typed)"));
  addRow->addWidget(add);
  layout->addLayout(addRow);

  auto* fileRow = new QHBoxLayout;
  QPushButton* remove = button(tr("Remove"), "sizeRemove", tr("Remove the selected parts"));
  QPushButton* open = button(tr("Open…"), "sizeOpen", tr("Read a size-field file (size-field FILE)"));
  QPushButton* save = button(tr("Save…"), "sizeSave", tr("Write a size-field file (save-size-field FILE)"));
  fileRow->addWidget(remove);
  fileRow->addWidget(open);
  fileRow->addWidget(save);
  layout->addLayout(fileRow);

  showField_ = new QCheckBox(tr("Show h in the view"));
  showField_->setObjectName("sizeShowField");
  showField_->setToolTip(tr("The size field as a colour map with contours (show size-field on|off)"));
  layout->addWidget(showField_);
  QPushButton* refine =
      button(tr("Refine to size"), "sizeRefine",
             tr("Refine until every cell's longest edge is at most 1.4 h at its centroid (refine-size), "
                "with the Refinement panel's target and cell limit"));
  layout->addWidget(refine);
  message_ = new QLabel;
  message_->setObjectName("sizeMessage");
  message_->setWordWrap(true);
  layout->addWidget(message_);
  fieldNote_ = new QLabel;
  fieldNote_->setObjectName("sizeFieldNote");
  fieldNote_->setWordWrap(true);
  layout->addWidget(fieldNote_);
  share_ = new QLabel;
  share_->setObjectName("sizeShare");
  share_->setWordWrap(true);
  layout->addWidget(share_);
  histogram_ = new HistogramWidget;
  histogram_->setObjectName("sizeHistogram");
  histogram_->setVisible(false);
  layout->addWidget(histogram_);
  layout->addStretch();

  connect(add, &QPushButton::clicked, this, &SizePanel::addRequested);
  connect(line_, &QLineEdit::returnPressed, this, &SizePanel::addRequested);
  connect(remove, &QPushButton::clicked, this, &SizePanel::removeSelected);
  connect(open, &QPushButton::clicked, this, &SizePanel::openRequested);
  connect(save, &QPushButton::clicked, this, &SizePanel::saveRequested);
  connect(refine, &QPushButton::clicked, this, &SizePanel::refineRequested);
  connect(showField_, &QCheckBox::toggled, this, &SizePanel::showFieldToggled);
  connect(parts_, &QListWidget::itemChanged, this, [this] {
    if (!showing_) rowsEdited();
  });
}

void SizePanel::showSettings(const SizeSettings& s) {
  showing_ = true;
  shown_ = s;
  parts_->clear();
  const auto addRow = [this](const QString& text, bool on) {
    auto* item = new QListWidgetItem(text, parts_);
    item->setFlags(item->flags() | Qt::ItemIsEditable | Qt::ItemIsUserCheckable);
    item->setCheckState(on ? Qt::Checked : Qt::Unchecked);
  };
  for (const QString& line : partLines(s.spec)) addRow(line, true);
  for (const std::string& line : s.off) addRow(QString::fromStdString(line), false);
  showing_ = false;
}

QString SizePanel::partLine() const { return line_->text().trimmed(); }
void SizePanel::clearPartLine() { line_->clear(); }
bool SizePanel::fieldShown() const { return showField_->isChecked(); }
void SizePanel::setMessage(const QString& text) { message_->setText(text); }
void SizePanel::setFieldNote(const QString& text) { fieldNote_->setText(text); }

std::vector<std::size_t> sizeRatioCounts(const std::vector<double>& ratios) {
  constexpr std::size_t bins = std::size(kSizeRatioBins);
  std::vector<std::size_t> counts(bins, 0);
  for (double r : ratios) {
    std::size_t k = bins - 1;
    while (k > 0 && r < kSizeRatioBins[k]) --k;
    if (r == kSizeWindowHigh) k = 5;  // the window is closed: 1.4 is in it
    ++counts[k];
  }
  return counts;
}

QString sizeShareText(const EdgeSizeRatios& ratios) {
  return QObject::tr("%1% of the %2 edges within [0.7, 1.4] of h at their midpoint")
      .arg(100.0 * ratios.share(), 0, 'f', 1)
      .arg(ratios.ratios.size());
}

QString sizeHistogramText(const EdgeSizeRatios& ratios) {
  const std::vector<std::size_t> counts = sizeRatioCounts(ratios.ratios);
  QStringList bins;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const QString high =
        k + 1 < counts.size() ? QString::number(kSizeRatioBins[k + 1]) : QStringLiteral("...");
    // The window [0.7, 1.4] is closed: its last bin holds 1.4, and the next starts above it.
    const QChar open = kSizeRatioBins[k] == kSizeWindowHigh ? QChar('(') : QChar('[');
    const QChar close =
        k + 1 < counts.size() && kSizeRatioBins[k + 1] == kSizeWindowHigh ? QChar(']') : QChar(')');
    bins << QStringLiteral("%1%2, %3%4 %5")
                .arg(open)
                .arg(kSizeRatioBins[k])
                .arg(high)
                .arg(close)
                .arg(counts[k]);
  }
  return QObject::tr("length / h: %1").arg(bins.join(", "));
}

void SizePanel::showStatistics(const EdgeSizeRatios* ratios) {
  histogram_->setVisible(ratios != nullptr);
  if (!ratios) {
    share_->clear();
    return;
  }
  share_->setText(sizeShareText(*ratios));
  QStringList labels;
  for (double edge : kSizeRatioBins) labels << QString::number(edge);
  histogram_->setBins(sizeRatioCounts(ratios->ratios), labels);
}

void SizePanel::showStatisticsPending() {
  histogram_->setVisible(false);
  share_->setText(tr("Computing the statistics…"));
}

QString SizePanel::shareText() const { return share_->text(); }

void SizePanel::rowsEdited() {
  SizeSettings s;
  for (int k = 0; k < parts_->count(); ++k) {
    const QListWidgetItem* item = parts_->item(k);
    const std::string line = item->text().trimmed().toStdString();
    try {
      SizeSpec one;
      applySizeLine(line, one);  // every row parses, the ones switched off too
      if (item->checkState() == Qt::Checked)
        applySizeLine(line, s.spec);
      else
        s.off.push_back(line);
    } catch (const SizeTextError& e) {
      refuse(tr("Part %1: %2").arg(k + 1).arg(QString::fromStdString(e.what())));
      return;
    }
  }
  try {
    validateSizeSpec(s.spec);
  } catch (const ImpossibleRequest& e) {
    refuse(QString::fromStdString(e.what()));
    return;
  }
  setMessage({});
  shown_ = s;
  emit settingsEdited(s);
}

void SizePanel::refuse(const QString& why) {
  setMessage(why);
  // The rows as they were, once the edit that changed one has returned (its editor still holds the item).
  QMetaObject::invokeMethod(
      this, [this] { showSettings(shown_); }, Qt::QueuedConnection);
}

void SizePanel::removeSelected() {
  const QList<QListWidgetItem*> selected = parts_->selectedItems();
  if (selected.isEmpty()) return;
  showing_ = true;
  for (QListWidgetItem* item : selected) delete item;
  showing_ = false;
  rowsEdited();
}

}  // namespace harley::ui
