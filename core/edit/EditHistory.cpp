#include "edit/EditHistory.h"

#include <stdexcept>

namespace harley {

void EditHistory::setLimit(std::size_t limit) {
  limit_ = limit;
  enforceLimit();
}

void EditHistory::enforceLimit() {
  if (limit_ == 0) return;
  while (steps_.size() > limit_ && cursor_ > 0) {
    steps_.pop_front();
    --cursor_;
  }
  while (steps_.size() > limit_) steps_.pop_back();
}

void EditHistory::push(std::shared_ptr<EditStep> step) {
  if (!step) return;
  if (!step->applied()) throw std::logic_error("edit history: a pushed step must be applied");
  steps_.erase(steps_.begin() + static_cast<std::ptrdiff_t>(cursor_), steps_.end());
  steps_.push_back(std::move(step));
  ++cursor_;
  enforceLimit();
}

EditResult EditHistory::undo(DomainEditor& editor) {
  if (!canUndo()) throw std::logic_error("edit history: nothing to undo");
  EditResult r = editor.undo(*steps_[cursor_ - 1]);
  --cursor_;
  return r;
}

EditResult EditHistory::redo(DomainEditor& editor) {
  if (!canRedo()) throw std::logic_error("edit history: nothing to redo");
  EditResult r = editor.redo(*steps_[cursor_]);
  ++cursor_;
  return r;
}

void EditHistory::clear() {
  steps_.clear();
  cursor_ = 0;
}

std::size_t EditHistory::memoryBytes() const {
  std::size_t bytes = sizeof(EditHistory);
  for (const auto& s : steps_) bytes += s->memoryBytes();
  return bytes;
}

}  // namespace harley
