#pragma once
/// \file UnsavedChanges.h
/// The question asked before a mesh that has changed since it was last exported would be lost (opening
/// another file by any way, quitting): Export, Discard or Cancel. Export runs the grid export dialog; an
/// export that is cancelled or fails counts as Cancel. Batch mode never asks (the caller does not call).

#include <QString>
#include <functional>

class QWidget;

namespace harley::ui {

class Document;

/// Asks when `document` has unexported changes; `question` says what would happen ("Open another file
/// anyway?"). `exportMesh` runs the export dialog and tells whether the mesh was written. Returns true when
/// the caller may go on (nothing to lose, exported, or discarded), false when it must stop.
bool mayLoseMesh(QWidget* parent, const Document& document, const QString& question,
                 const std::function<bool()>& exportMesh);

}  // namespace harley::ui
