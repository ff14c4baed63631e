#pragma once
/// \file EngineJob.h
/// Runs one long engine operation on a worker thread (model/Worker.h: QtConcurrent::run on a thread of the
/// job's own) so the window stays responsive: progress comes back as queued signals, Cancel sets a flag the
/// engine polls through its ProgressObserver, and the outcome is delivered on the GUI thread to the handlers
/// of the operation that started the job.
///
/// Outcomes are typed: the work returns a value of its operation's own outcome type (MeshOutcome,
/// AdaptOutcome, ... a later operation adds its own) and the operation's handler receives exactly that type.
/// A failure carries the engine's exception itself (JobFailure::error), so a handler asks for the type it
/// knows (a CurveError's curve and point, say) instead of reading the message. Nothing is routed by the job's
/// title.

#include <QObject>
#include <QString>
#include <atomic>
#include <exception>
#include <functional>
#include <memory>

#include "model/Document.h"
#include "model/Worker.h"
#include "refine/Refinement.h"
#include "util/Progress.h"

namespace harley::ui {

/// A new mesh (triangulation, refinement, smoothing; with its solution when the document has one).
struct MeshOutcome {
  DocumentCopy snapshot;
};

/// One adaptation cycle: the adapted mesh with its solution, and the refinement's report.
struct AdaptOutcome {
  DocumentCopy snapshot;
  RefinementReport report;
  std::size_t cellsBefore = 0;
  std::size_t maxCells = 0;  ///< the cycle's cell limit (0 = none)
};

/// A partition of the mesh the job started on (model/PartitionState.h).
struct PartitionOutcome {
  std::shared_ptr<const PartitionState> state;
};

/// A file written by an export (model/ExportPlan.h).
struct ExportOutcome {
  QString path;
};

/// Why a job failed: the message as the user sees it, and the exception the work threw.
struct JobFailure {
  QString message;
  std::exception_ptr error;
};

class EngineJob : public QObject {
  Q_OBJECT
 public:
  explicit EngineJob(QObject* parent = nullptr);
  ~EngineJob() override;

  /// Starts `work` on a worker thread unless a job is already running (then returns false). On the GUI
  /// thread afterwards exactly one of `done` (with the work's result), `onFailure` and `onCancel` is called
  /// (those given), then the matching signal is emitted.
  template <class Outcome>
  bool start(const QString& title, std::function<Outcome(ProgressObserver&)> work,
             std::function<void(Outcome&)> done, std::function<void(const JobFailure&)> onFailure = {},
             std::function<void()> onCancel = {}) {
    auto result = std::make_shared<std::unique_ptr<Outcome>>();
    return startErased(
        title,
        [result, work = std::move(work)](ProgressObserver& observer) {
          *result = std::make_unique<Outcome>(work(observer));
        },
        [result, done = std::move(done)] {
          if (done && *result) done(**result);
        },
        std::move(onFailure), std::move(onCancel));
  }
  /// Asks the running work to stop at its next safe point; its cancel handler and cancelled() follow.
  void cancel();
  bool isRunning() const { return worker_.isRunning(); }
  /// Blocks until the running job has delivered its outcome (for batch mode and tests).
  void waitForOutcome();

 signals:
  void progress(const QString& stage, qulonglong done, qulonglong total);
  /// After the operation's own handler, for whoever watches jobs in general (batch mode, tests).
  void finished(const QString& title);
  void failed(const QString& title, const QString& message);
  void cancelled(const QString& title);

 private:
  class Observer;
  bool startErased(const QString& title, std::function<void(ProgressObserver&)> work,
                   std::function<void()> done, std::function<void(const JobFailure&)> onFailure,
                   std::function<void()> onCancel);
  struct Ending;
  void deliver(const Ending& ending);

  Worker worker_;
  std::shared_ptr<std::atomic<bool>> cancelFlag_;
  QString title_;
  std::function<void()> done_;
  std::function<void(const JobFailure&)> onFailure_;
  std::function<void()> onCancel_;
};

}  // namespace harley::ui
