#include "panels/PropertiesPanel.h"

#include <QHeaderView>
#include <QTableWidget>
#include <QVBoxLayout>

namespace harley::ui {

namespace {

QString number(double x) { return QString::number(x, 'g', 10); }

QString curveName(std::uint32_t curve) {
  return curve == kNoId ? QObject::tr("none (interior)") : QObject::tr("curve %1").arg(curve + 1);
}

}  // namespace

PropertiesPanel::PropertiesPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  table_ = new QTableWidget(0, 2);
  table_->setHorizontalHeaderLabels({tr("Property"), tr("Value")});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setToolTip(tr("What the last click picked (Select tool): ids as in the exported grid, 1-based"));
  layout->addWidget(table_);
}

void PropertiesPanel::addRow(const QString& property, const QString& value, const QString& tip) {
  const int row = table_->rowCount();
  table_->insertRow(row);
  auto* name = new QTableWidgetItem(property);
  auto* text = new QTableWidgetItem(value);
  name->setToolTip(tip);
  text->setToolTip(tip);
  table_->setItem(row, 0, name);
  table_->setItem(row, 1, text);
}

void PropertiesPanel::clear() { table_->setRowCount(0); }

void PropertiesPanel::setPick(const PickResult& p) {
  clear();
  addRow(tr("Point"), QStringLiteral("(%1, %2)").arg(number(p.at.x), number(p.at.y)),
         tr("Where the click was, in the model's coordinates"));
  if (p.inCell) {
    addRow(tr("Cell"), QString::number(p.cellId), tr("The cell's number in the exported grid"));
    addRow(tr("Cell vertices"),
           QStringLiteral("%1 %2 %3").arg(p.cornerIds[0]).arg(p.cornerIds[1]).arg(p.cornerIds[2]),
           tr("Its corners' numbers in the exported grid, counter-clockwise"));
    addRow(tr("Angles"),
           QStringLiteral("%1° %2° %3°").arg(number(p.angles[0]), number(p.angles[1]), number(p.angles[2])),
           tr("The angle at each corner, in the order of the cell's vertices"));
    addRow(tr("Aspect ratio"), number(p.aspectRatio),
           tr("The cell's aspect ratio (1 for an equilateral cell)"));
    addRow(tr("Area"), number(p.area), tr("The cell's area"));
    if (p.part != kNoId)
      addRow(tr("Part"), tr("%1 of %2").arg(p.part).arg(p.parts),
             tr("The cell's part in the document's partition (numbered from 0, as in the Partition panel)"));
  } else {
    addRow(tr("Cell"), tr("none: outside the mesh"), tr("The click was outside every cell"));
  }
  if (p.vertex != kNoId) {
    addRow(tr("Vertex"), QString::number(p.vertexId),
           tr("The nearest vertex's number in the exported grid (mesh id %1)").arg(p.vertex));
    addRow(tr("Coordinates"),
           QStringLiteral("(%1, %2)").arg(number(p.vertexPoint.x), number(p.vertexPoint.y)),
           tr("The nearest vertex's coordinates"));
    addRow(tr("Vertex curve"), curveName(p.vertexCurve), tr("The boundary curve the vertex is a point of"));
    if (p.vertexSolution) {
      const Conserved& u = *p.vertexSolution;
      addRow(tr("Solution"),
             QStringLiteral("rho %1, u %2, v %3, E %4, p %5, Mach %6")
                 .arg(number(u.rho), number(u.rhoU / u.rho), number(u.rhoV / u.rho), number(u.E),
                      number(pressure(u, p.gamma)), number(machNumber(u, p.gamma))),
             tr("The flow solution's values at the vertex"));
    }
  }
  if (p.edge[0] != kNoId) {
    addRow(tr("Edge"), QStringLiteral("%1-%2").arg(p.edgeIds[0]).arg(p.edgeIds[1]),
           tr("The cell's edge nearest to the click (grid numbers of its ends)"));
    addRow(tr("Edge length"), number(p.edgeLength), tr("The edge's length"));
    addRow(tr("Edge curve"), curveName(p.edgeCurve), tr("The boundary curve the edge is a segment of"));
  }
  table_->resizeColumnToContents(0);
}

QString PropertiesPanel::value(const QString& property) const {
  for (int row = 0; row < table_->rowCount(); ++row)
    if (table_->item(row, 0) && table_->item(row, 0)->text() == property) return table_->item(row, 1)->text();
  return {};
}

}  // namespace harley::ui
