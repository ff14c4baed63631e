#include "BatchRun.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QThread>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "MainWindow.h"
#include "commands/CommandLine.h"
#include "commands/CommandRegistry.h"
#include "commands/PartitionCommands.h"
#include "commands/StudioCommands.h"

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
    if (a == "--commands") {
      if (QString e = fileName(request.commandsFile); !e.isEmpty()) return e;
    } else if (a == "--open") {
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
      if (!request.colour) return a + " takes " + colourByNames().join(", ");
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
             " (options: --commands FILE, --open FILE, --open-grid GRID, --open-solution SOLN, --triangulate "
             "maxmin|minmax, "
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

std::vector<ScriptLine> batchCommandLines(const BatchRequest& request) {
  std::vector<ScriptLine> lines;
  const auto add = [&lines](const QString& name, const QStringList& arguments = {}) {
    QStringList words{name};
    for (const QString& a : arguments) words << quoteCommandWord(a);
    lines.push_back({words.join(' '), {}});
  };
  const auto number = [](double x) { return QString::number(x, 'g', 17); };
  if (!request.open.isEmpty()) add("open", {request.open});
  if (!request.openGrid.isEmpty()) add("open", {request.openGrid});
  if (!request.openSolution.isEmpty()) add("open-solution", {request.openSolution});
  if (request.triangulate)
    add("triangulate", {*request.triangulate == SwapCriterion::MaxMin ? "maxmin" : "minmax"});
  if (request.refine) {
    QStringList a;
    if (request.minAngle) a << "min-angle" << number(*request.minAngle);
    if (request.maxCells) a << "max-cells" << QString::number(*request.maxCells);
    add("refine", a);
  }
  if (request.colour) add("colour-by", {colourByNameOf(*request.colour)});
  if (request.contours) add("contours", {QString::number(*request.contours)});
  if (request.adapt) {
    QStringList a{QString::number(*request.adapt)};
    if (request.power) a << "power" << number(*request.power);
    if (request.maxError) a << "max-error" << number(*request.maxError);
    if (request.maxCells) a << "max-cells" << QString::number(*request.maxCells);
    add("adapt", a);
  }
  if (request.partition) {
    // The flags' default method is coordinate bisection (not the Partition panel's choice).
    QStringList a{QString::number(*request.partition),
                  partitionMethodKey(request.partitionType.value_or(PartitionMethod::CoordinateBisection))};
    if (request.refineCut)
      a << "refine-cut"
        << "yes";
    add("partition", a);
  }
  if (!request.exportPart.isEmpty()) add("export-part", {request.exportPart});
  if (!request.exportPvtu.isEmpty()) add("export-pvtu", {request.exportPvtu});
  if (!request.exportGrid.isEmpty()) add("export-grid", {request.exportGrid});
  if (!request.exportSolution.isEmpty()) add("export-solution", {request.exportSolution});
  if (!request.exportVtu.isEmpty()) add("export-vtu", {request.exportVtu});
  if (!request.screenshot.isEmpty() || !request.windowScreenshot.isEmpty()) add("fit");
  if (!request.screenshot.isEmpty()) add("screenshot", {request.screenshot});
  if (!request.windowScreenshot.isEmpty()) add("window-screenshot", {request.windowScreenshot});
  return lines;
}

int runBatch(MainWindow& window, const BatchRequest& request) {
  settle(300);
  // The flags are shorthands: the commands they stand for run first, in their fixed order, then the file's.
  std::vector<ScriptLine> lines = batchCommandLines(request);
  if (!request.commandsFile.isEmpty()) {
    QString error;
    const std::vector<ScriptLine> file = readCommandsFile(request.commandsFile, error);
    if (!error.isEmpty()) {
      std::fprintf(stderr, "%s\n", error.toLocal8Bit().constData());
      return 1;
    }
    lines.insert(lines.end(), file.begin(), file.end());
  }
  const ScriptOutcome outcome = runCommandLines(*window.commands(), lines);
  if (!outcome.ok) {
    // A flag's failure is told as before ("harley-studio: message"); a file's line as FILE:LINE: COMMAND:.
    if (outcome.failurePlaced)
      std::fprintf(stderr, "%s\n", outcome.failure.toLocal8Bit().constData());
    else
      say(outcome.failure);
    return 1;
  }
  return 0;
}

}  // namespace harley::ui
