#include "model/Commands.h"

namespace harley::ui {

MeshChangeCommand::MeshChangeCommand(Document* document, MeshSnapshot after, const QString& text)
    : QUndoCommand(text), document_(document), before_(document->mesh()), after_(std::move(after)) {}

void MeshChangeCommand::undo() { document_->setMesh(before_); }

void MeshChangeCommand::redo() { document_->setMesh(after_); }

}  // namespace harley::ui
