#pragma once
/// \file DisplayPanel.h
/// What the view draws over the mesh: the field colouring it (uniform, a cell-quality measure, a scalar of
/// the flow solution, the refinement measure chosen in the Adapt panel, the parts, or the Fiedler vector of
/// the bisection chosen in the Partition panel) and the contour lines of the flow
/// scalar or the Fiedler vector (on or off, and how many levels); a partition's parts; and the display
/// toggles (render/DisplayOptions.h): edges (automatic, shown, hidden), vertices, curves, cell numbers, the
/// scale bar, with a note saying why the view leaves something out.

#include <QWidget>

#include "model/Fields.h"
#include "render/DisplayOptions.h"

class QCheckBox;
class QComboBox;
class QLabel;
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
  /// (and, for the Fiedler vector, the contour lines) are offered only then. A choice whose data are gone
  /// (the parts after an undo, the solution after another file) shows as Uniform, as the view draws it,
  /// and comes back when its data do (a redo), unless another choice was made meanwhile.
  void setPartitionAvailable(bool parts, bool fiedler);
  /// The bisection "Fiedler vector" stands for (the Partition panel's choice).
  void setFiedlerBisection(int node);
  bool contoursOn() const;
  int contourLevels() const;
  void setContours(bool on, int levels);
  DisplayOptions options() const;
  void setOptions(const DisplayOptions& options);
  /// The view's note (why edges or cell numbers are not drawn).
  void setNote(const QString& note);

 signals:
  void colourByChanged(const harley::ui::ColourBy& choice);
  void contoursChanged(bool on, int levels);
  void optionsChanged(const harley::ui::DisplayOptions& options);

 private:
  QComboBox* colour_;
  QCheckBox* contours_;
  QSpinBox* levels_;
  QComboBox* edges_;
  QCheckBox *vertices_, *curves_, *markers_, *cellNumbers_, *scaleBar_;
  QLabel* note_;
  SolutionMeasureChoice measure_;
  int fiedlerBisection_ = 0;
  /// The list's entry chosen whose data are gone (shown as Uniform meanwhile); -1 for none.
  int waiting_ = -1;
  bool solution_ = false, parts_ = false, fiedler_ = false;
  void enableEntries();
};

}  // namespace harley::ui
