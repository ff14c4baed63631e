#include "model/DisplaySettings.h"

namespace harley::ui {

void DisplaySettings::setOptions(const DisplayOptions& options) {
  if (options == options_) return;
  options_ = options;
  emit optionsChanged(options_);
}

bool DisplaySettings::sameColouring(const ColourBy& a, const ColourBy& b) {
  if (a.kind != b.kind) return false;
  switch (a.kind) {
    case ColourBy::Kind::Quality:
      return a.quality == b.quality;
    case ColourBy::Kind::Flow:
      return a.flow == b.flow;
    case ColourBy::Kind::Measure:
      return a.measure.ival == b.measure.ival && a.measure.power == b.measure.power;
    case ColourBy::Kind::Fiedler:
      return a.bisection == b.bisection;
    case ColourBy::Kind::Size:
    case ColourBy::Kind::Uniform:
    case ColourBy::Kind::Part:
      break;
  }
  return true;
}

void DisplaySettings::setColourBy(const ColourBy& colour) {
  if (sameColouring(colour, colourBy_)) return;
  colourBy_ = colour;
  colourBy_.sizeField = colour.kind == ColourBy::Kind::Size ? sizeField_ : nullptr;
  emit colourByChanged(colourBy_);
}

void DisplaySettings::setSizeField(std::shared_ptr<const SizeField> field) {
  sizeField_ = std::move(field);
  if (colourBy_.kind != ColourBy::Kind::Size || colourBy_.sizeField == sizeField_) return;
  colourBy_.sizeField = sizeField_;
  emit colourByChanged(colourBy_);
}

void DisplaySettings::setContours(bool on, int levels) {
  if (on == contoursOn_ && levels == contourLevels_) return;
  contoursOn_ = on;
  contourLevels_ = levels;
  emit contoursChanged(on, levels);
}

void DisplaySettings::setMarkWorst(bool on) {
  if (on == markWorst_) return;
  markWorst_ = on;
  emit markWorstChanged(on);
}

void DisplaySettings::setQuality(const QualityChoice& choice) {
  if (choice == quality_) return;
  quality_ = choice;
  emit qualityChanged(quality_);
}

}  // namespace harley::ui
