#include "model/Worker.h"

namespace harley::ui {

Worker::Worker(QThread::Priority priority, QObject* parent) : QObject(parent) {
  pool_.setMaxThreadCount(1);
  pool_.setThreadPriority(priority);
}

Worker::~Worker() { drop(); }

void Worker::waitForEnd() {
  if (!watcher_) return;
  watcher_->waitForFinished();
  end(generation_, true);
}

void Worker::drop() {
  if (!watcher_) return;
  watcher_->waitForFinished();
  end(generation_, false);
}

void Worker::end(quint64 generation, bool deliver) {
  // A stale end: its run was collected by drop() or waitForEnd() already.
  if (generation != generation_ || !watcher_) return;
  watcher_->deleteLater();
  watcher_ = nullptr;
  // `deliver` may start the next run: take it first.
  std::function<void()> handOver = std::move(deliver_);
  deliver_ = {};
  if (deliver) handOver();
}

}  // namespace harley::ui
