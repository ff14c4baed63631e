#pragma once
/// \file ExportDialog.h
/// The export dialogs' file name: the input's base name with the export's extension, in the folder last
/// exported to (else the input's folder), never a file that is there already (the input's own above all),
/// and the extension added when the user typed a name without one.

#include <QString>

class QWidget;

namespace harley::ui {

/// `base name of inputPath`.`extension` in `folder` (the input's own folder when `folder` is empty, the
/// current folder when both are); "mesh" when there is no input name. A name no file has yet: when that
/// file exists (the input itself, exported to its own format), `base-2.extension`, `base-3...`.
QString suggestedExportPath(const QString& inputPath, const QString& folder, const QString& extension);
/// `path` with ".extension" added when its file name has no extension of its own.
QString withExtension(const QString& path, const QString& extension);
/// The folder of the last export (kept in the settings), empty before the first.
QString lastExportFolder();

/// Asks for the file to export to (a save dialog titled `title` with `filter`), suggesting the input's name
/// with `extension`; returns the chosen path with the extension added when none was typed, or an empty
/// string when the user cancelled. Remembers the folder for the next export.
QString askExportPath(QWidget* parent, const QString& title, const QString& filter, const QString& extension,
                      const QString& inputPath);

}  // namespace harley::ui
