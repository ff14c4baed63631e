#include "BatchRun.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QThread>
#include <cstdio>

#include "MainWindow.h"
#include "model/EngineJob.h"
#include "panels/RefinementPanel.h"
#include "render/MeshView.h"

namespace harley::ui {

namespace {

void say(const QString& message) {
  std::fprintf(stderr, "harley-studio: %s\n", message.toLocal8Bit().constData());
}

// Lets the window lay itself out and paint a few frames.
void settle(int milliseconds) {
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < milliseconds) {
    QApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(5);
  }
}

// Watches one engine job of the batch for failure and says why. The connection lives exactly as long as
// the watcher (its context object dies with it), so no handler is left behind pointing into a frame that
// has returned when the window goes on running jobs after the batch (a run without --quit).
class JobFailureWatch {
 public:
  explicit JobFailureWatch(EngineJob* job) {
    QObject::connect(job, &EngineJob::failed, &context_, [this](const QString&, const QString& message) {
      failed_ = true;
      say(message);
    });
  }
  bool failed() const { return failed_; }

 private:
  QObject context_;
  bool failed_ = false;
};

}  // namespace

QString parseBatchRequest(const QStringList& arguments, BatchRequest& request) {
  for (int k = 1; k < arguments.size(); ++k) {
    const QString& a = arguments[k];
    const auto value = [&]() -> std::optional<QString> {
      if (k + 1 >= arguments.size()) return std::nullopt;
      return arguments[++k];
    };
    if (a == "--open") {
      const auto v = value();
      if (!v) return "--open needs a file name";
      request.open = *v;
    } else if (a == "--triangulate") {
      const auto v = value();
      if (v == "maxmin")
        request.triangulate = SwapCriterion::MaxMin;
      else if (v == "minmax")
        request.triangulate = SwapCriterion::MinMax;
      else
        return "--triangulate takes maxmin or minmax";
    } else if (a == "--colour" || a == "--color") {
      const auto v = value();
      if (v == "min-angle")
        request.colour = CellMeasure::MinAngle;
      else if (v == "max-angle")
        request.colour = CellMeasure::MaxAngle;
      else if (v == "aspect-ratio")
        request.colour = CellMeasure::AspectRatio;
      else if (v == "area")
        request.colour = CellMeasure::Area;
      else
        return a + " takes min-angle, max-angle, aspect-ratio or area";
    } else if (a == "--screenshot") {
      const auto v = value();
      if (!v) return "--screenshot needs a file name";
      request.screenshot = *v;
    } else if (a == "--window-screenshot") {
      const auto v = value();
      if (!v) return "--window-screenshot needs a file name";
      request.windowScreenshot = *v;
    } else if (a == "--refine") {
      request.refine = true;
    } else if (a == "--max-cells" || a == "--min-angle") {
      const auto v = value();
      bool ok = false;
      const double x = v ? v->toDouble(&ok) : 0.0;
      if (!ok || x < 0) return a + " takes a non-negative number";
      if (a == "--max-cells")
        request.maxCells = static_cast<std::size_t>(x);
      else
        request.minAngle = x;
    } else if (a == "--quit") {
      request.quit = true;
    } else if (!a.startsWith("-") && request.open.isEmpty()) {
      request.open = a;  // harley-studio FILE opens it
    } else {
      return "unknown option " + a +
             " (options: --open FILE, --triangulate maxmin|minmax, --colour MEASURE, --screenshot OUT.png, "
             "--window-screenshot OUT.png, --refine, --max-cells N, --min-angle DEG, --quit)";
    }
  }
  return {};
}

int runBatch(MainWindow& window, const BatchRequest& request) {
  settle(300);
  if (!request.open.isEmpty()) {
    if (const QString error = window.openFile(request.open); !error.isEmpty()) {
      say(error);
      return 1;
    }
  }
  if (request.triangulate) {
    const JobFailureWatch watch(window.job());
    if (!window.startTriangulation(*request.triangulate)) return 1;
    window.job()->waitForOutcome();
    if (watch.failed()) return 1;
  }
  if (request.refine) {
    const JobFailureWatch watch(window.job());
    if (request.minAngle)
      window.refinementPanel()->setMeasure(ShapeMeasure::MinAngle, *request.minAngle);
    if (request.maxCells) window.refinementPanel()->setMaxCells(*request.maxCells);
    if (!window.startRefinement()) return 1;
    window.job()->waitForOutcome();
    if (watch.failed()) return 1;
    settle(200);  // let the pass table and plot take the queued passes
  }
  if (request.colour) window.view()->setColouring(request.colour);
  window.view()->fitToView();
  settle(300);
  if (!request.screenshot.isEmpty()) {
    if (const QString error = window.exportPng(request.screenshot); !error.isEmpty()) {
      say(error);
      return 1;
    }
  }
  if (!request.windowScreenshot.isEmpty()) {
    const QImage image = window.grab().toImage();
    if (image.isNull() || !image.save(request.windowScreenshot, "PNG")) {
      say("cannot write " + request.windowScreenshot);
      return 1;
    }
  }
  return 0;
}

}  // namespace harley::ui
