#pragma once
/// \file ViewActions.h
/// The View menu's display toggles: checkable actions that run the `show ITEM on|off` and `box-zoom on|off`
/// commands (commands/ViewCommands.h) and follow the display settings (one state, the store's; the
/// Display panel follows it too), and the automatic edges' state shown on "Show edges".

#include "commands/ActionBinding.h"

class QMenu;

namespace harley::ui {

class DisplaySettings;
class MeshView;

/// Adds the toggles to `menu`, each running its command through `run`, and keeps them in step with
/// `display` and `view`.
void addDisplayActions(QMenu* menu, DisplaySettings* display, MeshView* view, const RunCommand& run);

}  // namespace harley::ui
