#pragma once
/// \file PanelsMenu.h
/// View > Panels: a check item per dock of the window, so a closed dock can always be brought back. The
/// menu is filled each time it opens from the docks the window has then (docks added later by any part of
/// the studio appear without being registered).

class QMainWindow;
class QMenu;

namespace harley::ui {

/// Adds the Panels submenu to `parent`; its items are the docks' own toggleViewAction()s, by title.
QMenu* addPanelsMenu(QMainWindow* window, QMenu* parent);
/// Refills `menu` with the docks `window` has now (what opening the menu does).
void fillPanelsMenu(QMainWindow* window, QMenu* menu);

}  // namespace harley::ui
