#pragma once
/// \file LayerPanel.h
/// The Boundary layer panel (issue 19): the walls (the document's curves with their markers, a box each;
/// Pick walls in the view lets a click on a curve switch it), the first height (given, or from the y+
/// calculator: y+, the Reynolds number and the reference length in, the first height out, shown as the
/// values are typed, in harley's words), the growth ratio, the most layers, the thickness and the fan;
/// Grow (`grow-layers`) and Clear (`clear-layers`); and, once a layer is grown, what it measures: the
/// report harley prints after --layers (per wall the layers grown and where the fronts stopped; the
/// height of the first cell, the growth and the largest angle measured from the mesh). The controls show
/// the window's LayerSettings (showSettings) and an edit emits settingsEdited with the settings they make,
/// as every operation's panel; the wall boxes emit wallsEdited, which the window runs as the `layers`
/// command.

#include <QString>
#include <QStringList>
#include <QWidget>
#include <cstddef>
#include <vector>

#include "model/LayerSettings.h"

class QCheckBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QRadioButton;
class QSpinBox;

namespace harley::ui {

class JobProgress;

class LayerPanel : public QWidget {
  Q_OBJECT
 public:
  explicit LayerPanel(QWidget* parent = nullptr);

  void showSettings(const LayerSettings& s);
  /// The curves the wall list offers: each one's label ("2  wing (wall)"), numbered from 1 in order.
  void setCurves(const QStringList& labels);
  /// Whether a click on a curve in the view switches it as a wall.
  bool picking() const;
  /// The first height the y+ calculator's values give, in harley's words, or why there is none.
  QString heightText() const;
  /// The grown layer's report (its lines), or empty when the mesh has none.
  void setReport(const QString& text);
  QString reportText() const;
  /// A message under the buttons (a click on no curve).
  void setMessage(const QString& text);
  JobProgress* progress() { return progress_; }

 signals:
  void settingsEdited(const harley::ui::LayerSettings& settings);
  /// The wall boxes now checked (curve numbers from 1).
  void wallsEdited(const std::vector<std::size_t>& walls);
  /// A wall row was selected (0-based curve; -1: none), to be drawn in the view.
  void wallSelected(int curve);
  void growRequested();
  void clearRequested();

 private:
  LayerSettings settings() const;
  void edited();
  void updateHeight();

  QListWidget* walls_;
  QCheckBox* pick_;
  QRadioButton* byHeight_;
  QRadioButton* byYPlus_;
  QLineEdit* firstHeight_;
  QLineEdit* yplus_;
  QLineEdit* reynolds_;
  QLineEdit* refLength_;
  QLabel* height_;
  QLineEdit* growth_;
  QSpinBox* maxLayers_;
  QLineEdit* thickness_;
  QSpinBox* fan_;
  QPushButton* grow_;
  QPushButton* clear_;
  QLabel* message_;
  QLabel* report_;
  JobProgress* progress_;
  LayerSettings shown_;
  QStringList labels_;    ///< the curves the list shows
  bool showing_ = false;  ///< showSettings is filling the controls: no settingsEdited
};

}  // namespace harley::ui
