#include "DisplayBinding.h"

#include "model/DisplaySettings.h"
#include "panels/DisplayPanel.h"
#include "panels/QualityPanel.h"

namespace harley::ui {

void bindDisplaySettings(DisplaySettings* store, DisplayPanel* display, QualityPanel* quality) {
  store->setOptions(display->options());
  store->setColourBy(display->colourBy());
  store->setContours(display->contoursOn(), display->contourLevels());
  store->setMarkWorst(quality->markWorst());
  // The store's setters say nothing when nothing changes, so a round trip ends after one step.
  QObject::connect(store, &DisplaySettings::optionsChanged, display, &DisplayPanel::setOptions);
  QObject::connect(display, &DisplayPanel::optionsChanged, store, &DisplaySettings::setOptions);
  QObject::connect(store, &DisplaySettings::colourByChanged, display, &DisplayPanel::setColourBy);
  QObject::connect(display, &DisplayPanel::colourByChanged, store, &DisplaySettings::setColourBy);
  QObject::connect(store, &DisplaySettings::contoursChanged, display, &DisplayPanel::setContours);
  QObject::connect(display, &DisplayPanel::contoursChanged, store, &DisplaySettings::setContours);
  QObject::connect(store, &DisplaySettings::markWorstChanged, quality, &QualityPanel::setMarkWorst);
}

}  // namespace harley::ui
