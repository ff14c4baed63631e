#pragma once
/// \file SizeStatisticsTask.h
/// The Size panel's statistics (each cell edge's length over h at its midpoint, size/EdgeSizeRatios.h),
/// computed off the GUI thread: a mesh of 10^6 cells has 1.5 million edges, each a size-field lookup. The
/// worker reads the document's mesh in place and holds the field it was given (shared), so its owner calls
/// finish() before the mesh changes (Document::aboutToChange: readsInPlace()), as the Quality panel does. The
/// newest request wins and finish() drops the one under way (model/BackgroundTask.h); ratios() is the newest
/// delivered result.

#include <QObject>
#include <functional>
#include <memory>

#include "mesh/Mesh.h"
#include "size/EdgeSizeRatios.h"
#include "size/GradedSizeField.h"

namespace harley::ui {

class BackgroundTask;
class Document;

class SizeStatisticsTask : public QObject {
  Q_OBJECT
 public:
  explicit SizeStatisticsTask(QObject* parent = nullptr);
  ~SizeStatisticsTask() override;

  /// Computes the ratios of `mesh` (read in place until the result or finish()) against `field` on the
  /// worker; ratios() is null until they arrive.
  void request(const Mesh* mesh, std::shared_ptr<const GradedSizeField> field);
  /// Drops the computation under way and waits for its end (before the mesh it reads changes, or when no
  /// statistics are wanted); ratios() is null until the next request's arrive.
  void finish();

  /// Stops before `document` changes and asks `again()` when the change is abandoned while ratios were
  /// being computed (BackgroundTask::readsInPlace); the ratios delivered stay, as the mesh they are of.
  void readsInPlace(const Document& document, std::function<void()> again);

  /// The newest request's ratios, or null while they are computed or when none are wanted.
  const EdgeSizeRatios* ratios() const { return ratios_.get(); }
  /// True while a request's ratios are being computed.
  bool isBusy() const;
  /// Blocks, handling events, until the newest request's ratios are delivered (tests).
  void waitForStatistics();
  /// Blocks without running the event loop until they are delivered (a window screenshot).
  void deliverNow();

 signals:
  /// ratios() are the newest request's.
  void ready();

 private:
  BackgroundTask* task_;
  std::shared_ptr<const EdgeSizeRatios> ratios_;
};

}  // namespace harley::ui
