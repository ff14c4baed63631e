// The studio's mesh view at scale (issue 9): a 10^6-cell domain (the unit square with random interior
// points) is written as a HARLEY grid, then opened in a real MainWindow as the user opens it (the open
// command: read in a job): the time to the document, to its first frame (the coarse copy a new large mesh
// starts with), to the full-detail frame and to the statistics; then the frame times over a scripted
// pan and zoom (wheel and drag events sent to the view, each followed by its frame), with edges shown and
// hidden: median, 95th percentile and frames per second. The pan and zoom draw the view's level of detail
// (render/InteractionLod.h) above its threshold: the frames are measured with it (for several target
// sizes) and without it, and so is the still frame that follows when a move stops (the full mesh, timed
// from the button's release to its frame), and the time to build the level of detail. Also the snapshot ->
// VTK conversion alone. Run by hand under xvfb-run in Release (the figures are in docs/performance.md);
// not a CTest test. Arguments: cells (10^6), frames per run (100).
#include <vtkPolyData.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QWheelEvent>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "BenchSupport.h"
#include "MainWindow.h"
#include "domain/DomainTriangulation.h"
#include "io/GridFile.h"
#include "mesh/GridConversion.h"
#include "panels/DisplayPanel.h"
#include "panels/QualityPanel.h"
#include "render/InteractionLod.h"
#include "render/MeshView.h"
#include "render/RenderData.h"
#include "render/VertexClustering.h"
#include "render/VtkRenderWidget.h"
#include "vtk/MeshToVtk.h"

using namespace harley;
using namespace harley::ui;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Waits for the view's next frame; false after 30 s without one.
bool waitForFrame(MeshView*, QSignalSpy& spy) {
  if (spy.count() > 0) {
    spy.clear();
    return true;
  }
  const bool got = spy.wait(30000);
  spy.clear();
  return got;
}

struct Figures {
  double median = 0, p95 = 0, fps = 0;
};

Figures summarise(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  Figures f;
  f.median = ms[ms.size() / 2];
  f.p95 = ms[std::min(ms.size() - 1, std::size_t(0.95 * double(ms.size())))];
  double total = 0;
  for (double m : ms) total += m;
  f.fps = 1000.0 * double(ms.size()) / total;
  return f;
}

// The scripted interaction: zoom in by wheel steps about points round the centre, pan by drags, zoom out.
std::vector<double> scriptedFrames(MeshView* view, int frames) {
  QSignalSpy spy(view, &QOpenGLWidget::frameSwapped);
  std::vector<double> ms;
  const QPointF centre(view->width() / 2.0, view->height() / 2.0);
  QPoint drag = centre.toPoint();
  for (int k = 0; k < frames; ++k) {
    spy.clear();
    const auto t = Clock::now();
    const int phase = k % 20;
    if (phase < 5 || phase >= 15) {
      const double steps = phase < 5 ? 1.0 : -1.0;
      const QPointF at = centre + QPointF(30.0 * (k % 3 - 1), 20.0 * (k % 2));
      QWheelEvent wheel(at, view->mapToGlobal(at), QPoint(), QPoint(0, int(120 * steps)), Qt::NoButton,
                        Qt::NoModifier, Qt::NoScrollPhase, false);
      QApplication::sendEvent(view, &wheel);
    } else {
      if (phase == 5) {
        QMouseEvent press(QEvent::MouseButtonPress, drag, view->mapToGlobal(drag), Qt::LeftButton,
                          Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(view, &press);
      }
      drag += QPoint(phase < 10 ? 25 : -25, phase < 10 ? 10 : -10);
      QMouseEvent move(QEvent::MouseMove, drag, view->mapToGlobal(drag), Qt::NoButton, Qt::LeftButton,
                       Qt::NoModifier);
      QApplication::sendEvent(view, &move);
      if (phase == 14) {
        QMouseEvent release(QEvent::MouseButtonRelease, drag, view->mapToGlobal(drag), Qt::LeftButton,
                            Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(view, &release);
      }
    }
    if (!waitForFrame(view, spy)) {
      std::fprintf(stderr, "no frame after 30 s\n");
      break;
    }
    ms.push_back(1000.0 * since(t));
  }
  return ms;
}

// Lets a move in progress end (the view's idle timer after a wheel step) and its frame be drawn.
void settle(MeshView* view) {
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < 2 * MeshView::kLodIdleMs || view->lodShown()) QApplication::processEvents();
}

// The still frame: a short drag (its frames drawn), then the time from the button's release to the frame
// of the full mesh it brings back.
std::vector<double> stillFrames(MeshView* view, int count) {
  QSignalSpy spy(view, &QOpenGLWidget::frameSwapped);
  std::vector<double> ms;
  const QPoint centre(view->width() / 2, view->height() / 2);
  for (int k = 0; k < count; ++k) {
    QPoint at = centre;
    QMouseEvent press(QEvent::MouseButtonPress, at, view->mapToGlobal(at), Qt::LeftButton, Qt::LeftButton,
                      Qt::NoModifier);
    QApplication::sendEvent(view, &press);
    at += QPoint(k % 2 ? -20 : 20, 8);
    QMouseEvent move(QEvent::MouseMove, at, view->mapToGlobal(at), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(view, &move);
    waitForFrame(view, spy);
    spy.clear();
    const auto t = Clock::now();
    QMouseEvent release(QEvent::MouseButtonRelease, at, view->mapToGlobal(at), Qt::LeftButton, Qt::NoButton,
                        Qt::NoModifier);
    QApplication::sendEvent(view, &release);
    if (!waitForFrame(view, spy)) break;
    ms.push_back(1000.0 * since(t));
  }
  return ms;
}

}  // namespace

int main(int argc, char** argv) {
  VtkRenderWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("HARLEY Studio Bench");
  const std::size_t cells = argc > 1 ? std::stoul(argv[1]) : 1'000'000;
  const int frames = argc > 2 ? std::stoi(argv[2]) : 100;

  // The grid to open.
  std::mt19937_64 rng(2026);
  const Domain domain = bench::randomSquareDomain(cells, rng);
  const std::string path = bench::writeTemporaryGrid(domain, "harley_view_bench.grid");
  std::printf("grid: %zu cells, %zu vertices, %s\n", domain.mesh.cellCount(), domain.mesh.vertexCount(),
              path.c_str());

  // The conversion alone: the studio's render data against the .vtu writer's data set.
  {
    auto t = Clock::now();
    vtkSmartPointer<vtkPolyData> old = vtkio::meshToPolyData(domain.mesh, false);
    const double before = since(t);
    t = Clock::now();
    vtkSmartPointer<vtkPoints> points = renderPoints(domain.mesh);
    const std::vector<TriangleId> shown = shownSlots(domain.mesh);
    vtkSmartPointer<vtkCellArray> polys = triangleCells(domain.mesh, shown);
    const double now = since(t);
    std::printf("snapshot -> VTK: %.0f ms (vtkio::meshToPolyData, InsertNextCell per cell: %.0f ms)\n",
                1000 * now, 1000 * before);
  }

  MainWindow window;
  window.setBatchMode(true);
  // Larger than the default layout's, where the docks leave the view about 414 x 747 pixels.
  window.resize(1600, 1000);
  window.show();
  while (!window.isVisible()) QApplication::processEvents();
  QApplication::processEvents();
  MeshView* view = window.view();
  std::printf("view: %d x %d device pixels\n", int(view->width() * view->devicePixelRatioF()),
              int(view->height() * view->devicePixelRatioF()));

  {
    // As the user opens it (the open command: read in a job, the statistics on a background task): the
    // document installed, the first frame (a new large mesh is drawn coarse first), the frame in full
    // detail, and the statistics shown.
    // Every frame after the document is installed, with whether it was the coarse copy.
    bool installedYet = false;
    std::vector<std::pair<double, bool>> frames;
    const auto t = Clock::now();
    const QMetaObject::Connection onFrame = QObject::connect(view, &QOpenGLWidget::frameSwapped, [&] {
      if (installedYet) frames.emplace_back(since(t), view->lodShown());
    });
    window.runCommand("open", {QString::fromStdString(path)});
    while (window.job()->isRunning()) QApplication::processEvents(QEventLoop::AllEvents, 5);
    const double installed = since(t);
    installedYet = true;
    if (!window.document()->hasMesh()) {
      std::fprintf(stderr, "the grid did not open\n");
      return 1;
    }
    // Until a frame of the full mesh (at most 30 s).
    while ((frames.empty() || frames.back().second) && since(t) < installed + 30)
      QApplication::processEvents(QEventLoop::AllEvents, 5);
    QObject::disconnect(onFrame);
    if (frames.empty()) {
      std::fprintf(stderr, "no frame after 30 s\n");
      return 1;
    }
    const double first = frames.front().first, full = frames.back().first;
    const bool firstCoarse = frames.front().second;
    while (window.qualityPanel()->statisticsPending()) QApplication::processEvents(QEventLoop::AllEvents, 5);
    const double statistics = since(t);
    std::printf(
        "open %zu cells (open command): document at %.2f s, first frame at %.2f s (%s), full detail at "
        "%.2f s, statistics at %.2f s\n",
        cells, installed, first, firstCoarse ? "coarse copy" : "full mesh", full, statistics);
    const auto t2 = Clock::now();
    view->showDocument(*window.document());
    view->waitForScene(true);  // from 50,000 cells the scene is built on a worker (MeshScene)
    std::printf("  the view's rebuild alone (MeshView::showDocument, its scene built): %.2f s\n", since(t2));
  }

  // The level of detail's build alone, for a few target sizes (the view builds its own at the first move).
  for (long long target : {50'000LL, 100'000LL, 200'000LL}) {
    ClusterGrid grid;
    const auto t = Clock::now();
    vtkSmartPointer<vtkPolyData> lod = clusterToTarget(view->meshData(), target, &grid);
    std::printf("LOD build, target %lld: %.0f ms, %lld triangles, %lld points, %d x %d bins\n", target,
                1000 * since(t), (long long)lod->GetNumberOfPolys(), (long long)lod->GetNumberOfPoints(),
                grid.nx, grid.ny);
  }

  InteractionLod& lod = view->lod();
  const long long defaultTarget = lod.targetCells();
  for (EdgeMode mode : {EdgeMode::Hidden, EdgeMode::Shown}) {
    DisplayOptions o = window.displayPanel()->options();
    o.edges = mode;
    window.displayPanel()->setOptions(o);
    const char* edges = mode == EdgeMode::Shown ? "shown " : "hidden";
    // Without the level of detail (every frame draws the whole mesh), then with it for a few targets.
    for (long long target : {0LL, 50'000LL, 100'000LL, 200'000LL}) {
      if (target == 0) {
        lod.setMinCells(std::numeric_limits<long long>::max());
      } else {
        lod.setMinCells(InteractionLod::kDefaultMinCells);
        lod.setTargetCells(target);
      }
      settle(view);
      view->fitToView();
      QSignalSpy spy(view, &QOpenGLWidget::frameSwapped);
      waitForFrame(view, spy);
      const int builds = lod.builds();
      const Figures f = summarise(scriptedFrames(view, frames));
      std::printf("pan/zoom, edges %s, %s: %d frames, median %.1f ms, 95th percentile %.1f ms, %.1f fps",
                  edges, target == 0 ? "no LOD         " : "LOD", frames, f.median, f.p95, f.fps);
      if (target > 0)
        std::printf(" (target %lld: %lld triangles, built %d times, last in %.0f ms)", target,
                    lod.data() ? (long long)lod.data()->GetNumberOfPolys() : 0LL, lod.builds() - builds,
                    1000 * lod.lastBuildSeconds());
      std::printf("\n");
    }
    lod.setTargetCells(defaultTarget);
    settle(view);
    view->fitToView();
    QSignalSpy spy(view, &QOpenGLWidget::frameSwapped);
    waitForFrame(view, spy);
    const Figures still = summarise(stillFrames(view, std::max(5, frames / 4)));
    std::printf("still frame after a pan (full mesh), edges %s: median %.1f ms, 95th percentile %.1f ms\n",
                edges, still.median, still.p95);
  }
  return 0;
}
