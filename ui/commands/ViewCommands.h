#pragma once
/// \file ViewCommands.h
/// The commands of the view and the window, so the View menu's toggles, the Panels menu, the editing
/// tools' choice, Edit > Undo limit and Help > About are commands as every other action:
///   show edges|vertices|curves|cell-numbers|scale-bar on|off|auto   (auto: edges only)
///   box-zoom on|off          arms (or drops) the box zoom of the next drag
///   panel NAME on|off        shows or hides a dock (input, triangulate, quality, ..., console)
///   tool NAME                select, insert, delete, move, swap, box or lasso
///   clear-region             forgets the region the box or lasso tool selected
///   undo-limit N             how many steps Undo keeps (0: no limit)
///   about                    the About box
/// They run while an engine job runs (they change no mesh). The display's state is DisplaySettings'.

namespace harley::ui {

class CommandRegistry;
class MainWindow;

/// Registers them; the window's docks and editing tools must exist (the panel names are the docks').
void registerViewCommands(CommandRegistry& registry, MainWindow& window);

}  // namespace harley::ui
