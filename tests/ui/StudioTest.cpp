// The studio as a user drives it, on a real window under Xvfb: open the example, triangulate (the counts
// are the CLI's), switch MaxMin/MinMax, undo and redo, cancel a long run while the window stays
// responsive, see the mesh drawn, colour it, export, get errors as messages, be asked before losing work,
// and the batch mode's screenshot.
#include <sys/wait.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <QAbstractButton>
#include <QApplication>
#include <QMessageBox>
#include <QTimer>
#include <QWheelEvent>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <regex>

#include "MainWindow.h"
#include "io/PointFile.h"
#include "model/EngineJob.h"
#include "panels/QualityPanel.h"
#include "panels/RefinementPanel.h"
#include "render/MeshView.h"
#include "support/Generators.h"
#include "support/MeshChecks.h"
#include "support/SameMesh.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

struct CliCounts {
  std::size_t cells = 0, edges = 0;
};

CliCounts cliCounts(const std::string& flags) {
  const std::string dir = test::scratchDirectory("studio_cli");
  const std::string command = "cd '" + dir + "' && '" HARLEY_EXE "' -i '" +
                              test::sourcePath("examples/case1.input") + "' -o out.grid " + flags + " 2>&1";
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[512];
  while (pipe && fgets(buffer, sizeof buffer, pipe)) out += buffer;
  if (pipe) pclose(pipe);
  CliCounts c;
  std::smatch m;
  if (std::regex_search(out, m, std::regex("Number of cells (\\d+)"))) c.cells = std::stoul(m[1]);
  if (std::regex_search(out, m, std::regex("Number of edges (\\d+)"))) c.edges = std::stoul(m[1]);
  return c;
}

// Fraction of pixels within `tolerance` (per channel, 0..255) of a colour.
double fractionNear(const QImage& image, const double rgb[3], int tolerance) {
  std::size_t near = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - int(rgb[0] * 255)) <= tolerance &&
          std::abs(c.green() - int(rgb[1] * 255)) <= tolerance &&
          std::abs(c.blue() - int(rgb[2] * 255)) <= tolerance)
        ++near;
    }
  return double(near) / double(image.width() * image.height());
}

int distinctColours(const QImage& image) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2) colours.insert(image.pixel(x, y));
  return colours.size();
}

void saveForInspection(const QImage& image, const QString& name) {
  image.save(QCoreApplication::applicationDirPath() + "/StudioTest-" + name + ".png");
}

}  // namespace

class StudioTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;

  void triangulateAndWait(SwapCriterion criterion) {
    QVERIFY(window_->startTriangulation(criterion));
    window_->job()->waitForOutcome();
    QVERIFY(!window_->job()->isRunning());
  }

 private slots:
  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->setBatchMode(true);  // errors to stderr, no modal dialogs unless a test makes one
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QCOMPARE(window_->openFile(QString::fromStdString(test::sourcePath("examples/case1.input"))), QString());
  }
  void cleanup() { window_.reset(); }

  void triangulatedCountsEqualTheCli() {
    triangulateAndWait(SwapCriterion::MaxMin);
    QVERIFY(window_->document()->hasMesh());
    const MeshQuality& q = window_->qualityPanel()->quality();
    const CliCounts cli = cliCounts("");
    QCOMPARE(q.cells, cli.cells);
    QCOMPARE(q.edges, cli.edges);
    QCOMPARE(q.points, std::size_t(500));
    std::string why;
    QVERIFY2(window_->document()->domain().mesh.isValid(&why), why.c_str());

    triangulateAndWait(SwapCriterion::MinMax);
    const CliCounts cliMinMax = cliCounts("-minmax");
    QCOMPARE(window_->qualityPanel()->quality().cells, cliMinMax.cells);
    QCOMPARE(window_->qualityPanel()->quality().edges, cliMinMax.edges);
    QVERIFY(
        test::localOptimalityViolation(window_->document()->domain().mesh, SwapCriterion::MinMax).empty());
  }

  void undoAndRedoEveryOperation() {
    QUndoStack* stack = window_->document()->undoStack();
    triangulateAndWait(SwapCriterion::MaxMin);
    const Mesh maxmin = window_->document()->domain().mesh;
    triangulateAndWait(SwapCriterion::MinMax);
    const Mesh minmax = window_->document()->domain().mesh;
    QCOMPARE(stack->count(), 2);
    QVERIFY(test::meshEdges(maxmin) != test::meshEdges(minmax));
    stack->undo();
    QVERIFY(test::sameMesh(window_->document()->domain().mesh, maxmin));
    QCOMPARE(window_->qualityPanel()->quality().cells, maxmin.cellCount());
    stack->undo();
    QVERIFY(!window_->document()->hasMesh());
    QCOMPARE(window_->qualityPanel()->quality().cells, std::size_t(0));
    stack->redo();
    stack->redo();
    QVERIFY(test::sameMesh(window_->document()->domain().mesh, minmax));
    QVERIFY(window_->document()->isModified());
  }

  void cancelALongRunAndStayResponsive() {
    PointInput big;
    big.interior = test::uniformPoints(3'000'000, 77);
    window_->document()->replaceInput(std::move(big), "generated");
    QTest::qWait(1000);  // let the view draw the three million input points first
    int ticks = 0;
    QTimer heartbeat;
    connect(&heartbeat, &QTimer::timeout, [&] { ++ticks; });
    heartbeat.start(10);
    bool cancelled = false, finished = false;
    connect(window_->job(), &EngineJob::cancelled, [&] { cancelled = true; });
    connect(window_->job(), &EngineJob::finished, [&] { finished = true; });
    QVERIFY(window_->startTriangulation(SwapCriterion::MaxMin));
    QVERIFY(window_->job()->isRunning());
    // The event loop runs while the engine works. (Lenient: on a loaded 2-core machine the GUI thread
    // shares its core; what must not happen is no tick at all until the job ends.)
    QTest::qWait(600);
    QVERIFY(window_->job()->isRunning());
    QVERIFY2(ticks >= 3,
             qPrintable(QString("the GUI thread ran only %1 timer ticks in 600 ms of work").arg(ticks)));
    window_->job()->cancel();
    window_->job()->waitForOutcome();
    QVERIFY(cancelled);
    QVERIFY(!finished);
    QVERIFY(!window_->document()->hasMesh());
    QCOMPARE(window_->document()->undoStack()->count(), 0);
  }

  void theMeshIsDrawnAndColoured() {
    triangulateAndWait(SwapCriterion::MaxMin);
    QTest::qWait(100);
    const QImage image = window_->view()->grabImage();
    saveForInspection(image, "mesh");
    QVERIFY(!image.isNull());
    const double meshPixels = fractionNear(image, MeshView::kMeshColour, 12);
    QVERIFY2(meshPixels > 0.10, qPrintable(QString("mesh colour covers %1 of the view").arg(meshPixels)));
    QVERIFY(distinctColours(image) > 3);  // not blank, not black: background, cells, edges

    window_->view()->setColouring(CellMeasure::MinAngle);
    QTest::qWait(100);
    const QImage coloured = window_->view()->grabImage();
    saveForInspection(coloured, "min-angle");
    QVERIFY(fractionNear(coloured, MeshView::kMeshColour, 12) < 0.02);  // the uniform colour is gone
    QVERIFY(distinctColours(coloured) > 20);                            // a colour map and a colour bar
  }

  void pickPanZoomAndFit() {
    triangulateAndWait(SwapCriterion::MaxMin);
    MeshView* view = window_->view();
    QTest::qWait(100);
    QString picked;
    connect(view, &MeshView::picked, [&](const QString& text) { picked = text; });
    const QPoint centre = view->rect().center();
    QTest::mouseClick(view, Qt::LeftButton, {}, centre);
    QVERIFY2(picked.startsWith("Cell "), qPrintable(picked));
    QVERIFY(picked.contains("nearest vertex"));
    // Zoom about the cursor: the world point under it stays under it.
    const QPoint corner = centre + QPoint(60, -40);
    const Point2 before = view->worldAt(corner);
    QWheelEvent wheel(corner, view->mapToGlobal(corner), {}, {0, 240}, Qt::NoButton, {}, Qt::NoScrollPhase,
                      false);
    QApplication::sendEvent(view, &wheel);
    const Point2 after = view->worldAt(corner);
    QVERIFY(std::abs(after.x - before.x) < 1e-9 && std::abs(after.y - before.y) < 1e-9);
    const Point2 centreWorld = view->worldAt(centre);
    // Pan: dragging moves the picture with the cursor.
    QTest::mousePress(view, Qt::LeftButton, {}, centre);
    QMouseEvent move(QEvent::MouseMove, QPointF(centre + QPoint(50, 0)),
                     view->mapToGlobal(QPointF(centre + QPoint(50, 0))), Qt::NoButton, Qt::LeftButton, {});
    QApplication::sendEvent(view, &move);
    QTest::mouseRelease(view, Qt::LeftButton, {}, centre + QPoint(50, 0));
    QVERIFY(view->worldAt(centre).x < centreWorld.x);
    // Fit brings the whole mesh back: a click in the centre is a cell again.
    view->fitToView();
    picked.clear();
    QTest::mouseClick(view, Qt::LeftButton, {}, centre);
    QVERIFY(picked.startsWith("Cell "));
  }

  void errorsComeAsTheCliMessageAndLoseNothing() {
    triangulateAndWait(SwapCriterion::MaxMin);
    const Mesh mesh = window_->document()->domain().mesh;
    const std::string dir = test::scratchDirectory("studio_errors");
    test::writeFile(dir + "/bad.input", "0\n3\n0 0\n1 zero\n0 1\n");
    const QString error = window_->openFile(QString::fromStdString(dir + "/bad.input"));
    QVERIFY2(error.contains("bad.input:4:"), qPrintable(error));
    QVERIFY(test::sameMesh(window_->document()->domain().mesh, mesh));  // the document is as it was
    QVERIFY(window_->document()->inputPath().endsWith("case1.input"));
    QVERIFY(!window_->exportVtu("/nonexistent-dir/x.vtu").isEmpty());
  }

  void exportsAndOpeningTheGridBack() {
    triangulateAndWait(SwapCriterion::MaxMin);
    const std::size_t cells = window_->document()->domain().mesh.cellCount();
    const std::string dir = test::scratchDirectory("studio_export");
    QVERIFY(window_->document()->isModified());
    QCOMPARE(window_->exportVtu(QString::fromStdString(dir + "/m.vtu")), QString());
    QVERIFY(window_->document()->isModified());  // a .vtu does not open again as the document
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName((dir + "/m.vtu").c_str());
    reader->Update();
    QCOMPARE(reader->GetOutput()->GetNumberOfCells(), vtkIdType(cells));
    QCOMPARE(window_->exportGrid(QString::fromStdString(dir + "/m.grid")), QString());
    QVERIFY(!window_->document()->isModified());
    QCOMPARE(window_->exportPng(QString::fromStdString(dir + "/m.png")), QString());
    QVERIFY(!QImage(QString::fromStdString(dir + "/m.png")).isNull());
    // The grid opens as a mesh (the -ig file).
    QCOMPARE(window_->openFile(QString::fromStdString(dir + "/m.grid")), QString());
    QVERIFY(window_->document()->hasMesh());
    QCOMPARE(window_->document()->domain().mesh.cellCount(), cells);
  }

  void quittingWithUnsavedChangesAsksFirst() {
    triangulateAndWait(SwapCriterion::MaxMin);
    window_->setBatchMode(false);
    // Answer the question with Cancel: the window stays.
    QTimer::singleShot(200, [] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget()))
        box->button(QMessageBox::Cancel)->click();
    });
    QVERIFY(!window_->close());
    QVERIFY(window_->isVisible());
    // Discard: it closes.
    QTimer::singleShot(200, [] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget()))
        box->button(QMessageBox::Discard)->click();
    });
    QVERIFY(window_->close());
  }

  void domainsTriangulateRefineAndSmoothAsUndoableSteps() {
    QCOMPARE(window_->openFile(QString::fromStdString(test::sourcePath("examples/case3.input"))), QString());
    triangulateAndWait(SwapCriterion::MaxMin);
    QVERIFY(window_->document()->hasMesh());
    QCOMPARE(window_->document()->domain().curves.size(), std::size_t(4));
    const std::size_t initial = window_->document()->domain().mesh.cellCount();
    // The CLI, answering "/" to every question, writes the same mesh.
    const std::string dir = test::scratchDirectory("studio_case3");
    const std::string command = "cd '" + dir + "' && '" HARLEY_EXE "' -i '" +
                                test::sourcePath("examples/case3.input") +
                                "' -o c.grid < /dev/null > out.txt 2>&1";
    QCOMPARE(std::system(command.c_str()), 0);
    QVERIFY(test::readFile(dir + "/out.txt").find("Number of cells " + std::to_string(initial) + "\n") !=
            std::string::npos);

    window_->refinementPanel()->setMaxCells(3001);
    QVERIFY(window_->startRefinement());
    window_->job()->waitForOutcome();
    QTest::qWait(100);
    const Mesh refined = window_->document()->domain().mesh;
    QVERIFY(refined.cellCount() > initial);
    QVERIFY(refined.cellCount() <= 3001);
    std::string why;
    QVERIFY2(refined.isValid(&why), why.c_str());
    QVERIFY(window_->refinementPanel()->passCount() >= 2);  // the live pass table got its lines

    QVERIFY(window_->startSmoothing());
    window_->job()->waitForOutcome();
    QVERIFY(!test::sameMesh(window_->document()->domain().mesh, refined));
    QUndoStack* stack = window_->document()->undoStack();
    QCOMPARE(stack->count(), 3);
    stack->undo();
    QVERIFY(test::sameMesh(window_->document()->domain().mesh, refined));
    stack->undo();
    QCOMPARE(window_->document()->domain().mesh.cellCount(), initial);

    // The grid of the domain exports and reads back with its four curves.
    QCOMPARE(window_->exportGrid(QString::fromStdString(dir + "/studio.grid")), QString());
  }

  // The Refinement panel's curve table: one row per curve with its corners at the panel's corner angle, and
  // a boundary choice that refinement follows (the slat, curve 1, keeps its polygon when Straight).
  void curveTableChoosesWhereEachCurvesNewPointsGo() {
    const std::string input = test::sourcePath("examples/case3.input");
    QCOMPARE(window_->openFile(QString::fromStdString(input)), QString());
    triangulateAndWait(SwapCriterion::MaxMin);
    RefinementPanel* panel = window_->refinementPanel();
    QCOMPARE(panel->curveCount(), 4);
    QCOMPARE(panel->cornerCount(0), 1);   // the slat's trailing edge
    QCOMPARE(panel->cornerCount(3), 0);   // the far-field circle
    panel->setCornerAngle(0.0);           // every point a corner
    QCOMPARE(panel->cornerCount(3), 80);  // its 80 points
    panel->setCornerAngle(kDefaultCornerAngle);
    const auto slatOffPolygon = [&]() {
      const PointInput in = readPointFile(input);
      const std::vector<Point2>& slat = in.curves[0].points;
      const DocumentView m = window_->document()->view();
      std::size_t off = 0;
      for (VertexId v : m.curves[0].vertices) off += test::polygonDistance(m.mesh->point(v), slat) > 1e-12;
      return off;
    };
    panel->setMeasure(ShapeMeasure::MinAngle, 0.0);  // by cell count, so every curve is split
    panel->setMaxCells(20'000);
    QVERIFY(window_->startRefinement());
    window_->job()->waitForOutcome();
    QTest::qWait(50);
    QVERIFY(slatOffPolygon() > 0);
    QCOMPARE(panel->curveCount(), 4);  // the same domain: the table and its choices stay

    window_->document()->undoStack()->undo();
    panel->setCurveBoundary(0, CurveBoundary::Straight);
    // The choice is the refine settings' (what the refinement reads), as the panel shows it.
    const RefineSettings& settings = window_->operationSettings()->refine();
    QCOMPARE(settings.curveBoundary.size(), std::size_t(4));
    QVERIFY(settings.curveBoundary[0] == CurveBoundary::Straight);
    QVERIFY(panel->settings() == settings);
    QVERIFY(window_->startRefinement());
    window_->job()->waitForOutcome();
    QTest::qWait(50);
    QVERIFY(window_->document()->domain().mesh.cellCount() > 10'000);
    QCOMPARE(slatOffPolygon(), std::size_t(0));
  }

  void cancellingRefinementKeepsTheMeshSoFar() {
    QCOMPARE(window_->openFile(QString::fromStdString(test::sourcePath("examples/case3.input"))), QString());
    triangulateAndWait(SwapCriterion::MaxMin);
    const std::size_t initial = window_->document()->domain().mesh.cellCount();
    window_->refinementPanel()->setMeasure(ShapeMeasure::AspectRatio, 0.0);
    window_->refinementPanel()->setMaxCells(3'000'000);
    QVERIFY(window_->startRefinement());
    QTest::qWait(700);
    QVERIFY(window_->job()->isRunning());
    window_->job()->cancel();
    window_->job()->waitForOutcome();
    const Mesh partial = window_->document()->domain().mesh;
    QVERIFY(partial.cellCount() > initial);
    QVERIFY(partial.cellCount() < 3'000'000);
    std::string why;
    QVERIFY2(partial.isValid(&why), why.c_str());
    QCOMPARE(window_->document()->undoStack()->count(), 2);  // triangulate, and the cancelled refinement
  }

  void aBadCurveIsNamedAndShown() {
    const std::string dir = test::scratchDirectory("studio_bad_curve");
    // Curve 2 crosses curve 1.
    test::writeFile(dir + "/cross.input",
                    "2\n4\n0.2 0.2\n0.6 0.2\n0.6 0.6\n0.2 0.6\n4\n0 0\n0.5 0\n0.5 1\n0 1\n");
    QCOMPARE(window_->openFile(QString::fromStdString(dir + "/cross.input")), QString());
    bool failed = false;
    QString message;
    connect(window_->job(), &EngineJob::failed, [&](const QString&, const QString& m) {
      failed = true;
      message = m;
    });
    QVERIFY(window_->startTriangulation(SwapCriterion::MaxMin));
    window_->job()->waitForOutcome();
    QVERIFY(failed);
    QVERIFY2(message.contains("cross.input:") && message.contains("curve"), qPrintable(message));
    // The error carries the curve as data: the one its message names first is drawn red.
    QVERIFY2(message.contains("curve 1 crosses curve 2"), qPrintable(message));
    QCOMPARE(window_->view()->highlightedCurve(), 0);
    QVERIFY(!window_->document()->hasMesh());
    // Triangulating again clears it.
    QCOMPARE(window_->openFile(QString::fromStdString(test::sourcePath("examples/case1.input"))), QString());
    QCOMPARE(window_->view()->highlightedCurve(), -1);
  }

  void batchModeSavesAScreenshot() {
    const std::string dir = test::scratchDirectory("studio_batch");
    const std::string shot = dir + "/shot.png";
    const std::string command = "'" HARLEY_STUDIO_EXE "' --open '" +
                                test::sourcePath("examples/case1.input") +
                                "' --triangulate minmax --screenshot '" + shot + "' --quit 2>&1";
    const int status = std::system(command.c_str());
    QVERIFY(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    const QImage image(QString::fromStdString(shot));
    QVERIFY(!image.isNull());
    QVERIFY(fractionNear(image, MeshView::kMeshColour, 12) > 0.10);
    // A bad option is refused.
    const int bad = std::system("'" HARLEY_STUDIO_EXE "' --triangulate sideways --quit > /dev/null 2>&1");
    QVERIFY(WIFEXITED(bad) && WEXITSTATUS(bad) == 2);
  }
};

int main(int argc, char** argv) { return test::runStudioTest<StudioTest>(argc, argv); }

#include "StudioTest.moc"
