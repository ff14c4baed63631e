#pragma once
/// \file PropertiesPanel.h
/// The properties of what was picked (model/Picking.h): the cell (grid id, corners, angles, aspect ratio,
/// area), the vertex (grid id, mesh id, coordinates, curve, solution values) and the nearest edge, one row
/// each in a two-column table.

#include <QWidget>

#include "model/Picking.h"

class QTableWidget;

namespace harley::ui {

class PropertiesPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PropertiesPanel(QWidget* parent = nullptr);

  void setPick(const PickResult& pick);
  void clear();
  /// The value shown for a property ("Vertex", "Coordinates", "Angles", ...), empty when it is not shown.
  QString value(const QString& property) const;
  QTableWidget* table() const { return table_; }

 private:
  void addRow(const QString& property, const QString& value, const QString& tip);

  QTableWidget* table_;
};

}  // namespace harley::ui
