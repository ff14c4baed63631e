#include "model/EngineJob.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QMetaObject>
#include <chrono>
#include <string>

#include "util/Errors.h"

namespace harley::ui {

// Forwards the engine's progress to the GUI thread as queued signals, and answers its cancellation polls
// from the shared flag. A report is forwarded when it starts a stage or ends one, else at most every
// kProgressInterval: each report repaints a progress bar, which costs the GUI thread a window's composition
// (tens of milliseconds with a software OpenGL), and a 10^6-cell grid's reader reports hundreds of times a
// second, which kept the GUI thread from answering for a second (issue 17).
class EngineJob::Observer : public ProgressObserver {
 public:
  static constexpr std::chrono::milliseconds kProgressInterval{100};

  Observer(EngineJob* job, std::shared_ptr<std::atomic<bool>> flag) : job_(job), flag_(std::move(flag)) {}
  void progress(std::string_view stage, std::size_t done, std::size_t total) override {
    const auto now = std::chrono::steady_clock::now();
    if (stage == lastStage_ && done < total && now - lastReport_ < kProgressInterval) return;
    lastStage_ = stage;
    lastReport_ = now;
    const QString name = QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size()));
    QMetaObject::invokeMethod(
        job_, [job = job_, name, done, total] { emit job->progress(name, done, total); },
        Qt::QueuedConnection);
  }
  bool cancelRequested() const override { return flag_->load(std::memory_order_relaxed); }

 private:
  EngineJob* job_;
  std::shared_ptr<std::atomic<bool>> flag_;
  // The last report forwarded (the observer lives on the worker: no other thread touches these).
  std::string lastStage_;
  std::chrono::steady_clock::time_point lastReport_;
};

// How the work ended: cancelled, failed (with the exception and its message) or done (neither).
struct EngineJob::Ending {
  bool cancelled = false;
  std::exception_ptr error;
  QString message;
};

EngineJob::EngineJob(QObject* parent) : QObject(parent) {}

EngineJob::~EngineJob() {
  cancel();
  worker_.drop();
}

bool EngineJob::startErased(const QString& title, std::function<void(ProgressObserver&)> work,
                            std::function<void()> done, std::function<void(const JobFailure&)> onFailure,
                            std::function<void()> onCancel) {
  if (worker_.isRunning()) return false;
  title_ = title;
  done_ = std::move(done);
  onFailure_ = std::move(onFailure);
  onCancel_ = std::move(onCancel);
  cancelFlag_ = std::make_shared<std::atomic<bool>>(false);
  auto flag = cancelFlag_;
  return worker_.start(
      [this, work = std::move(work), flag] {
        Ending ending;
        Observer observer(this, flag);
        try {
          work(observer);
        } catch (const OperationCancelled&) {
          ending.cancelled = true;
        } catch (const std::bad_alloc&) {
          ending.error = std::current_exception();
          ending.message = QStringLiteral("out of memory");
        } catch (const std::exception& e) {
          ending.error = std::current_exception();
          ending.message = QString::fromUtf8(e.what());
        }
        return ending;
      },
      [this](const Ending& ending) { deliver(ending); });
}

void EngineJob::cancel() {
  if (cancelFlag_) cancelFlag_->store(true);
}

void EngineJob::deliver(const Ending& ending) {
  // The handlers may start the next job: take them first.
  const auto done = std::move(done_);
  const auto onFailure = std::move(onFailure_);
  const auto onCancel = std::move(onCancel_);
  done_ = {};
  onFailure_ = {};
  onCancel_ = {};
  const QString title = title_;
  if (ending.cancelled) {
    if (onCancel) onCancel();
    emit cancelled(title);
  } else if (ending.error) {
    const JobFailure failure{ending.message, ending.error};
    if (onFailure) onFailure(failure);
    emit failed(title, failure.message);
  } else {
    if (done) done();
    emit finished(title);
  }
}

void EngineJob::waitForOutcome() {
  if (!worker_.isRunning()) return;
  QEventLoop loop;
  connect(this, &EngineJob::finished, &loop, &QEventLoop::quit);
  connect(this, &EngineJob::failed, &loop, &QEventLoop::quit);
  connect(this, &EngineJob::cancelled, &loop, &QEventLoop::quit);
  loop.exec();
}

}  // namespace harley::ui
