#pragma once
/// \file ViewActions.h
/// The View menu's display toggles: checkable actions mirroring the Display panel's options (one state, the
/// panel's; the actions follow it), the box zoom, and the automatic edges' state shown on "Show edges".

class QMenu;

namespace harley::ui {

class DisplayPanel;
class MeshView;

/// Adds the toggles to `menu` and keeps them and `panel` in step; `view` shows them.
void addDisplayActions(QMenu* menu, DisplayPanel* panel, MeshView* view);

}  // namespace harley::ui
