#pragma once
/// \file EditHistory.h
/// The engine's undo stack of edit steps (core/edit): push each successful edit's step, undo and redo in
/// order, with a limit on the number of steps that drops the oldest. The studio's document keeps its
/// history here (ui/model/Document.h), its QUndoStack being only the menus' face of it; the rule is that
/// steps are undone and redone in stack order.

#include <cstddef>
#include <deque>
#include <memory>

#include "edit/DomainEditor.h"
#include "edit/EditStep.h"

namespace harley {

class EditHistory {
 public:
  /// `limit`: the most steps kept (undoable and redoable together); 0 = no limit.
  explicit EditHistory(std::size_t limit = 100) : limit_(limit) {}

  /// Sets the limit; steps beyond it are dropped, the oldest undoable ones first, then the newest redoable.
  void setLimit(std::size_t limit);
  std::size_t limit() const { return limit_; }

  /// Records the step of a successful edit (ignores null: a refused edit, or one that changed nothing).
  /// The redoable steps are dropped, then the oldest while over the limit.
  void push(std::shared_ptr<EditStep> step);
  /// Pushes result.step when the edit succeeded; returns the result.
  const EditResult& record(const EditResult& result) {
    if (result.ok()) push(result.step);
    return result;
  }

  bool canUndo() const { return cursor_ > 0; }
  /// The step undo() or redo() would take next, or null.
  const EditStep* nextUndo() const { return canUndo() ? steps_[cursor_ - 1].get() : nullptr; }
  const EditStep* nextRedo() const { return canRedo() ? steps_[cursor_].get() : nullptr; }
  /// Drops the redoable steps (a change that is no step of this history was made on top of the applied
  /// ones, so they can no longer be redone).
  void discardRedo() { steps_.erase(steps_.begin() + static_cast<std::ptrdiff_t>(cursor_), steps_.end()); }
  bool canRedo() const { return cursor_ < steps_.size(); }
  std::size_t undoCount() const { return cursor_; }
  std::size_t redoCount() const { return steps_.size() - cursor_; }

  /// Undoes the newest applied step through `editor` (its domain and attributes). std::logic_error when
  /// there is none.
  EditResult undo(DomainEditor& editor);
  EditResult redo(DomainEditor& editor);
  void clear();

  /// Bytes the steps hold.
  std::size_t memoryBytes() const;

 private:
  void enforceLimit();

  std::size_t limit_;
  std::deque<std::shared_ptr<EditStep>> steps_;
  std::size_t cursor_ = 0;  // steps_[0, cursor_) are applied
};

}  // namespace harley
