#include "model/Document.h"

#include <algorithm>

#include "model/PartitionState.h"

namespace harley::ui {

namespace {

// A partition belongs to the mesh it was made on.
MeshSnapshot withoutForeignPartition(MeshSnapshot mesh) {
  if (mesh.partition && mesh.partition->mesh != mesh.mesh) mesh.partition.reset();
  return mesh;
}

}  // namespace

Document::Document(QObject* parent) : QObject(parent) {}

void Document::replaceInput(PointInput input, const QString& path) {
  undoStack_.clear();
  ++revision_;
  undoStack_.setUndoLimit(undoLimit_);
  input_ = std::move(input);
  inputPath_ = path;
  mesh_ = {};
  emit changed();
  emit replaced();
}

void Document::replaceWithMesh(MeshSnapshot mesh, const QString& path) {
  undoStack_.clear();
  ++revision_;
  undoStack_.setUndoLimit(undoLimit_);
  input_ = {};
  inputPath_ = path;
  mesh_ = withoutForeignPartition(std::move(mesh));
  emit changed();
  emit replaced();
}

void Document::setMesh(MeshSnapshot mesh) {
  ++revision_;
  mesh_ = withoutForeignPartition(std::move(mesh));
  emit changed();
}

void Document::setEditedMesh(MeshSnapshot mesh, const EditChanges& changes) {
  mesh_ = std::move(mesh);
  editChanges_ = &changes;
  emit changed();
  editChanges_ = nullptr;
}

void Document::setUndoLimit(int limit) {
  undoLimit_ = std::max(0, limit);
  if (undoStack_.count() == 0) undoStack_.setUndoLimit(undoLimit_);
}

}  // namespace harley::ui
