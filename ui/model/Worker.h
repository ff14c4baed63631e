#pragma once
/// \file Worker.h
/// The studio's one glue to Qt's background threads, shared by EngineJob, BackgroundTask and Autosave: a
/// worker of the owner's own (a QThreadPool of one thread, so its work never waits behind another owner's)
/// on which QtConcurrent::run runs one piece of work at a time, and a QFutureWatcher per run that hands the
/// work's typed result to the owner's thread, in its event loop. Each run has a generation: the end of a run
/// that drop() collected (or waitForEnd() delivered already) is ignored when its queued signal arrives, since
/// a queued end cannot be recalled, so a stale result never lands.
///
/// The work catches its own exceptions (an owner turns them into its own outcome): one that escapes would be
/// rethrown on the owner's thread when the result is taken.

#include <QFutureWatcher>
#include <QObject>
#include <QThread>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>
#include <functional>
#include <type_traits>
#include <utility>

namespace harley::ui {

class Worker : public QObject {
 public:
  explicit Worker(QThread::Priority priority = QThread::InheritPriority, QObject* parent = nullptr);
  /// Waits for the running work; its result is dropped.
  ~Worker() override;

  /// Runs `work()` on the worker unless a run is under way (then returns false). When it has returned,
  /// `ended(result)` (or `ended()` for work returning void) is called on this object's thread, unless
  /// drop() or waitForEnd() came first.
  template <class Work, class Ended>
  bool start(Work work, Ended ended) {
    using Result = std::invoke_result_t<Work&>;
    if (watcher_) return false;
    auto* watcher = new QFutureWatcher<Result>(this);
    deliver_ = [watcher, ended = std::move(ended)]() mutable {
      if constexpr (std::is_void_v<Result>) {
        watcher->waitForFinished();  // rethrows an exception the work let out
        ended();
      } else {
        ended(watcher->future().takeResult());
      }
    };
    const quint64 generation = ++generation_;
    connect(watcher, &QFutureWatcherBase::finished, this, [this, generation] { end(generation, true); });
    watcher_ = watcher;
    watcher->setFuture(QtConcurrent::run(&pool_, std::move(work)));
    return true;
  }

  /// True from start() until the run's result is delivered or dropped (a run that has returned but whose
  /// queued end has not arrived yet is still running).
  bool isRunning() const { return watcher_ != nullptr; }
  /// Blocks until the running work has returned, then delivers its result now (before this returns).
  void waitForEnd();
  /// Blocks until the running work has returned, and drops its result.
  void drop();

 private:
  void end(quint64 generation, bool deliver);

  QThreadPool pool_;
  QFutureWatcherBase* watcher_ = nullptr;  ///< the run under way
  std::function<void()> deliver_;          ///< takes its result and hands it to its `ended`
  quint64 generation_ = 0;                 ///< counts the runs started
};

}  // namespace harley::ui
