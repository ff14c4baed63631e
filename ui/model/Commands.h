#pragma once
/// \file Commands.h
/// Undo commands: a thin Qt face over the engine's operations. Every mesh-changing operation runs in the
/// engine (off the GUI thread), and its result enters the document through one MeshChangeCommand, which
/// keeps the meshes before and after; undo and redo swap them.

#include <QUndoCommand>

#include "model/Document.h"

namespace harley::ui {

class MeshChangeCommand : public QUndoCommand {
 public:
  MeshChangeCommand(Document* document, MeshSnapshot after, const QString& text);
  void undo() override;
  void redo() override;

 private:
  Document* document_;
  MeshSnapshot before_;
  MeshSnapshot after_;
};

}  // namespace harley::ui
