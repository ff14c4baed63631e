#pragma once
/// \file DisplayPanel.h
/// What the view draws over the mesh: the field colouring it (uniform, a cell-quality measure, a scalar of
/// the flow solution, or the refinement measure chosen in the Adapt panel) and the contour lines of the flow
/// scalar (on or off, and how many levels).

#include <QWidget>

#include "model/Fields.h"

class QCheckBox;
class QComboBox;
class QSpinBox;

namespace harley::ui {

class DisplayPanel : public QWidget {
  Q_OBJECT
 public:
  explicit DisplayPanel(QWidget* parent = nullptr);

  ColourBy colourBy() const;
  /// Selects the choice in the list (the measure's ival and power are taken from it too).
  void setColourBy(const ColourBy& choice);
  /// The refinement measure "Refinement measure" stands for (the Adapt panel's).
  void setMeasure(const SolutionMeasureChoice& measure);
  /// Whether the document has a solution: the flow entries are offered only then.
  void setSolutionAvailable(bool available);
  bool contoursOn() const;
  int contourLevels() const;
  void setContours(bool on, int levels);

 signals:
  void colourByChanged(const harley::ui::ColourBy& choice);
  void contoursChanged(bool on, int levels);

 private:
  QComboBox* colour_;
  QCheckBox* contours_;
  QSpinBox* levels_;
  SolutionMeasureChoice measure_;
};

}  // namespace harley::ui
