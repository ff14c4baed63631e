#include "model/BackgroundTask.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QThread>
#include <utility>

#include "model/Document.h"

namespace harley::ui {

BackgroundTask::BackgroundTask(QObject* parent) : QObject(parent) {}

BackgroundTask::~BackgroundTask() { finish(); }

void BackgroundTask::run(Work work) {
  pending_ = std::move(work);
  if (worker_.isRunning())
    stop_->store(true);  // its end starts the pending work
  else
    startPending();
}

void BackgroundTask::startPending() {
  Work work = std::move(pending_);
  pending_ = {};
  stop_ = std::make_shared<std::atomic<bool>>(false);
  worker_.start(
      [work = std::move(work), stop = stop_]() -> std::function<void()> {
        // A failure of a statistic is no failure of the document: the panel just shows nothing new.
        try {
          return work(*stop);
        } catch (const std::exception&) {
          return {};
        }
      },
      [this, stop = stop_](std::function<void()> deliver) { ended(stop->load(), std::move(deliver)); });
}

void BackgroundTask::ended(bool stopped, std::function<void()> deliver) {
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
  if (!worker_.isRunning()) return;
  stop_->store(true);
  // Its end may still be queued (it cannot be recalled): the worker ignores it by its generation.
  worker_.drop();
}

void BackgroundTask::readsInPlace(const Document& document, std::function<void()> again) {
  connect(
      &document, &Document::aboutToChange, this,
      [this] {
        droppedForChange_ = isBusy();
        finish();
      },
      Qt::DirectConnection);
  connect(
      &document, &Document::changeAbandoned, this,
      [this, again = std::move(again)] {
        if (std::exchange(droppedForChange_, false)) again();
      },
      Qt::DirectConnection);
}

void BackgroundTask::deliverNow() {
  // Each end delivers, or starts the pending request (which the next pass waits for).
  while (worker_.isRunning()) worker_.waitForEnd();
}

void BackgroundTask::waitForResult() {
  // The worker's end arrives as a queued event: keep handling events until the newest request is done.
  while (isBusy()) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(1);
  }
}

}  // namespace harley::ui
