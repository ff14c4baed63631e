// The studio stays responsive on large meshes (issue 9): a 10^6-cell grid (the unit square with random
// interior points) is opened in a real MainWindow, its statistics computed and its .vtu and grid exported,
// each way the studio can: through its command (the job: the file read or written on a worker, the
// statistics on a background task) and at once on the GUI thread (openFile, exportNow: what the studio did
// before). A timer on the GUI thread ticks every 5 ms throughout; the longest gap between two ticks is how
// long the window could not answer the user. Prints, per operation and way: the wall time to its end (for
// an open: the document installed, the first frame, the statistics shown) and the longest stall.
// Then the document changes whose GUI-thread part follows a large result (issue 17 item 5): a smoothing
// result landing, its undo and redo, colour changes (uniform -> a quality measure -> a flow scalar of a
// solution made for the grid -> uniform) and an adaptation to twice the cells; each row prints the longest
// stall, the longest stall outside the frames drawn (the full-detail frame of a new picture is one render,
// not counted against the 100 ms), the longest frame, the call that made the change and the longest other
// event, and where the GUI thread's time goes: Document::changed emitted again, and the view's part alone.
// Run by hand under xvfb-run in Release (figures in docs/performance.md); not a CTest test.
// Arguments: cells (10^6), then "noadapt" to leave the adaptation out.
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "BenchSupport.h"
#include "MainWindow.h"
#include "domain/DomainTriangulation.h"
#include "edit/Region.h"
#include "io/GridFile.h"
#include "io/SolutionFile.h"
#include "mesh/GridConversion.h"
#include "model/EditController.h"
#include "model/EngineJob.h"
#include "model/Fields.h"
#include "model/SizeFieldTask.h"
#include "model/SizeStatisticsTask.h"
#include "panels/AdaptPanel.h"
#include "panels/QualityPanel.h"
#include "render/MeshView.h"
#include "render/VtkRenderWidget.h"
#include "tools/EditToolbar.h"

using namespace harley;
using namespace harley::ui;

namespace {

// The application, timing every event it delivers at the outermost level. An event during which VTK
// rendered (watch() its render window) is a frame: a repaint of the window, whose time includes the
// render and the composition of the window (llvmpipe finishes the render's rasterisation then); the
// frames' total time is kept, and the longest other event, named by its receiver's class and object name
// and the event's type (a queued call is a MetaCall, 43).
class TimedApplication : public QApplication {
 public:
  using QApplication::QApplication;
  void watch(vtkRenderWindow* window) {
    window->AddObserver(vtkCommand::StartEvent, this, &TimedApplication::rendered);
  }
  bool notify(QObject* receiver, QEvent* event) override {
    if (depth_++ > 0) {
      const bool r = QApplication::notify(receiver, event);
      --depth_;
      return r;
    }
    const int type = event->type();
    const QString what =
        QString::fromLatin1(receiver->metaObject()->className()) + "(" + receiver->objectName() + ")";
    const int rendersBefore = renders_;
    const qint64 start = clock_.nsecsElapsed();
    const bool r = QApplication::notify(receiver, event);
    const qint64 took = clock_.nsecsElapsed() - start;
    --depth_;
    if (took > 10'000'000)
      slow_.push_back({start, took, renders_ != rendersBefore, what + QStringLiteral(" %1").arg(type)});
    if (renders_ != rendersBefore) {
      frames_ += took;
      longestFrame_ = std::max(longestFrame_, took);
    } else if (took > longestOther_) {
      longestOther_ = took;
      longestOtherWhat_ = what + QStringLiteral(" event %1").arg(type);
    }
    return r;
  }
  struct Slow {
    qint64 start, took;
    bool frame;
    QString what;
  };
  // The events over 10 ms since the last reset.
  const std::vector<Slow>& slowEvents() const { return slow_; }
  qint64 now() const { return clock_.nsecsElapsed(); }
  void resetLongest() {
    slow_.clear();
    longestFrame_ = longestOther_ = 0;
    longestOtherWhat_.clear();
  }
  // The frames' time so far.
  qint64 framesNs() const { return frames_; }
  double longestFrameMs() const { return 1e-6 * double(longestFrame_); }
  QString longestOtherEvent() const {
    return QStringLiteral("%1 ms in %2").arg(1e-6 * double(longestOther_), 0, 'f', 0).arg(longestOtherWhat_);
  }
  static TimedApplication& instance() {
    return *static_cast<TimedApplication*>(QCoreApplication::instance());
  }

 private:
  void rendered() { ++renders_; }

  QElapsedTimer clock_ = [] {
    QElapsedTimer t;
    t.start();
    return t;
  }();
  int depth_ = 0, renders_ = 0;
  qint64 frames_ = 0, longestFrame_ = 0, longestOther_ = 0;
  QString longestOtherWhat_;
  std::vector<Slow> slow_;
};

// The longest time the GUI thread went without running its 5 ms timer, since the last reset; also the
// longest such gap less the frames drawn in it (TimedApplication).
class StallMeter {
 public:
  StallMeter() {
    timer_.setInterval(5);
    QObject::connect(&timer_, &QTimer::timeout, [this] {
      const qint64 now = clock_.nsecsElapsed(), frames = TimedApplication::instance().framesNs();
      longest_ = std::max(longest_, now - last_);
      if (now - last_ - (frames - framesAtLast_) > longestOutside_) {
        longestOutside_ = now - last_ - (frames - framesAtLast_);
        gapStart_ = TimedApplication::instance().now() - (now - last_);
        gapEnd_ = TimedApplication::instance().now();
      }
      last_ = now;
      framesAtLast_ = frames;
    });
    clock_.start();
    timer_.start();
  }
  void reset() {
    QApplication::processEvents();
    last_ = clock_.nsecsElapsed();
    framesAtLast_ = TimedApplication::instance().framesNs();
    longest_ = longestOutside_ = 0;
    TimedApplication::instance().resetLongest();
  }
  // Include the time since the last tick (a stall still going on).
  double longestMs() const { return 1e-6 * double(std::max(longest_, clock_.nsecsElapsed() - last_)); }
  double longestOutsideFramesMs() const {
    const qint64 frames = TimedApplication::instance().framesNs() - framesAtLast_;
    return 1e-6 * double(std::max(longestOutside_, clock_.nsecsElapsed() - last_ - frames));
  }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  qint64 last_ = 0, longest_ = 0, longestOutside_ = 0, framesAtLast_ = 0;

 public:
  qint64 gapStart_ = 0, gapEnd_ = 0;  ///< the longest gap outside frames, on the application's clock
};

double seconds(const QElapsedTimer& t) { return 1e-9 * double(t.nsecsElapsed()); }

// The first line of /proc/loadavg (the machine is shared: the figures are as noisy as it is busy).
std::string loadAverage() {
  std::FILE* f = std::fopen("/proc/loadavg", "r");
  char line[128] = "?\n";
  if (f) {
    if (!std::fgets(line, sizeof line, f)) std::snprintf(line, sizeof line, "?\n");
    std::fclose(f);
  }
  return line;
}

// Handles events until `done` holds (at most `limitMs`).
template <class Done>
void waitUntil(Done done, qint64 limitMs = 600000) {
  QElapsedTimer t;
  t.start();
  while (!done() && t.elapsed() < limitMs) QApplication::processEvents(QEventLoop::AllEvents, 5);
}

double milliseconds(const QElapsedTimer& t) { return 1e-6 * double(t.nsecsElapsed()); }

// Everything a change sets off has ended: the job, the statistics, the view's picture (its scene built and
// installed, the coarse copy of a new large picture gone, and the full-detail frame drawn after it, or
// half a second without one).
void settle(MainWindow& window) {
  MeshView* view = window.view();
  QSignalSpy frames(view, &QOpenGLWidget::frameSwapped);
  waitUntil([&] {
    return !window.job()->isRunning() && !window.qualityPanel()->statisticsPending() &&
           !view->scenePending() && !view->lodShown();
  });
  frames.clear();
  waitUntil([&] { return frames.count() > 0; }, 500);
}

// One document change, measured from `change()` until everything it set off has ended.
struct ChangeFigures {
  double wall = 0, stall = 0, outside = 0, frame = 0;
  double call = 0;  ///< the call that makes the change, in ms
  QString event;    ///< the longest event handled
};

template <class Change>
ChangeFigures measureChange(MainWindow& window, StallMeter& stalls, Change change) {
  settle(window);
  ChangeFigures f;
  stalls.reset();
  QElapsedTimer t;
  t.start();
  change();
  f.call = milliseconds(t);
  settle(window);
  f.wall = seconds(t);
  f.stall = stalls.longestMs();
  f.outside = stalls.longestOutsideFramesMs();
  f.frame = TimedApplication::instance().longestFrameMs();
  f.event = TimedApplication::instance().longestOtherEvent();
  if (f.outside > 100) {
    std::printf("    events over 10 ms in the longest gap (%.0f ms):\n",
                1e-6 * double(stalls.gapEnd_ - stalls.gapStart_));
    for (const auto& e : TimedApplication::instance().slowEvents())
      if (e.start + e.took >= stalls.gapStart_ && e.start <= stalls.gapEnd_)
        std::printf("      +%.0f ms: %.0f ms %s%s\n", 1e-6 * double(e.start - stalls.gapStart_),
                    1e-6 * double(e.took), e.frame ? "(frame) " : "", qPrintable(e.what));
  }
  return f;
}

void printChange(const char* what, const ChangeFigures& f) {
  std::printf(
      "%-40s %7.2fs %10.0f ms %10.0f ms %10.0f ms\n    the call itself %.0f ms; the longest other event %s\n",
      what, f.wall, f.stall, f.outside, f.frame, f.call, qPrintable(f.event));
}

// Where the GUI thread's time goes on the document as it is now: Document::changed emitted again (every
// listener: the window's handler with the view's rebuild, the panels, the autosave's count), the view's
// rebuild alone, and the Input panel's count of the cells' points (the same loop, timed here: the panel's
// refresh is its own).
void printListeners(MainWindow& window) {
  Document* document = window.document();
  QElapsedTimer t;
  settle(window);
  t.start();
  emit document->changed();
  const double all = milliseconds(t);
  settle(window);
  t.restart();
  window.view()->showDocument(*document);
  const double view = milliseconds(t);
  settle(window);
  t.restart();
  std::size_t points = 0;
  if (document->hasMesh()) {
    const Mesh& mesh = document->domain().mesh;
    std::vector<bool> used(mesh.vertexCount(), false);
    for (TriangleId c = 0; c < mesh.triangleSlotCount(); ++c)
      if (mesh.isCell(c))
        for (VertexId v : mesh.triangle(c).v) used[v] = true;
    points = std::size_t(std::count(used.begin(), used.end(), true));
  }
  const double count = milliseconds(t);
  t.restart();
  const std::size_t copied = document->copy().domain.mesh.cellCount();
  const double copy = milliseconds(t);
  std::printf(
      "    GUI thread: changed() %.0f ms, of it the view's showDocument %.0f ms, the rest (window, "
      "panels) %.0f ms; a count of the cells' points (%zu) %.0f ms; Document::copy (a job's start, "
      "%zu cells) %.0f ms\n",
      all, view, all - view, points, count, copied, copy);
}

// The colour change alone: MeshView::setColourBy, timed on the GUI thread.
void printColourCost(MainWindow& window, const ColourBy& choice) {
  settle(window);
  QElapsedTimer t;
  t.start();
  window.view()->setColourBy(choice);
  const double view = milliseconds(t);
  settle(window);
  std::printf("    GUI thread: the view's setColourBy %.0f ms\n", view);
}

// A smooth density jump across the square, as a flow solution's values at a point (pressure 1, u = 1).
Conserved flowAt(const Point2& p) {
  const double rho = 1.5 + 0.5 * std::tanh((p.x - 0.6 - 0.3 * p.y) / 0.05);
  const double u = 1.0, pressure = 1.0;
  return {rho, rho * u, 0.0, pressure / (kDefaultGamma - 1.0) + 0.5 * rho * u * u};
}

struct OpenFigures {
  double installed = 0, firstFrame = 0, statistics = 0, stall = 0;
};

OpenFigures openGrid(MainWindow& window, const QString& path, bool asJob, StallMeter& stalls) {
  MeshView* view = window.view();
  QSignalSpy frames(view, &QOpenGLWidget::frameSwapped);
  QualityPanel* quality = window.qualityPanel();
  OpenFigures f;
  stalls.reset();
  QElapsedTimer t;
  t.start();
  if (asJob) {
    window.runCommand("open", {path});
    waitUntil([&] { return !window.job()->isRunning(); });
  } else {
    window.openFile(path);
  }
  f.installed = seconds(t);
  frames.clear();
  waitUntil([&] { return frames.count() > 0; });
  f.firstFrame = seconds(t);
  waitUntil([&] { return !quality->statisticsPending(); });
  f.statistics = seconds(t);
  f.stall = stalls.longestMs();
  return f;
}

struct ExportFigures {
  double written = 0, stall = 0;
};

ExportFigures exportFile(MainWindow& window, ExportKind kind, const char* command, const QString& path,
                         bool asJob, StallMeter& stalls) {
  ExportFigures f;
  stalls.reset();
  QElapsedTimer t;
  t.start();
  if (asJob) {
    window.runCommand(command, {path});
    waitUntil([&] { return !window.job()->isRunning(); });
  } else {
    window.exportNow(kind, path);
  }
  f.written = seconds(t);
  f.stall = stalls.longestMs();
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  VtkRenderWidget::setDefaultSurfaceFormat();
  TimedApplication app(argc, argv);
  QApplication::setOrganizationName("HARLEY Studio Bench");
  const std::size_t cells = argc > 1 ? std::stoul(argv[1]) : 1'000'000;
  const bool adapt = !(argc > 2 && std::string(argv[2]) == "noadapt");

  std::mt19937_64 rng(2026);
  const Domain domain = bench::randomSquareDomain(cells, rng);
  const std::string grid = bench::writeTemporaryGrid(domain, "harley_responsiveness.grid");
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  std::printf("grid: %zu cells, %s (%.0f MB)\n", domain.mesh.cellCount(), grid.c_str(),
              double(std::filesystem::file_size(grid)) / 1e6);

  MainWindow window;
  window.setBatchMode(true);
  window.resize(1600, 1000);
  window.show();
  while (!window.isVisible()) QApplication::processEvents();
  QApplication::processEvents();
  StallMeter stalls;
  app.watch(window.view()->renderWindow());

  std::printf("%-34s %9s %12s %11s %14s\n", "open (way)", "installed", "first frame", "statistics",
              "longest stall");
  // A three-point input opened between runs, so each open starts from a small document.
  const std::string tiny = (dir / "harley_responsiveness.input").string();
  std::FILE* f = std::fopen(tiny.c_str(), "w");
  std::fputs("0\n3\n0 0\n1 0\n0 1\n", f);
  std::fclose(f);
  // The job first: the first open of a process also pays for the pages its heap has not touched yet.
  for (const bool asJob : {true, false}) {
    window.openFile(QString::fromStdString(tiny));
    const OpenFigures f = openGrid(window, QString::fromStdString(grid), asJob, stalls);
    std::printf("%-34s %8.2fs %11.2fs %10.2fs %11.0f ms\n",
                asJob ? "open command (job + background)" : "openFile (GUI thread)", f.installed,
                f.firstFrame, f.statistics, f.stall);
  }
  std::printf("%-34s %9s %14s\n", "export (way)", "written", "longest stall");
  const QString vtu = QString::fromStdString((dir / "harley_responsiveness.vtu").string());
  const QString out = QString::fromStdString((dir / "harley_responsiveness_out.grid").string());
  for (const bool asJob : {false, true}) {
    const ExportFigures v = exportFile(window, ExportKind::Vtu, "export-vtu", vtu, asJob, stalls);
    std::printf("%-34s %8.2fs %11.0f ms\n",
                asJob ? "export-vtu command (job)" : "exportNow .vtu (GUI thread)", v.written, v.stall);
    const ExportFigures g = exportFile(window, ExportKind::Grid, "export-grid", out, asJob, stalls);
    std::printf("%-34s %8.2fs %11.0f ms\n",
                asJob ? "export-grid command (job)" : "exportNow grid (GUI thread)", g.written, g.stall);
  }
  // The Size panel's statistics: a part given to the size field of the grid opened, whose field is built
  // (model/SizeFieldTask) and then the ratios of the mesh's edges to it computed (model/SizeStatisticsTask)
  // on workers, the panel showing them when they arrive.
  {
    stalls.reset();
    QElapsedTimer t;
    t.start();
    window.runCommandToEnd("size-max", {"0.002"});
    const double call = milliseconds(t);
    waitUntil([&] { return !window.sizeFieldTask()->isBusy(); });
    const double field = seconds(t);
    waitUntil([&] { return window.sizeStatisticsTask()->ratios() != nullptr; });
    std::printf(
        "size-max 0.002 (field, statistics on workers): the call %.0f ms, the field %.2fs, "
        "the statistics %.2fs, longest stall %.0f ms\n",
        call, field, seconds(t), stalls.longestMs());
  }
  // Region refinement of a box holding about 4% of the cells, to a 30-degree minimum angle: at once on the
  // GUI thread, and as the studio now makes it (the edit on a copy by the worker, then its step redone on
  // the document's mesh on the GUI thread, with the view's update).
  {
    EditController* edit = window.editing()->controller();
    const Region box = Region::box({0.4, 0.4}, {0.6, 0.6});
    RegionRefinementOptions o;
    o.refinement.measure = ShapeMeasure::MinAngle;
    o.refinement.target = 30.0;
    o.maxNewCells = 100000;
    o.refinement.maxCells = o.maxNewCells;
    const std::size_t cellsBefore = window.document()->domain().mesh.cellCount();
    QElapsedTimer t;
    t.start();
    const EditResult direct = edit->refineRegion(box, o);
    const double onGui = seconds(t);
    const std::size_t added = window.document()->domain().mesh.cellCount() - cellsBefore;
    window.document()->undoStack()->undo();
    QApplication::processEvents();
    t.restart();
    auto work = edit->prepareRegionEdit(box, o);
    const double prepared = seconds(t);
    struct : ProgressObserver {
      void progress(std::string_view, std::size_t, std::size_t) override {}
    } quiet;
    t.restart();
    RegionEditOutcome outcome = work(quiet);
    const double worker = seconds(t);
    t.restart();
    const EditResult applied = edit->applyRegionEdit(outcome);
    const double apply = seconds(t);
    std::printf(
        "refine region (%zu cells added; %s): on the GUI thread %.2f s; as a job: prepared %.0f ms, "
        "worker %.2f s, GUI-thread part (redo + view) %.0f ms; same cells: %s\n",
        added, direct.ok() ? "ok" : direct.message.c_str(), onGui, 1e3 * prepared, worker, 1e3 * apply,
        applied.ok() && window.document()->domain().mesh.cellCount() == cellsBefore + added ? "yes" : "NO");
  }
  // Document changes after large results (issue 17 item 5).
  const std::string soln = (dir / "harley_responsiveness.soln").string();
  {
    Solution solution;
    solution.fsmach = 0.8;
    for (const Point2& p : readGridFile(grid).points) solution.values.push_back(flowAt(p));
    writeSolutionFile(soln, solution, {});
  }
  const QString gridPath = QString::fromStdString(grid);
  window.runCommand("open", {gridPath});
  settle(window);
  std::printf("%-40s %8s %13s %13s %13s\n", "document change", "wall", "longest stall", "outside frames",
              "longest frame");
  // The floor: a repaint of the whole window with nothing new to draw (the view's picture composed again).
  printChange("repaint of the window (nothing new)", measureChange(window, stalls, [&] { window.update(); }));
  printChange("open command (job + background)",
              measureChange(window, stalls, [&] { window.runCommand("open", {gridPath}); }));
  printListeners(window);
  printChange("smooth command (job), result landing",
              measureChange(window, stalls, [&] { window.runCommand("smooth"); }));
  printListeners(window);
  printChange("undo the smoothing", measureChange(window, stalls, [&] { window.runCommand("undo"); }));
  printListeners(window);
  printChange("redo the smoothing", measureChange(window, stalls, [&] { window.runCommand("redo"); }));
  printChange("undo again (the grid as read)",
              measureChange(window, stalls, [&] { window.runCommand("undo"); }));
  printChange("open its solution", measureChange(window, stalls, [&] {
                window.runCommand("open-solution", {QString::fromStdString(soln)});
              }));
  const bool solved = window.document()->state().solution != nullptr;
  printChange("colour-by min-angle",
              measureChange(window, stalls, [&] { window.runCommand("colour-by", {"min-angle"}); }));
  printColourCost(window, ColourBy::byQuality(CellMeasure::MinAngle));
  printChange(solved ? "colour-by density" : "colour-by density (NO SOLUTION)",
              measureChange(window, stalls, [&] { window.runCommand("colour-by", {"density"}); }));
  printColourCost(window, ColourBy::byFlow(FlowScalar::Density));
  printChange("colour-by uniform",
              measureChange(window, stalls, [&] { window.runCommand("colour-by", {"uniform"}); }));
  printColourCost(window, ColourBy::uniform());
  if (adapt && solved) {
    window.runCommand("colour-by", {"density"});
    AdaptPanel* panel = window.adaptPanel();
    panel->setMeasure(6);
    panel->setPower(0.5);
    panel->setMaxError(0.0);
    panel->setMaxCells(2 * cells);
    const ChangeFigures a = measureChange(window, stalls, [&] { window.runCommand("adapt"); });
    char what[80];
    std::snprintf(what, sizeof what, "adapt to %zu cells (coloured by density)",
                  window.document()->domain().mesh.cellCount());
    printChange(what, a);
    printListeners(window);
  }
  std::printf("load average while running: %s", loadAverage().c_str());
  std::filesystem::remove(soln);
  std::printf(".vtu size: %.0f MB\n", double(std::filesystem::file_size(vtu.toStdString())) / 1e6);
  for (const std::string& file : {grid, tiny, vtu.toStdString(), out.toStdString()})
    std::filesystem::remove(file);
  return 0;
}
