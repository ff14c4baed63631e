#pragma once
/// \file EditHistory.h
/// The engine's undo stack of edit steps (core/edit): push each successful edit's step, undo and redo in
/// order, with a limit on the number of steps that drops the oldest. A studio may use its own undo stack
/// instead, one command per EditStep; the rule is the same: steps are undone and redone in stack order.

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
