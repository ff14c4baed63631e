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
  store->setQuality(quality->choice());
  // The store's setters say nothing when nothing changes, and the panel is set only when it shows
  // something else (its setters announce every call, and the view redraws on each), so a change from
  // either side reaches the view once.
  QObject::connect(store, &DisplaySettings::optionsChanged, display, [display](const DisplayOptions& o) {
    if (!(display->options() == o)) display->setOptions(o);
  });
  QObject::connect(display, &DisplayPanel::optionsChanged, store, &DisplaySettings::setOptions);
  QObject::connect(store, &DisplaySettings::colourByChanged, display, [display](const ColourBy& c) {
    if (!DisplaySettings::sameColouring(display->colourBy(), c)) display->setColourBy(c);
  });
  QObject::connect(display, &DisplayPanel::colourByChanged, store, &DisplaySettings::setColourBy);
  QObject::connect(store, &DisplaySettings::contoursChanged, display, [display](bool on, int levels) {
    if (display->contoursOn() != on || display->contourLevels() != levels) display->setContours(on, levels);
  });
  QObject::connect(display, &DisplayPanel::contoursChanged, store, &DisplaySettings::setContours);
  QObject::connect(store, &DisplaySettings::markWorstChanged, quality, [quality](bool on) {
    if (quality->markWorst() != on) quality->setMarkWorst(on);
  });
  // The panel announces its choice with every threshold change (a new measure, the box, the value).
  QObject::connect(quality, &QualityPanel::thresholdChanged, store,
                   [store, quality] { store->setQuality(quality->choice()); });
  QObject::connect(store, &DisplaySettings::qualityChanged, quality, [quality](const QualityChoice& c) {
    if (quality->choice() == c) return;
    {
      // A new measure resets the value to its default: the panel speaks once, with the whole choice.
      const QSignalBlocker quiet(quality);
      quality->setMeasure(c.measure);
    }
    quality->setThreshold(c.thresholdOn, c.below);
  });
}

}  // namespace harley::ui
