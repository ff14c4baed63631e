#include "model/DeferredCopy.h"

namespace harley::ui {

DocumentCopy& DeferredCopy::get() {
  // Held while copying: the document, about to change, waits here for a worker's copy to end.
  const std::lock_guard lock(mutex_);
  if (!copy_) {
    copy_.emplace(document_->copy());
    document_ = nullptr;
  }
  return *copy_;
}

bool DeferredCopy::made() {
  const std::lock_guard lock(mutex_);
  return copy_.has_value();
}

}  // namespace harley::ui
