#pragma once
/// \file HelpCommands.h
/// The Help menu's windows as commands: `user-guide` (docs/user-guide.md as installed, in a read-only
/// window with its Markdown rendered) and `command-reference` (every registered command's syntax and help,
/// made from the registry when it opens). Each window is made once and raised again.

namespace harley::ui {

class CommandRegistry;
class MainWindow;

void registerHelpCommands(CommandRegistry& registry, MainWindow& window);

}  // namespace harley::ui
