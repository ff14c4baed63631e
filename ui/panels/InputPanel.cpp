#include "panels/InputPanel.h"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "io/Markers.h"
#include "mesh/Connectivity.h"
#include "model/Document.h"
#include "panels/JobProgress.h"

namespace harley::ui {

InputPanel::InputPanel(Document* document, QWidget* parent) : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);
  auto* buttons = new QHBoxLayout;
  auto* openPoints = new QPushButton(tr("Open points…"));
  auto* openGrid = new QPushButton(tr("Open grid…"));
  openPoints->setObjectName("openPoints");
  openGrid->setObjectName("openGrid");
  openPoints->setToolTip(tr("A point/curve file, as harley -i reads"));
  openGrid->setToolTip(tr("A HARLEY grid file, as harley -ig reads"));
  buttons->addWidget(openPoints);
  buttons->addWidget(openGrid);
  layout->addLayout(buttons);
  progress_ = new JobProgress;
  progress_->setToolTip(tr("Reading the file being opened (Esc cancels)"));
  layout->addWidget(progress_);
  file_ = new QLabel(tr("No input"));
  file_->setWordWrap(true);
  layout->addWidget(file_);
  contents_ = new QTreeWidget;
  contents_->setColumnCount(5);
  contents_->setHeaderLabels({tr("Item"), tr("Points"), tr("Orientation"), tr("Marker"), tr("Kind")});
  contents_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  contents_->setRootIsDecorated(false);
  contents_->setObjectName("inputContents");
  contents_->setToolTip(
      tr("Select a curve to highlight it in the view; double-click its marker or kind to rename it"));
  contents_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  layout->addWidget(contents_);
  connect(contents_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    const QVariant curve = item ? item->data(0, Qt::UserRole) : QVariant();
    emit curveSelected(curve.isValid() ? curve.toInt() : -1);
  });
  connect(contents_, &QTreeWidget::itemChanged, this, &InputPanel::onItemChanged);
  connect(openPoints, &QPushButton::clicked, this, &InputPanel::openPointsRequested);
  connect(openGrid, &QPushButton::clicked, this, &InputPanel::openGridRequested);
  connect(document_, &Document::changed, this, &InputPanel::refresh);
  refresh();
}

namespace {

constexpr int kMarkerColumn = 3, kKindColumn = 4;

}  // namespace

void InputPanel::addCurveItem(int curve, const QStringList& columns) {
  const std::vector<Marker> markers =
      markersForCurves(document_->domain().markers, document_->markedCurveCount());
  QStringList all = columns;
  while (all.size() < kMarkerColumn) all << QString();
  if (std::size_t(curve) < markers.size())
    all << QString::fromStdString(markers[curve].name)
        << QString::fromStdString(markerKindName(markers[curve]));
  auto* item = new QTreeWidgetItem(all);
  item->setData(0, Qt::UserRole, curve);
  item->setFlags(item->flags() | Qt::ItemIsEditable);
  item->setToolTip(kMarkerColumn, tr("The curve's name for the solver exports (double-click to edit)"));
  item->setToolTip(kKindColumn, tr("wall, farfield, inlet, outlet, symmetry or any other word"));
  contents_->addTopLevelItem(item);
}

void InputPanel::onItemChanged(QTreeWidgetItem* item, int column) {
  const QVariant curve = item->data(0, Qt::UserRole);
  if (!curve.isValid() || (column != kMarkerColumn && column != kKindColumn)) return;
  const int k = curve.toInt() + 1;
  const QString name = item->text(kMarkerColumn).trimmed(), kind = item->text(kKindColumn).trimmed();
  // After the editor has let go of the item: the command's change rebuilds the list.
  QMetaObject::invokeMethod(
      this,
      [this, k, name, kind] {
        emit markerEdited(k, name, kind);
        refresh();  // a refused name shows the document's marker again
      },
      Qt::QueuedConnection);
}

void InputPanel::refresh() {
  const QSignalBlocker blockEdits(contents_);  // filling the list is no edit
  const QString path = document_->inputPath();
  file_->setText(path.isEmpty() ? tr("No input") : QFileInfo(path).fileName());
  file_->setToolTip(path);
  // A new list selects nothing: the view's highlight is dropped with the document's old curves.
  contents_->clear();
  const PointInput& in = document_->input();
  for (std::size_t k = 0; k < in.curves.size(); ++k) {
    const bool outer = k + 1 == in.curves.size();
    // The orientation as given (the program turns every curve itself), from the shoelace area.
    double area = 0;
    const auto& p = in.curves[k].points;
    for (std::size_t i = 0; i < p.size(); ++i)
      area += p[i].x * p[(i + 1) % p.size()].y - p[(i + 1) % p.size()].x * p[i].y;
    addCurveItem(int(k), {outer ? tr("Curve %1 (outer boundary)").arg(k + 1) : tr("Curve %1").arg(k + 1),
                          QString::number(p.size()), area > 0 ? tr("counter-clockwise") : tr("clockwise")});
  }
  if (in.curves.empty() && document_->hasMesh()) {
    // An opened grid's boundary curves (the mesh's own, outer one last).
    const auto& curves = document_->domain().curves;
    for (std::size_t k = 0; k < curves.size(); ++k) {
      addCurveItem(int(k), {k + 1 == curves.size() ? tr("Curve %1 (outer boundary)").arg(k + 1)
                                                   : tr("Curve %1").arg(k + 1),
                            QString::number(curves[k].vertices.size())});
    }
  }
  if (!in.interior.empty()) {
    const QString what = in.curves.empty() ? tr("Point cloud") : tr("Interior points");
    contents_->addTopLevelItem(new QTreeWidgetItem({what, QString::number(in.interior.size())}));
  }
  // The points of the cells (not the corners of the box the mesh keeps round its curves).
  std::size_t points = 0;
  if (document_->hasMesh()) {
    const Mesh& mesh = document_->domain().mesh;
    const std::vector<bool> used = cellVertexFlags(mesh);
    points = std::size_t(std::count(used.begin(), used.end(), true));
  }
  if (!document_->hasInput() && document_->hasMesh())
    contents_->addTopLevelItem(new QTreeWidgetItem({tr("Grid (mesh only)"), QString::number(points)}));
  if (const auto& solution = document_->state().solution) {
    const QString name = QFileInfo(solution->path).fileName();
    contents_->addTopLevelItem(new QTreeWidgetItem(
        {solution->cycle == 0 ? tr("Solution %1").arg(name)
                              : tr("Solution %1, adapted %2 times").arg(name).arg(solution->cycle),
         QString::number(points)}));
    contents_->topLevelItem(contents_->topLevelItemCount() - 1)
        ->setToolTip(0, tr("Freestream Mach number %1, angle of attack %2, Reynolds number %3, time %4")
                            .arg(solution->header.fsmach)
                            .arg(solution->header.alpha)
                            .arg(solution->header.re)
                            .arg(solution->header.time));
  }
}

}  // namespace harley::ui
