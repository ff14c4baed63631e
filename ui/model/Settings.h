#pragma once
/// \file Settings.h
/// What the studio remembers between sessions, in QSettings (on Linux ~/.config/HARLEY Studio/HARLEY
/// Studio.conf): the main window's geometry and its docks' layout, the last folder of each file dialog,
/// the autosave interval and the operations' settings. The recent files are kept there too (MainWindow, key
/// "recentFiles").

#include <QString>

class QMainWindow;

namespace harley::ui {
class OperationSettings;
}

namespace harley::ui::settings {

/// The folder the file dialog `dialog` ("points", "grid", "solution", "export", ...) showed last; the
/// user's home folder the first time.
QString lastFolder(const QString& dialog);
/// Where an open dialog starts: the folder of `openFile` (the document's file) when there is one that
/// exists, else the dialog's last folder.
QString startFolder(const QString& dialog, const QString& openFile);
/// Whether a folder is remembered for `dialog` (one that still exists).
bool hasFolder(const QString& dialog);
/// Remembers the folder of `chosenPath` (a file the user picked in the dialog `dialog`); an empty path
/// (the dialog was cancelled) changes nothing.
void rememberFolder(const QString& dialog, const QString& chosenPath);

/// Stores the window's geometry (saveGeometry) and its toolbars' and docks' layout (saveState).
void saveWindow(const QMainWindow& window);
/// Restores what saveWindow stored; false (and the window left as it is) when nothing was stored or the
/// stored layout does not fit this version's docks.
bool restoreWindow(QMainWindow& window);

/// Minutes between autosaves of a changed document (default 3; 0 turns autosave off).
int autosaveMinutes();
void setAutosaveMinutes(int minutes);

/// Stores each operation's settings (group "operations", a key per operation holding its JSON object).
void saveOperationSettings(const OperationSettings& settings);
/// Sets them to what saveOperationSettings stored (defaults where nothing was); false when nothing was.
bool restoreOperationSettings(OperationSettings& settings);

}  // namespace harley::ui::settings
