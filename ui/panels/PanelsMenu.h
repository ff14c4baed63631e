#pragma once
/// \file PanelsMenu.h
/// View > Panels: a check item per dock of the window, so a closed dock can always be brought back. The
/// menu is filled each time it opens from the docks the window has then (docks added later by any part of
/// the studio appear without being registered). Each item runs the `panel NAME on|off` command
/// (commands/ViewCommands.h), NAME the dock's object name without its "Dock" (inputDock: input), and so
/// does a dock's own close button (routeDockCloses), so the console and the log show it as every command.

#include <QString>

#include "commands/ActionBinding.h"

class QDockWidget;
class QMainWindow;
class QMenu;

namespace harley::ui {

/// Adds the Panels submenu to `parent`; its items run `panel NAME on|off` through `run`, by title.
QMenu* addPanelsMenu(QMainWindow* window, QMenu* parent, const RunCommand& run);
/// Refills `menu` with the docks `window` has now (what opening the menu does).
void fillPanelsMenu(QMainWindow* window, QMenu* menu, const RunCommand& run);
/// The name the `panel` command knows a dock by (empty for a dock without an object name).
QString dockCommandName(const QDockWidget* dock);
/// Makes the close button of each dock `window` has now run `panel NAME off` through `run` instead of
/// hiding the dock by itself (filling the menu does it for docks added later).
void routeDockCloses(QMainWindow* window, const RunCommand& run);
/// A checkable action that runs `panel NAME on|off` for `dock` and follows its visibility.
QAction* panelToggleAction(QDockWidget* dock, const RunCommand& run, QObject* parent);

}  // namespace harley::ui
