#pragma once
/// \file DisplayBinding.h
/// Binds the Display and Quality panels (its measure and threshold, its outline of the worst cells) to the
/// display settings (model/DisplaySettings.h): a change of the
/// store (a command) is shown by the panels, an edit of a panel's control is written into the store; the
/// view follows the Display panel's signals as before. The store starts from the panels' first state.

namespace harley::ui {

class DisplayPanel;
class DisplaySettings;
class QualityPanel;

void bindDisplaySettings(DisplaySettings* store, DisplayPanel* display, QualityPanel* quality);

}  // namespace harley::ui
