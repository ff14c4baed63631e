#pragma once
/// \file BackgroundTask.h
/// A panel's own computation off the GUI thread (the Quality panel's statistics of a large mesh): one
/// worker at a time, the newest request wins, and a result reaches the GUI thread only when no newer
/// request or finish() came after it. Unlike an EngineJob it is no operation of the document: it blocks
/// nothing and has no progress; it only reads a snapshot, so whoever is about to change that snapshot in
/// place calls finish() first (Document::aboutToChange: readsInPlace()). The worker is a model/Worker
/// (QtConcurrent::run on a thread of its own), whose generations drop the end of a worker that finish()
/// collected.

#include <QObject>
#include <atomic>
#include <functional>
#include <memory>

#include "model/Worker.h"

namespace harley::ui {

class Document;  // model/Document.h

class BackgroundTask : public QObject {
  Q_OBJECT
 public:
  /// Runs on the worker; returns what to do with the result on the GUI thread. It may poll `stop` and return
  /// early (its result is then dropped anyway).
  using Work = std::function<std::function<void()>(const std::atomic<bool>& stop)>;

  explicit BackgroundTask(QObject* parent = nullptr);
  ~BackgroundTask() override;

  /// Starts `work` now, or when the running one ends (which is then told to stop and its result dropped).
  void run(Work work);
  /// Drops every result not yet delivered and waits for the running work to end.
  void finish();
  /// For work that reads `document` in place: finish() on its aboutToChange() (directly, before the write),
  /// and when that change is abandoned (Document::changeAbandoned: the document is as it was), `again()`
  /// if finish() dropped a request then, so that the result dropped is asked for again. A change that
  /// happens is the owner's to follow (Document::changed).
  void readsInPlace(const Document& document, std::function<void()> again);
  /// True while a request has not been delivered or dropped.
  bool isBusy() const { return worker_.isRunning() || static_cast<bool>(pending_); }
  /// Blocks (running the event loop) until the newest request is delivered (for tests).
  void waitForResult();
  /// Blocks without running the event loop until the newest request has run, and delivers its result now
  /// (the mesh view's scene before a screenshot).
  void deliverNow();

 signals:
  /// A result was delivered (after its GUI-thread part ran).
  void delivered();

 private:
  void startPending();
  void ended(bool stopped, std::function<void()> deliver);

  Worker worker_;
  std::shared_ptr<std::atomic<bool>> stop_;  ///< the running work's
  Work pending_;
  bool droppedForChange_ = false;  ///< the document's last aboutToChange() dropped a request
};

}  // namespace harley::ui
