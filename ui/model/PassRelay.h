#pragma once
/// \file PassRelay.h
/// Hands refinement pass lines from the worker thread to a panel on the GUI thread in batches: the worker
/// appends under a lock, and at most one delivery is queued at a time, so a run of thousands of passes
/// costs the GUI thread one table update per turn of its event loop instead of one per pass.

#include <QMetaObject>
#include <QObject>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "refine/Refinement.h"

namespace harley::ui {

class PassRelay {
 public:
  /// `deliver` runs on `receiver`'s thread with the passes gathered since the last delivery, in order. The
  /// receiver must outlive the run (the window's panels do: its EngineJob waits for its worker first).
  PassRelay(QObject* receiver, std::function<void(const std::vector<RefinementPass>&)> deliver)
      : state_(std::make_shared<State>()) {
    state_->receiver = receiver;
    state_->deliver = std::move(deliver);
  }
  /// Called on the worker thread for each pass.
  void operator()(const RefinementPass& pass) const {
    std::shared_ptr<State> state = state_;
    {
      const std::lock_guard<std::mutex> lock(state->mutex);
      state->pending.push_back(pass);
      if (state->queued) return;
      state->queued = true;
    }
    QMetaObject::invokeMethod(
        state->receiver,
        [state] {
          std::vector<RefinementPass> batch;
          {
            const std::lock_guard<std::mutex> lock(state->mutex);
            batch.swap(state->pending);
            state->queued = false;
          }
          if (!batch.empty()) state->deliver(batch);
        },
        Qt::QueuedConnection);
  }

 private:
  struct State {
    QObject* receiver = nullptr;
    std::function<void(const std::vector<RefinementPass>&)> deliver;
    std::mutex mutex;
    std::vector<RefinementPass> pending;
    bool queued = false;
  };
  std::shared_ptr<State> state_;
};

}  // namespace harley::ui
