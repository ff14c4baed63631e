#include "BatchRun.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QThread>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "MainWindow.h"
#include "model/EngineJob.h"
#include "panels/AdaptPanel.h"
#include "panels/DisplayPanel.h"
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

namespace {

std::optional<ColourBy> colourByName(const QString& name) {
  for (FlowScalar f : kFlowScalars)
    if (name == QLatin1String(flowScalarKey(f))) return ColourBy::byFlow(f);
  if (name == "measure") return ColourBy::byMeasure({});
  if (name == "min-angle") return ColourBy::byQuality(CellMeasure::MinAngle);
  if (name == "max-angle") return ColourBy::byQuality(CellMeasure::MaxAngle);
  if (name == "aspect-ratio") return ColourBy::byQuality(CellMeasure::AspectRatio);
  if (name == "area") return ColourBy::byQuality(CellMeasure::Area);
  if (name == "part") return ColourBy::byPart();
  if (name == "fiedler") return ColourBy::byFiedler(0);
  return std::nullopt;
}

}  // namespace

QString parseBatchRequest(const QStringList& arguments, BatchRequest& request) {
  int positional = 0;
  for (int k = 1; k < arguments.size(); ++k) {
    const QString& a = arguments[k];
    const auto value = [&]() -> std::optional<QString> {
      if (k + 1 >= arguments.size()) return std::nullopt;
      return arguments[++k];
    };
    // A non-negative number; nullopt (with the message in `error`) otherwise.
    QString error;
    const auto number = [&](double upper = 1e300) -> std::optional<double> {
      const auto v = value();
      bool ok = false;
      const double x = v ? v->toDouble(&ok) : 0.0;
      if (!ok || !(x >= 0.0) || x > upper) {
        error = upper < 1e300 ? a + " takes a number in [0, " + QString::number(upper) + "]"
                              : a + " takes a non-negative number";
        return std::nullopt;
      }
      return x;
    };
    const auto fileName = [&](QString& target) {
      const auto v = value();
      if (!v) return a + " needs a file name";
      target = *v;
      return QString();
    };
    if (a == "--open") {
      if (QString e = fileName(request.open); !e.isEmpty()) return e;
    } else if (a == "--open-grid") {
      if (QString e = fileName(request.openGrid); !e.isEmpty()) return e;
    } else if (a == "--open-solution") {
      if (QString e = fileName(request.openSolution); !e.isEmpty()) return e;
    } else if (a == "--export-grid") {
      if (QString e = fileName(request.exportGrid); !e.isEmpty()) return e;
    } else if (a == "--export-solution") {
      if (QString e = fileName(request.exportSolution); !e.isEmpty()) return e;
    } else if (a == "--export-vtu") {
      if (QString e = fileName(request.exportVtu); !e.isEmpty()) return e;
    } else if (a == "--screenshot") {
      if (QString e = fileName(request.screenshot); !e.isEmpty()) return e;
    } else if (a == "--window-screenshot") {
      if (QString e = fileName(request.windowScreenshot); !e.isEmpty()) return e;
    } else if (a == "--triangulate") {
      const auto v = value();
      if (v == "maxmin")
        request.triangulate = SwapCriterion::MaxMin;
      else if (v == "minmax")
        request.triangulate = SwapCriterion::MinMax;
      else
        return "--triangulate takes maxmin or minmax";
    } else if (a == "--colour-by" || a == "--colour" || a == "--color") {
      const auto v = value();
      request.colour = v ? colourByName(*v) : std::nullopt;
      if (!request.colour)
        return a +
               " takes density, pressure, mach, velocity, entropy, enthalpy, measure, min-angle, max-angle, "
               "aspect-ratio, area, part or fiedler";
    } else if (a == "--contours") {
      const auto x = number(200);
      if (!x || *x != std::floor(*x)) return a + " takes a whole number of levels in [0, 200] (0 = off)";
      request.contours = int(*x);
    } else if (a == "--adapt") {
      const auto x = number(10);
      if (!x || *x != std::floor(*x) || *x < 1) return a + " takes a measure number 1..10 (the -r of harley)";
      request.adapt = int(*x);
    } else if (a == "--power") {
      const auto x = number(1.0);
      if (!x) return error;
      request.power = *x;
    } else if (a == "--max-error") {
      const auto x = number();
      if (!x) return error;
      request.maxError = *x;
    } else if (a == "--refine") {
      request.refine = true;
    } else if (a == "--max-cells" || a == "--min-angle") {
      const auto x = number();
      if (!x) return error;
      if (a == "--max-cells")
        request.maxCells = static_cast<std::size_t>(*x);
      else
        request.minAngle = *x;
    } else if (a == "--partition") {
      const auto x = number(kMaxPartitionDimension);
      if (!x || *x != std::floor(*x)) return a + " takes a dimension 0..12 (2^DIM parts)";
      request.partition = int(*x);
    } else if (a == "--partition-type") {
      const auto v = value();
      request.partitionType = v ? partitionMethodNamed(v->toStdString()) : std::nullopt;
      if (!request.partitionType) return a + " takes 1|coordinate, 2|cuthill-mckee, 3|spectral or 4|metis";
    } else if (a == "--refine-cut") {
      request.refineCut = true;
    } else if (a == "--export-part") {
      if (QString e = fileName(request.exportPart); !e.isEmpty()) return e;
    } else if (a == "--export-pvtu") {
      if (QString e = fileName(request.exportPvtu); !e.isEmpty()) return e;
    } else if (a == "--quit") {
      request.quit = true;
    } else if (!a.startsWith("-") && positional < 2) {
      // harley-studio FILE [SOLN]
      (positional++ == 0 ? request.open : request.openSolution) = a;
    } else {
      return "unknown option " + a +
             " (options: --open FILE, --open-grid GRID, --open-solution SOLN, --triangulate maxmin|minmax, "
             "--refine, --min-angle DEG, --colour-by FIELD, --contours N, --adapt IVAL, --power P, "
             "--max-error E, --max-cells N, --export-grid FILE, --export-solution FILE, --export-vtu FILE, "
             "--partition DIM, --partition-type TYPE, --refine-cut, --export-part FILE, --export-pvtu FILE, "
             "--screenshot OUT.png, --window-screenshot OUT.png, --quit)";
    }
  }
  if ((request.partitionType || request.refineCut || !request.exportPart.isEmpty() ||
       !request.exportPvtu.isEmpty()) &&
      !request.partition)
    return "--partition-type, --refine-cut, --export-part and --export-pvtu need --partition DIM";
  if (request.colour && request.colour->kind == ColourBy::Kind::Fiedler &&
      request.partitionType != PartitionMethod::Spectral)
    return "--colour-by fiedler shows a spectral bisection's Fiedler vector: give --partition DIM "
           "--partition-type spectral";
  return {};
}

int runBatch(MainWindow& window, const BatchRequest& request) {
  settle(300);
  const auto failedWith = [](const QString& error) {
    if (error.isEmpty()) return false;
    say(error);
    return true;
  };
  // Settings first (the colour by "measure" is the Adapt panel's), then the actions in their fixed order.
  AdaptPanel* adapt = window.adaptPanel();
  if (request.adapt) adapt->setMeasure(*request.adapt);
  if (request.power) adapt->setPower(*request.power);
  if (request.maxError) adapt->setMaxError(*request.maxError);
  if (request.maxCells) {
    adapt->setMaxCells(*request.maxCells);
    window.refinementPanel()->setMaxCells(*request.maxCells);
  }
  if (!request.open.isEmpty() && failedWith(window.openFile(request.open))) return 1;
  if (!request.openGrid.isEmpty() && failedWith(window.openFile(request.openGrid))) return 1;
  if (!request.openSolution.isEmpty() && failedWith(window.openSolution(request.openSolution))) return 1;
  if (request.triangulate) {
    const JobFailureWatch watch(window.job());
    if (!window.startTriangulation(*request.triangulate)) return 1;
    window.job()->waitForOutcome();
    if (watch.failed()) return 1;
  }
  if (request.refine) {
    const JobFailureWatch watch(window.job());
    if (request.minAngle) window.refinementPanel()->setMeasure(ShapeMeasure::MinAngle, *request.minAngle);
    if (!window.startRefinement()) return 1;
    window.job()->waitForOutcome();
    if (watch.failed()) return 1;
    settle(200);  // let the pass table and plot take the queued passes
  }
  if (request.colour) {
    ColourBy colour = *request.colour;
    if (colour.kind == ColourBy::Kind::Measure) colour.measure = adapt->measure();
    window.displayPanel()->setColourBy(colour);
  }
  if (request.contours)
    window.displayPanel()->setContours(*request.contours > 0, std::max(1, *request.contours));
  if (request.adapt) {
    const JobFailureWatch watch(window.job());
    if (!window.startAdaptation()) return 1;
    window.job()->waitForOutcome();
    if (watch.failed()) return 1;
    settle(200);
  }
  if (request.partition) {
    PartitionRequest partition;
    partition.dimension = *request.partition;
    partition.method = request.partitionType.value_or(PartitionMethod::CoordinateBisection);
    partition.refineCut = request.refineCut;
    const JobFailureWatch watch(window.job());
    if (!window.startPartition(partition)) return 1;
    window.job()->waitForOutcome();
    if (watch.failed() || !window.document()->mesh().partition) return 1;
  }
  if (!request.exportPart.isEmpty() && failedWith(window.exportPartFile(request.exportPart))) return 1;
  if (!request.exportPvtu.isEmpty() && failedWith(window.exportPvtu(request.exportPvtu))) return 1;
  if (!request.exportGrid.isEmpty() && failedWith(window.exportGrid(request.exportGrid))) return 1;
  if (!request.exportSolution.isEmpty() && failedWith(window.exportSolution(request.exportSolution)))
    return 1;
  if (!request.exportVtu.isEmpty() && failedWith(window.exportVtu(request.exportVtu))) return 1;
  window.view()->fitToView();
  settle(300);
  if (!request.screenshot.isEmpty() && failedWith(window.exportPng(request.screenshot))) return 1;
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
