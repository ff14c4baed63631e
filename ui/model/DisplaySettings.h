#pragma once
/// \file DisplaySettings.h
/// What the view shows, as one store the commands write and the controls follow: the display toggles
/// (render/DisplayOptions), the colouring, the contour levels, the Quality panel's measure and threshold
/// (QualityChoice, which the quality commands read) and the outline of its worst cells. The `show`,
/// `colour-by`, `contours` and `mark-worst` commands set it; the Display and Quality
/// panels and the View menu's toggles are bound to it (ui/DisplayBinding.h), so no command calls a panel's
/// setter and a change from any side reaches the others once (a setter that changes nothing says nothing).

#include <QObject>

#include "model/Fields.h"
#include "render/DisplayOptions.h"

namespace harley::ui {

/// The Quality panel's choice: the measure its histogram, report and threshold use, the threshold's value
/// (in the measure's units), and whether only the cells below it are shown.
struct QualityChoice {
  CellMeasure measure = CellMeasure::MinAngle;
  double below = 30.0;
  bool thresholdOn = false;
  bool operator==(const QualityChoice&) const = default;
};

class DisplaySettings : public QObject {
  Q_OBJECT
 public:
  explicit DisplaySettings(QObject* parent = nullptr) : QObject(parent) {}

  const DisplayOptions& options() const { return options_; }
  const ColourBy& colourBy() const { return colourBy_; }
  bool contoursOn() const { return contoursOn_; }
  int contourLevels() const { return contourLevels_; }
  bool markWorst() const { return markWorst_; }
  const QualityChoice& quality() const { return quality_; }

  void setOptions(const DisplayOptions& options);
  void setColourBy(const ColourBy& colour);
  void setContours(bool on, int levels);
  void setMarkWorst(bool on);
  void setQuality(const QualityChoice& choice);
  /// The size field the colouring by size draws (the window builds it from the size settings): kept here,
  /// and in colourBy() whenever it colours by size (colourByChanged when that changes what is drawn).
  void setSizeField(std::shared_ptr<const SizeField> field);

  /// Whether two colourings show the same thing (a measure's choice and a bisection included; for the size
  /// field, the kind alone: its field is the store's).
  static bool sameColouring(const ColourBy& a, const ColourBy& b);

 signals:
  void optionsChanged(const harley::ui::DisplayOptions& options);
  void colourByChanged(const harley::ui::ColourBy& colour);
  void contoursChanged(bool on, int levels);
  void markWorstChanged(bool on);
  void qualityChanged(const harley::ui::QualityChoice& choice);

 private:
  DisplayOptions options_;
  ColourBy colourBy_;
  std::shared_ptr<const SizeField> sizeField_;
  bool contoursOn_ = false;
  int contourLevels_ = 10;
  bool markWorst_ = false;
  QualityChoice quality_;
};

}  // namespace harley::ui
