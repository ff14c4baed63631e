#pragma once
/// \file UnsavedChanges.h
/// The question asked before a mesh that has changed since it was last exported would be lost (opening
/// another file by any way, quitting): Export, Discard or Cancel. Export runs the grid export dialog; an
/// export that is cancelled or fails counts as Cancel. Batch mode never asks (the caller does not call).
/// Whether an open may drop the changes at all is decideUnexportedChanges' answer, by the rule of whoever
/// opens (a person is asked; a script keeps them unless told to discard).

#include <QString>
#include <functional>

class QWidget;

namespace harley::ui {

class Document;

/// Who decides whether a document's unexported changes may be dropped (by opening another file).
enum class ChangesRule {
  Ask,      ///< someone at the window: Export, Discard or Cancel (mayLoseMesh)
  Keep,     ///< a script, with nobody to ask: they are never dropped
  Discard,  ///< told to drop them (`open --discard FILE`)
};

/// What came of it.
enum class ChangesVerdict {
  GoOn,       ///< nothing to lose, exported, or discarded: the document may be replaced
  Cancelled,  ///< the person asked chose Cancel (or cancelled the export, or it failed)
  Kept,       ///< the rule is Keep and there are unexported changes
};

/// The one decision before a document is replaced: `ask` puts the question (true: go on) and is called
/// only under Ask when there are unexported changes.
ChangesVerdict decideUnexportedChanges(const Document& document, ChangesRule rule,
                                       const std::function<bool()>& ask);

/// Asks when `document` has unexported changes; `question` says what would happen ("Open another file
/// anyway?"). `exportMesh` runs the export dialog and tells whether the mesh was written. Returns true when
/// the caller may go on (nothing to lose, exported, or discarded), false when it must stop.
bool mayLoseMesh(QWidget* parent, const Document& document, const QString& question,
                 const std::function<bool()>& exportMesh);

}  // namespace harley::ui
