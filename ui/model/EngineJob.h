#pragma once
/// \file EngineJob.h
/// Runs one long engine operation on a worker thread so the window stays responsive: progress comes back as
/// queued signals, Cancel sets a flag the engine polls through its ProgressObserver, and the result (or the
/// error message, or the cancellation) is delivered on the GUI thread.

#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>

#include "mesh/Mesh.h"
#include "model/Document.h"
#include "util/Progress.h"

class QThread;

namespace harley::ui {

class EngineJob : public QObject {
  Q_OBJECT
 public:
  /// The work: runs on the worker thread, reports through the observer, returns the new mesh or throws.
  using Work = std::function<MeshSnapshot(ProgressObserver&)>;

  explicit EngineJob(QObject* parent = nullptr);
  ~EngineJob() override;

  /// Starts `work` unless a job is already running (then returns false).
  bool start(const QString& title, Work work);
  /// Asks the running work to stop at its next safe point; finished() is not emitted then, cancelled() is.
  void cancel();
  bool isRunning() const { return thread_ != nullptr; }
  /// Blocks until the running job has delivered its outcome (for batch mode and tests).
  void waitForOutcome();

 signals:
  void progress(const QString& stage, qulonglong done, qulonglong total);
  void finished(const QString& title, const harley::ui::MeshSnapshot& result);
  void failed(const QString& title, const QString& message);
  void cancelled(const QString& title);

 private:
  class Observer;
  void deliver();

  QThread* thread_ = nullptr;
  std::shared_ptr<std::atomic<bool>> cancelFlag_;
  QString title_;
  // Written by the worker, read on the GUI thread after the thread finished.
  MeshSnapshot result_;
  QString error_;
  bool wasCancelled_ = false;
};

}  // namespace harley::ui
