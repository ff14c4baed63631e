#pragma once
/// \file Progress.h
/// The progress/cancel observer that every long operation accepts. The studio implements it to drive a
/// progress bar and a Cancel button from a worker thread; the CLI implements it to print the manual's passes.

#include <cstddef>
#include <string_view>

#include "util/Errors.h"

namespace harley {

class ProgressObserver {
 public:
  virtual ~ProgressObserver() = default;
  /// Called from the working thread every so often (not for every item): `done` of `total` units of the
  /// named stage are finished. `total` may be 0 when unknown.
  virtual void progress(std::string_view stage, std::size_t done, std::size_t total) = 0;
  /// Polled by the working thread together with progress(); returning true makes the operation stop at
  /// the next safe point by throwing OperationCancelled.
  virtual bool cancelRequested() const { return false; }
};

/// Reports at most every `stride` items and checks for cancellation at the same time, so that hot loops pay
/// one counter compare per item.
class ProgressTicker {
 public:
  ProgressTicker(ProgressObserver* observer, std::string_view stage, std::size_t total,
                 std::size_t stride = 1u << 14)
      : observer_(observer), stage_(stage), total_(total), stride_(stride), next_(stride) {}

  /// Call once per finished item with the running count; throws OperationCancelled when asked to.
  void tick(std::size_t done) {
    if (done >= next_) report(done);
  }
  void finish() {
    if (observer_) observer_->progress(stage_, total_, total_);
  }

 private:
  void report(std::size_t done) {
    next_ = done + stride_;
    if (!observer_) return;
    observer_->progress(stage_, done, total_);
    if (observer_->cancelRequested()) throw OperationCancelled();
  }
  ProgressObserver* observer_;
  std::string_view stage_;
  std::size_t total_;
  std::size_t stride_;
  std::size_t next_;
};

}  // namespace harley
