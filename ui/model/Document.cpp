#include "model/Document.h"

namespace harley::ui {

Document::Document(QObject* parent) : QObject(parent) {}

void Document::replaceInput(PointInput input, const QString& path) {
  undoStack_.clear();
  input_ = std::move(input);
  inputPath_ = path;
  mesh_ = {};
  emit changed();
  emit replaced();
}

void Document::replaceWithMesh(MeshSnapshot mesh, const QString& path) {
  undoStack_.clear();
  input_ = {};
  inputPath_ = path;
  mesh_ = std::move(mesh);
  emit changed();
  emit replaced();
}

void Document::setMesh(MeshSnapshot mesh) {
  mesh_ = std::move(mesh);
  emit changed();
}

}  // namespace harley::ui
