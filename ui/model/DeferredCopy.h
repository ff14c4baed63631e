#pragma once
/// \file DeferredCopy.h
/// A worker's own copy of the document, made by the worker (docs/dev/architecture.md, "Readers and
/// workers"): copying a 10^6-cell domain takes longer than the GUI thread may stall, so a job's start takes
/// a DeferredCopy (Document::deferredCopy) and its work calls get() first. The copy is always of the
/// document as it was when the DeferredCopy was made: before the document writes anything it emits
/// aboutToChange, and then it makes every deferred copy not made yet on the GUI thread (waiting for one a
/// worker is making), so no worker reads the document while it changes. Usually nothing changes before the
/// worker starts (the studio is busy and refuses edits while a job runs) and the GUI thread pays nothing.

#include <memory>
#include <mutex>
#include <optional>

#include "model/Document.h"

namespace harley::ui {

class DeferredCopy {
 public:
  explicit DeferredCopy(const Document& document) : document_(&document) {}
  DeferredCopy(const DeferredCopy&) = delete;
  DeferredCopy& operator=(const DeferredCopy&) = delete;

  /// The copy, made now on the first call (on whichever thread), the same object on every later one. The
  /// holder may change it (a region edit's worker edits its copy).
  DocumentCopy& get();
  /// Whether the copy was made (for tests: a job's start leaves it to the worker).
  bool made();

 private:
  std::mutex mutex_;
  const Document* document_;  ///< read only until the copy is made (the document makes it before it dies)
  std::optional<DocumentCopy> copy_;
};

}  // namespace harley::ui
