// Large results do not freeze the studio (issue 9): opening a file, writing an export and the Quality
// panel's statistics run off the GUI thread, on a real window under Xvfb. The proof that they do is that the
// document (or the file, or the panel) is unchanged when the call that started them returns, since a
// worker's result reaches the GUI thread only through its event loop; then the result is checked against
// counts the test makes itself. A file that fails to read, and a cancelled open or export, leave the
// document and the target path as they were.
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <QApplication>
#include <QLabel>
#include <QSettings>
#include <QThread>
#include <QtTest>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "MainWindow.h"
#include "domain/DomainTriangulation.h"
#include "io/GridFile.h"
#include "mesh/GridConversion.h"
#include "model/BackgroundTask.h"
#include "model/EditController.h"
#include "model/EngineJob.h"
#include "model/Worker.h"
#include "panels/InputPanel.h"
#include "panels/JobProgress.h"
#include "panels/LogPanel.h"
#include "panels/QualityPanel.h"
#include "render/VtkRenderWidget.h"
#include "support/Generators.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"
#include "tools/EditToolbar.h"
#include "util/Errors.h"
#include "vtk/VtuWriter.h"

using namespace harley;
using namespace harley::ui;

namespace {

QString examplePath(const char* name) { return QString::fromStdString(test::sourcePath(name)); }

// Counts of a mesh made here from its triangles alone (not by CellQuality): cells, distinct corners, edges
// and boundary edges (an edge of one cell only), and the smallest angle in degrees.
struct Counts {
  std::size_t cells = 0, points = 0, edges = 0, boundaryEdges = 0;
  double minAngle = 180.0;
};

Counts countsOf(const Mesh& mesh) {
  Counts c;
  std::set<VertexId> corners;
  std::map<std::pair<VertexId, VertexId>, int> edgeUses;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    ++c.cells;
    const Triangle& T = mesh.triangle(t);
    for (int k = 0; k < 3; ++k) {
      const VertexId a = T.v[k], b = T.v[(k + 1) % 3], o = T.v[(k + 2) % 3];
      corners.insert(a);
      ++edgeUses[{std::min(a, b), std::max(a, b)}];
      // The angle at `a` between its two edges.
      const Point2 &pa = mesh.point(a), &pb = mesh.point(b), &po = mesh.point(o);
      const double ux = pb.x - pa.x, uy = pb.y - pa.y, vx = po.x - pa.x, vy = po.y - pa.y;
      const double angle =
          std::acos(std::clamp((ux * vx + uy * vy) / std::hypot(ux, uy) / std::hypot(vx, vy), -1.0, 1.0));
      c.minAngle = std::min(c.minAngle, angle * 180.0 / 3.14159265358979323846);
    }
  }
  c.points = corners.size();
  c.edges = edgeUses.size();
  for (const auto& [edge, uses] : edgeUses) c.boundaryEdges += uses == 1;
  return c;
}

// A grid of the unit square with `interior` random points inside (about twice as many cells).
std::string writeSquareGrid(const std::string& path, std::size_t interior) {
  const std::vector<Point2> points = test::uniformPoints(interior, 77, 0.01, 0.99);
  const Domain domain = triangulateDomain({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, {true}, points, {});
  std::vector<std::vector<VertexId>> curves;
  for (const DomainCurve& c : domain.curves) curves.push_back(c.vertices);
  writeGridFile(path, gridFromDomain(domain.mesh, curves));
  return path;
}

// Files in `dir` whose names start with `prefix` (a writer's temporary files start with the target's name).
int filesStartingWith(const std::string& dir, const std::string& prefix) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    n += entry.path().filename().string().rfind(prefix, 0) == 0;
  return n;
}

// An observer that asks to stop at its first report.
class StopAtOnce : public ProgressObserver {
 public:
  void progress(std::string_view, std::size_t, std::size_t) override { ++reports; }
  bool cancelRequested() const override { return true; }
  int reports = 0;
};

}  // namespace

class BackgroundWorkTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;
  std::string dir_;
  std::string grid_;  // a grid of about 60,000 cells
  QString case1_;

 private slots:
  void initTestCase() {
    dir_ = test::scratchDirectory("background_work");
    grid_ = writeSquareGrid(dir_ + "/square.grid", 30000);
    case1_ = examplePath("examples/case1.input");
  }
  void init() {
    QSettings().clear();
    window_ = std::make_unique<MainWindow>();
    window_->setBatchMode(true);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QCOMPARE(window_->openFile(case1_), QString());
  }
  void cleanup() { window_.reset(); }

  // The open command reads the grid in a job: when it returns, the document is still case 1's and the Input
  // panel's progress runs; the reader reports the records it read; then the document holds the grid.
  void aGridOpensOffTheGuiThread() {
    const Grid grid = readGridFile(grid_);
    std::vector<std::pair<QString, qulonglong>> stages;
    connect(
        window_->job(), &EngineJob::progress, this,
        [&stages](const QString& stage, qulonglong, qulonglong total) { stages.emplace_back(stage, total); });
    window_->runCommand("open", {QString::fromStdString(grid_)});
    QVERIFY(window_->job()->isRunning());
    QCOMPARE(window_->document()->inputPath(), case1_);
    QVERIFY(!window_->document()->hasMesh());
    QVERIFY(window_->inputPanel()->progress()->isRunning());
    window_->job()->waitForOutcome();
    QCOMPARE(window_->document()->inputPath(), QString::fromStdString(grid_));
    QVERIFY(window_->document()->hasMesh());
    QCOMPARE(window_->document()->domain().mesh.cellCount(), std::size_t(grid.cellCount));
    QCOMPARE(window_->document()->state().gridPointCount, grid.points.size());
    QVERIFY(!window_->inputPanel()->progress()->isRunning());
    const auto reading = std::find_if(stages.begin(), stages.end(),
                                      [](const auto& s) { return s.first == "Reading the grid"; });
    QVERIFY(reading != stages.end());
    QCOMPARE(reading->second, qulonglong(grid.points.size() + 2 * grid.edgeVertices.size()));
  }

  // A grid cut short fails with its file and line, and a cancelled open says so: either way the document is
  // case 1's as before.
  void aBadOrCancelledOpenLeavesTheDocument() {
    std::ifstream in(grid_);
    std::stringstream whole;
    whole << in.rdbuf();
    const std::string text = whole.str();
    const std::string cut = dir_ + "/cut.grid";
    std::ofstream(cut) << text.substr(0, text.size() / 2);
    QVERIFY(!window_->runCommandToEnd("open", {QString::fromStdString(cut)}));
    QVERIFY2(window_->logPanel()->text().contains(QString::fromStdString(cut) + ":"),
             qPrintable(window_->logPanel()->text()));
    QCOMPARE(window_->document()->inputPath(), case1_);
    QVERIFY(window_->document()->hasInput());

    window_->runCommand("open", {QString::fromStdString(grid_)});
    QVERIFY(window_->job()->isRunning());
    window_->job()->cancel();
    window_->job()->waitForOutcome();
    QCOMPARE(window_->document()->inputPath(), case1_);
    QVERIFY(!window_->document()->hasMesh());
    QVERIFY(window_->logPanel()->text().contains("cancelled"));
  }

  // A large mesh's statistics come from a worker: right after the document changes the panel says it is
  // computing, then shows counts equal to the test's own. An edit while they are computed (the worker reads
  // the mesh the edit writes) makes the panel end up with the edited mesh's counts.
  void largeStatisticsArriveWithoutBlocking() {
    QualityPanel* quality = window_->qualityPanel();
    quality->setBackgroundCells(1000);
    QCOMPARE(window_->openFile(QString::fromStdString(grid_)), QString());
    QVERIFY(quality->statisticsPending());
    QVERIFY(quality->findChild<QLabel*>("summary")->text().contains("Computing"));
    quality->waitForStatistics();
    QVERIFY(!quality->statisticsPending());
    const Mesh& mesh = window_->document()->domain().mesh;
    Counts expected = countsOf(mesh);
    QCOMPARE(quality->quality().cells, expected.cells);
    QCOMPARE(quality->quality().points, expected.points);
    QCOMPARE(quality->quality().edges, expected.edges);
    QCOMPARE(quality->quality().boundaryEdges, expected.boundaryEdges);
    QVERIFY(std::abs(quality->quality().minAngle - expected.minAngle) < 1e-6);
    QVERIFY(quality->findChild<QLabel*>("summary")->text().contains(QString::number(expected.cells)));

    // Two inserts in a row: the second writes to the mesh while the first's statistics may be computed.
    EditController* edit = window_->editing()->controller();
    QVERIFY(edit->insertVertex({0.3141, 0.2718}).ok());
    QVERIFY(quality->statisticsPending());
    QVERIFY(edit->insertVertex({0.6931, 0.5772}).ok());
    quality->waitForStatistics();
    expected = countsOf(window_->document()->domain().mesh);
    QCOMPARE(quality->quality().cells, expected.cells);
    QCOMPARE(quality->quality().points, expected.points);
    QCOMPARE(quality->quality().edges, expected.edges);
  }

  // The .vtu is written by a job: when the command returns nothing is at the path yet and the status bar's
  // progress runs; then VTK's reader finds the mesh's cells in it (the title's star stays: only the grid
  // marks the document saved). A cancelled export leaves nothing at its path, not even the writer's
  // temporary file.
  void exportsRunOffTheGuiThread() {
    QCOMPARE(window_->openFile(QString::fromStdString(grid_)), QString());
    window_->document()->undoStack()->setClean();
    QVERIFY(window_->editing()->controller()->insertVertex({0.5001, 0.4999}).ok());  // a change to save
    QVERIFY(window_->windowTitle().endsWith(" *"));
    const std::size_t cells = window_->document()->domain().mesh.cellCount();
    const std::string path = dir_ + "/written.vtu";
    std::filesystem::remove(path);
    window_->runCommand("export-vtu", {QString::fromStdString(path)});
    QVERIFY(window_->job()->isRunning());
    QVERIFY(window_->exportProgress()->isRunning());
    QVERIFY(!std::filesystem::exists(path));
    window_->job()->waitForOutcome();
    QVERIFY(std::filesystem::exists(path));
    QVERIFY(!window_->exportProgress()->isRunning());
    QVERIFY(window_->windowTitle().endsWith(" *"));
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    QCOMPARE(test::vtuCells(reader->GetOutput()).triangles, static_cast<long long>(cells));
    QCOMPARE(test::vtuCells(reader->GetOutput()).lines,
             static_cast<long long>(test::boundaryEdgeCount(window_->document()->domain().mesh)));

    QVERIFY(window_->editing()->controller()->insertVertex({0.25, 0.75}).ok());
    const std::string cancelled = dir_ + "/cancelled.vtu";
    std::filesystem::remove(cancelled);
    window_->runCommand("export-vtu", {QString::fromStdString(cancelled)});
    QVERIFY(window_->job()->isRunning());
    window_->job()->cancel();
    window_->job()->waitForOutcome();
    QCOMPARE(filesStartingWith(dir_, "cancelled.vtu"), 0);
    QVERIFY(window_->windowTitle().endsWith(" *"));  // nothing was saved

    // The grid export too, read back by the grid reader.
    const std::string gridPath = dir_ + "/written.grid";
    QVERIFY(window_->runCommandToEnd("export-grid", {QString::fromStdString(gridPath)}));
    QCOMPARE(std::size_t(readGridFile(gridPath).cellCount), window_->document()->domain().mesh.cellCount());
    QVERIFY(!window_->windowTitle().endsWith(" *"));  // the grid is the save
  }

  // The .vtu writer itself: an observer that asks to stop leaves no file and no temporary file.
  void theVtuWriterStopsWhenAsked() {
    const Domain domain = triangulateDomain({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, {true},
                                            test::uniformPoints(500, 5, 0.1, 0.9), {});
    StopAtOnce observer;
    const std::string path = dir_ + "/stopped.vtu";
    bool stopped = false;
    try {
      vtkio::writeVtu(path, domain.mesh, &observer);
    } catch (const OperationCancelled&) {
      stopped = true;
    }
    QVERIFY(stopped);
    QCOMPARE(filesStartingWith(dir_, "stopped.vtu"), 0);
  }

  // The glue the three background owners share (model/Worker): the result arrives on the GUI thread, typed,
  // through the event loop; one run at a time; a run dropped or already delivered by waitForEnd() is never
  // delivered again when its queued end arrives; a handler may start the next run.
  // BackgroundTask, the one guard of the panels' tasks (model/SizeFieldTask.h keeps no count of its own):
  // of requests made while one runs, only the newest is delivered; after finish() nothing is, not even
  // when the dropped run's queued end is handled (by the next request's wait).
  void aBackgroundTaskDeliversOnlyTheNewestRequest() {
    BackgroundTask task;
    std::vector<int> got;
    std::atomic<bool> release{false};
    const auto work = [&](int value, bool blocks) {
      return [&, value, blocks](const std::atomic<bool>& stop) -> std::function<void()> {
        while (blocks && !release.load() && !stop.load()) QThread::msleep(1);
        return [&got, value] { got.push_back(value); };
      };
    };
    task.run(work(1, true));
    task.run(work(2, true));
    task.run(work(3, false));
    release = true;
    task.waitForResult();
    QCOMPARE(got, std::vector<int>{3});

    release = false;
    task.run(work(4, true));
    QVERIFY(task.isBusy());
    release = true;
    task.finish();
    QVERIFY(!task.isBusy());
    task.run(work(5, false));
    task.waitForResult();
    QCOMPARE(got, (std::vector<int>{3, 5}));
  }

  void theWorkerDeliversEachResultOnceOnTheGuiThread() {
    Worker worker;
    std::vector<int> got;
    QThread* deliveredOn = nullptr;
    std::atomic<bool> release{false};
    QVERIFY(worker.start(
        [&release] {
          while (!release.load()) QThread::msleep(1);
          return 7;
        },
        [&](int v) {
          got.push_back(v);
          deliveredOn = QThread::currentThread();
        }));
    QVERIFY(worker.isRunning());
    QVERIFY(!worker.start([] { return 0; }, [&](int v) { got.push_back(v); }));  // one run at a time
    release = true;
    QTRY_VERIFY(!worker.isRunning());
    QCOMPARE(got, std::vector<int>{7});
    QCOMPARE(deliveredOn, QThread::currentThread());

    // Dropped: waited for, never delivered, even after its queued end is handled.
    QVERIFY(worker.start([] { return 1; }, [&](int v) { got.push_back(v); }));
    worker.drop();
    QVERIFY(!worker.isRunning());
    QTest::qWait(50);
    QCOMPARE(got, std::vector<int>{7});

    // Delivered at once by waitForEnd(), and not again by its queued end; the handler starts the next run.
    QVERIFY(worker.start([] { return 2; },
                         [&](int v) {
                           got.push_back(v);
                           worker.start([] { return 3; }, [&](int w) { got.push_back(w); });
                         }));
    worker.waitForEnd();
    QCOMPARE(got, (std::vector<int>{7, 2}));
    QVERIFY(worker.isRunning());
    QTRY_VERIFY(!worker.isRunning());
    QTest::qWait(50);
    QCOMPARE(got, (std::vector<int>{7, 2, 3}));

    // A result that is only movable travels too.
    std::unique_ptr<int> moved;
    QVERIFY(worker.start([] { return std::make_unique<int>(5); },
                         [&](std::unique_ptr<int> p) { moved = std::move(p); }));
    worker.waitForEnd();
    QVERIFY(moved && *moved == 5);
  }
};

int main(int argc, char** argv) {
  return test::runStudioTest<BackgroundWorkTest>(
      argc, argv, [] { QApplication::setApplicationName("BackgroundWorkTest"); });
}

#include "BackgroundWorkTest.moc"
