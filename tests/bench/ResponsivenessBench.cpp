// The studio stays responsive on large meshes (issue 9): a 10^6-cell grid (the unit square with random
// interior points) is opened in a real MainWindow, its statistics computed and its .vtu and grid exported,
// each way the studio can: through its command (the job: the file read or written on a worker, the
// statistics on a background task) and at once on the GUI thread (openFile, exportNow: what the studio did
// before). A timer on the GUI thread ticks every 5 ms throughout; the longest gap between two ticks is how
// long the window could not answer the user. Prints, per operation and way: the wall time to its end (for
// an open: the document installed, the first frame, the statistics shown) and the longest stall.
// Run by hand under xvfb-run in Release (figures in docs/performance.md); not a CTest test.
// Arguments: cells (10^6).
#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTimer>
#include <algorithm>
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
#include "mesh/GridConversion.h"
#include "model/EditController.h"
#include "model/EngineJob.h"
#include "panels/QualityPanel.h"
#include "render/MeshView.h"
#include "render/VtkRenderWidget.h"
#include "tools/EditToolbar.h"

using namespace harley;
using namespace harley::ui;

namespace {

// The longest time the GUI thread went without running its 5 ms timer, since the last reset.
class StallMeter {
 public:
  StallMeter() {
    timer_.setInterval(5);
    QObject::connect(&timer_, &QTimer::timeout, [this] {
      const qint64 now = clock_.nsecsElapsed();
      longest_ = std::max(longest_, now - last_);
      last_ = now;
    });
    clock_.start();
    timer_.start();
  }
  void reset() {
    QApplication::processEvents();
    last_ = clock_.nsecsElapsed();
    longest_ = 0;
  }
  // Includes the time since the last tick (a stall still going on).
  double longestMs() const { return 1e-6 * double(std::max(longest_, clock_.nsecsElapsed() - last_)); }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  qint64 last_ = 0, longest_ = 0;
};

double seconds(const QElapsedTimer& t) { return 1e-9 * double(t.nsecsElapsed()); }

// Handles events until `done` holds (at most 120 s).
template <class Done>
void waitUntil(Done done) {
  QElapsedTimer t;
  t.start();
  while (!done() && t.elapsed() < 120000) QApplication::processEvents(QEventLoop::AllEvents, 5);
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
  QApplication app(argc, argv);
  QApplication::setOrganizationName("HARLEY Studio Bench");
  const std::size_t cells = argc > 1 ? std::stoul(argv[1]) : 1'000'000;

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
  std::printf(".vtu size: %.0f MB\n", double(std::filesystem::file_size(vtu.toStdString())) / 1e6);
  for (const std::string& file : {grid, tiny, vtu.toStdString(), out.toStdString()})
    std::filesystem::remove(file);
  return 0;
}
