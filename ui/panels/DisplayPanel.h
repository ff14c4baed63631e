#pragma once
/// \file DisplayPanel.h
/// What the view draws over the mesh: the field colouring it (uniform, a cell-quality measure, a scalar of
/// the flow solution, the refinement measure chosen in the Adapt panel, the parts, or the Fiedler vector of
/// the bisection chosen in the Partition panel) and the contour lines of the flow
/// scalar or the Fiedler vector (on or off, and how many levels); a partition's parts.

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
  /// Whether the document has a partition, and one with Fiedler vectors: the part and Fiedler entries
  /// (and, for the Fiedler vector, the contour lines) are offered only then.
  void setPartitionAvailable(bool parts, bool fiedler);
  /// The bisection "Fiedler vector" stands for (the Partition panel's choice).
  void setFiedlerBisection(int node);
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
  int fiedlerBisection_ = 0;
  bool solution_ = false, parts_ = false, fiedler_ = false;
  void enableEntries();
};

}  // namespace harley::ui
