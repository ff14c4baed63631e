#include "model/BackgroundTask.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QThread>

namespace harley::ui {

BackgroundTask::BackgroundTask(QObject* parent) : QObject(parent) {}

BackgroundTask::~BackgroundTask() { finish(); }

void BackgroundTask::run(Work work) {
  pending_ = std::move(work);
  if (thread_)
    stop_->store(true);  // its end starts the pending work
  else
    startPending();
}

void BackgroundTask::startPending() {
  Work work = std::move(pending_);
  pending_ = {};
  stop_ = std::make_shared<std::atomic<bool>>(false);
  result_ = std::make_shared<std::function<void()>>();
  thread_ = QThread::create([work = std::move(work), stop = stop_, result = result_] {
    // A failure of a statistic is no failure of the document: the panel just shows nothing new.
    try {
      *result = work(*stop);
    } catch (const std::exception&) {
      *result = {};
    }
  });
  // Which worker ended: a stale end (of one finish() already collected) must not end the one after it.
  const quint64 generation = ++generation_;
  connect(thread_, &QThread::finished, this, [this, generation] { threadEnded(generation); });
  thread_->start();
}

void BackgroundTask::threadEnded(quint64 generation) {
  if (!thread_ || generation != generation_) return;  // finish() already collected it
  thread_->deleteLater();
  thread_ = nullptr;
  const bool stopped = stop_->load();
  const std::function<void()> deliver = std::move(*result_);
  result_.reset();
  if (pending_) {
    startPending();
    return;
  }
  if (stopped || !deliver) return;
  deliver();
  emit delivered();
}

void BackgroundTask::finish() {
  pending_ = {};
  if (!thread_) return;
  stop_->store(true);
  thread_->wait();
  // Its finished() signal may still be queued (a disconnect does not recall it): threadEnded() ignores it
  // by its generation.
  disconnect(thread_, nullptr, this, nullptr);
  thread_->deleteLater();
  thread_ = nullptr;
  result_.reset();
}

void BackgroundTask::waitForResult() {
  // The worker's end arrives as a queued event: keep handling events until the newest request is done.
  while (isBusy()) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(1);
  }
}

}  // namespace harley::ui
