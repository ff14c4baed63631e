// The studio with a flow solution (manual Case 4), on a real window under Xvfb: open a grid and its solution
// (menu, drop, command line), colour by the flow scalars, contours, picking, the solution following undo,
// the Adapt panel against the engine and the CLI, "Adapt again", cancellation, the exports, the camera kept
// across document changes, and the batch mode end to end. Every grid and solution is made here, by the
// engine, from fields written out in the test.
#include <sys/wait.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <QApplication>
#include <QMessageBox>
#include <QMimeData>
#include <QTimer>
#include <QUrl>
#include <QWheelEvent>
#include <QtTest>
#include <cmath>
#include <filesystem>
#include <functional>
#include <regex>

#include "BatchRun.h"
#include "MainWindow.h"
#include "domain/DomainTriangulation.h"
#include "io/GridFile.h"
#include "io/SolutionFile.h"
#include "model/EngineJob.h"
#include "panels/AdaptPanel.h"
#include "panels/DisplayPanel.h"
#include "render/MeshView.h"
#include "solution/Adaptation.h"
#include "support/SameMesh.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

using Field = std::function<Conserved(const Point2&)>;

// Linear in every conserved variable: P1 interpolation reproduces it exactly.
Conserved linearField(const Point2& p) {
  return {1.0 + 0.2 * p.x + 0.1 * p.y, 0.5 + 0.1 * p.x, -0.1 + 0.05 * p.y, 3.0 + 0.3 * p.x + 0.2 * p.y};
}

// A smoothed oblique jump in density at constant velocity and pressure: something to adapt to.
Conserved jumpField(const Point2& p) {
  const double rho = 1.5 + 0.5 * std::tanh((p.x - 0.8 - 0.3 * p.y) / 0.08);
  const double u = 1.0, v = 0.0, pressure = 1.0, gamma = kDefaultGamma;
  return {rho, rho * u, rho * v, pressure / (gamma - 1.0) + 0.5 * rho * (u * u + v * v)};
}

struct Case {
  std::string grid, solution;
  Grid g;
  Solution s;
};

// The rectangle [0,2] x [0,1] with `interior` random points, triangulated by the engine and written as a
// grid, and the field sampled at its points written as a solution file.
Case makeCase(const std::string& dir, const Field& field, std::size_t interior = 250,
              SolutionEncoding encoding = {}) {
  Case c;
  c.g = test::rectangleGrid(interior, 97);
  c.grid = dir + "/square.grid";
  writeGridFile(c.grid, c.g);
  c.s.fsmach = 0.85;
  c.s.alpha = 1.25;
  c.s.re = 1e6;
  c.s.time = 0.5;
  for (const Point2& p : c.g.points) c.s.values.push_back(field(p));
  c.s.encoding = encoding;
  c.solution = dir + "/square.soln";
  writeSolutionFile(c.solution, c.s, encoding);
  return c;
}

bool near(const Conserved& a, const Conserved& b, double tolerance) {
  return std::abs(a.rho - b.rho) <= tolerance && std::abs(a.rhoU - b.rhoU) <= tolerance &&
         std::abs(a.rhoV - b.rhoV) <= tolerance && std::abs(a.E - b.E) <= tolerance;
}

// Pixels within `tolerance` of a colour.
std::size_t pixelsNear(const QImage& image, const double rgb[3], int tolerance) {
  std::size_t n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      n += std::abs(c.red() - int(rgb[0] * 255)) <= tolerance &&
           std::abs(c.green() - int(rgb[1] * 255)) <= tolerance &&
           std::abs(c.blue() - int(rgb[2] * 255)) <= tolerance;
    }
  return n;
}

std::size_t differentPixels(const QImage& a, const QImage& b) {
  if (a.size() != b.size()) return std::size_t(a.width()) * a.height();
  std::size_t n = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) n += a.pixel(x, y) != b.pixel(x, y);
  return n;
}

void saveForInspection(const QImage& image, const QString& name) {
  image.save(QCoreApplication::applicationDirPath() + "/SolutionStudioTest-" + name + ".png");
}

// The engine alone, as a caller of the API would adapt the grid: the oracle the panel is compared with.
AdaptiveDomain adaptDirectly(const Case& c, const AdaptationOptions& options) {
  AdaptiveDomain adaptive = adaptiveDomainFromGrid(readGridFile(c.grid), readSolutionFile(c.solution));
  const InputSolution input(adaptive.domain.mesh, adaptive.values);
  adaptDomain(adaptive.domain, adaptive.values, input, options);
  return adaptive;
}

}  // namespace

class SolutionStudioTest : public QObject, test::StudioWindowFixture {
  Q_OBJECT

 private:
  void openCase(const Case& c) {
    QCOMPARE(window_->openFile(QString::fromStdString(c.grid)), QString());
    QCOMPARE(window_->openSolution(QString::fromStdString(c.solution)), QString());
    QVERIFY(window_->document()->state().solution != nullptr);
  }
  void adaptAndWait(bool again = false) {
    QVERIFY(again ? window_->startAdaptAgain() : window_->startAdaptation());
    window_->job()->waitForOutcome();
    QVERIFY(!window_->job()->isRunning());
    QTest::qWait(50);  // the queued pass lines
  }

 private slots:
  void init() { QVERIFY(openWindow()); }
  void cleanup() { closeWindow(); }

  void openingASolutionPutsItOnTheGridAndFollowsUndo() {
    const Case c = makeCase(dir_, linearField);
    QCOMPARE(window_->openFile(QString::fromStdString(c.grid)), QString());
    QVERIFY(window_->openSolutionAction()->isEnabled());
    QVERIFY(!window_->document()->state().solution);
    const Mesh mesh = window_->document()->domain().mesh;
    QCOMPARE(window_->openSolution(QString::fromStdString(c.solution)), QString());
    const DocumentView m = window_->document()->view();
    QVERIFY(m.solution != nullptr);
    QVERIFY(test::sameMesh(*m.mesh, mesh));  // the same mesh, now with its solution
    QCOMPARE(m.solution->values.size(), std::size_t(mesh.vertexCount()));
    // Mesh vertex i is grid point i: its value is the file's i-th, and the field at its position.
    for (std::size_t i = 0; i < c.g.points.size(); ++i) {
      QVERIFY(m.solution->values[i] == c.s.values[i]);
      QVERIFY(mesh.point(VertexId(i)) == c.g.points[i]);
    }
    QCOMPARE(m.solution->header.fsmach, 0.85);
    QCOMPARE(m.solution->header.re, 1e6);
    QVERIFY(!window_->document()->isModified());  // opening is nothing to save
    const auto solution = m.solution;

    QUndoStack* stack = window_->document()->undoStack();
    QCOMPARE(stack->count(), 1);
    stack->undo();
    QVERIFY(!window_->document()->state().solution);
    QVERIFY(test::sameMesh(window_->document()->domain().mesh, mesh));
    stack->redo();
    QCOMPARE(window_->document()->state().solution.get(), solution);

    // A smoothing step keeps the solution, re-interpolated, and undo brings the original back.
    QVERIFY(window_->startSmoothing());
    window_->job()->waitForOutcome();
    QVERIFY(window_->document()->state().solution.get() != solution);
    QVERIFY(window_->document()->state().solution != nullptr);
    QVERIFY(!window_->openSolutionAction()->isEnabled());  // the mesh is no longer the grid as read
    stack->undo();
    QCOMPARE(window_->document()->state().solution.get(), solution);
    QVERIFY(window_->openSolutionAction()->isEnabled());
  }

  void aBadSolutionIsNamedAndLosesNothing() {
    const Case c = makeCase(dir_, linearField);
    QVERIFY(window_->openSolution(QString::fromStdString(c.solution)).contains("open the grid first"));
    QCOMPARE(window_->openFile(QString::fromStdString(c.grid)), QString());
    const Mesh mesh = window_->document()->domain().mesh;

    // Fewer points than the grid.
    Solution fewer = c.s;
    fewer.values.pop_back();
    writeSolutionFile(dir_ + "/fewer.soln", fewer, {});
    QString error = window_->openSolution(QString::fromStdString(dir_ + "/fewer.soln"));
    QVERIFY2(error.contains("fewer.soln"), qPrintable(error));
    QVERIFY2(error.contains(QString::number(c.g.points.size())), qPrintable(error));
    // A truncated binary file: its record is named.
    const std::string bytes = test::readFile(c.solution);
    test::writeFile(dir_ + "/cut.soln", bytes.substr(0, bytes.size() - 20));
    error = window_->openSolution(QString::fromStdString(dir_ + "/cut.soln"));
    QVERIFY2(error.contains("cut.soln") && error.contains("record"), qPrintable(error));
    // A negative density at point 7.
    Solution negative = c.s;
    negative.values[6].rho = -1.0;
    writeSolutionFile(dir_ + "/negative.soln", negative, {});
    error = window_->openSolution(QString::fromStdString(dir_ + "/negative.soln"));
    QVERIFY2(error.contains("negative.soln") && error.contains("7"), qPrintable(error));

    QVERIFY(test::sameMesh(window_->document()->domain().mesh, mesh));
    QVERIFY(!window_->document()->state().solution);
    QCOMPARE(window_->document()->undoStack()->count(), 0);

    // Outside batch mode the message comes as a dialog (here for a dropped file).
    window_->setBatchMode(false);
    QString shown;
    QTimer::singleShot(200, [&] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
        shown = box->text();
        box->accept();
      }
    });
    auto mime = std::make_unique<QMimeData>();
    mime->setUrls({QUrl::fromLocalFile(QString::fromStdString(dir_ + "/fewer.soln"))});
    const QPointF at(window_->rect().center());
    QDragEnterEvent enter(at.toPoint(), Qt::CopyAction, mime.get(), Qt::LeftButton, {});
    QApplication::sendEvent(window_.get(), &enter);
    QDropEvent drop(at, Qt::CopyAction, mime.get(), Qt::LeftButton, {});
    QApplication::sendEvent(window_.get(), &drop);
    QVERIFY2(shown.contains("fewer.soln") && shown.contains("points"), qPrintable(shown));
    QVERIFY(test::sameMesh(window_->document()->domain().mesh, mesh));
    window_->setBatchMode(true);
  }

  void colouringByAFlowScalarChangesThePicture() {
    const Case c = makeCase(dir_, jumpField);
    openCase(c);
    MeshView* view = window_->view();
    // Until the opened mesh is drawn in its uniform colour (no fixed sleep: the condition itself).
    QImage uniform;
    std::size_t meshPixels = 0;
    QTRY_VERIFY((uniform = view->grabImage(), meshPixels = pixelsNear(uniform, MeshView::kMeshColour, 12),
                 meshPixels > std::size_t(uniform.width() * uniform.height() / 10)));
    saveForInspection(uniform, "uniform");

    window_->displayPanel()->setColourBy(ColourBy::byFlow(FlowScalar::Density));
    QTRY_COMPARE(view->colourArrayName(), QString("density"));
    QVERIFY(view->field() && view->field()->location == MeshField::Location::Point);
    // The range is the density's over the grid's points (every point is a cell corner here).
    double lo = 1e300, hi = -1e300;
    for (const Conserved& u : c.s.values) {
      lo = std::min(lo, u.rho);
      hi = std::max(hi, u.rho);
    }
    QCOMPARE(view->field()->min, lo);
    QCOMPARE(view->field()->max, hi);
    QVERIFY2(view->colourBarTitle().startsWith("Density") &&
                 view->colourBarTitle().contains(QString::number(lo, 'g', 4)),
             qPrintable(view->colourBarTitle()));
    const QImage density = view->grabImage();
    saveForInspection(density, "density");
    QVERIFY(pixelsNear(density, MeshView::kMeshColour, 12) < meshPixels / 10);  // the uniform colour gone
    QVERIFY(test::distinctColours(density) > 30);                               // a ramp and a colour bar

    // Pressure is constant in this field: one colour over the cells, unlike the density's.
    window_->displayPanel()->setColourBy(ColourBy::byFlow(FlowScalar::Pressure));
    QTRY_COMPARE(view->colourArrayName(), QString("pressure"));
    const QImage pressure = view->grabImage();
    QVERIFY(differentPixels(density, pressure) > std::size_t(density.width() * density.height() / 10));

    // The measure is a cell field of the Adapt panel's choice.
    window_->adaptPanel()->setMeasure(5);  // density Sobolev
    window_->displayPanel()->setColourBy(ColourBy::byMeasure(window_->adaptPanel()->measure()));
    QTest::qWait(50);
    QVERIFY(view->field() && view->field()->location == MeshField::Location::Cell);
    QVERIFY(view->colourBarTitle().startsWith(QString::fromStdString(solutionMeasureTitle(5))));
    QVERIFY(view->field()->max > 0.0);

    // Mach: |u| / sqrt(gamma p / rho), written out here.
    window_->displayPanel()->setColourBy(ColourBy::byFlow(FlowScalar::Mach));
    const Conserved& u0 = c.s.values[0];
    const double p0 = 0.4 * (u0.E - 0.5 * (u0.rhoU * u0.rhoU + u0.rhoV * u0.rhoV) / u0.rho);
    const double mach0 = std::hypot(u0.rhoU, u0.rhoV) / u0.rho / std::sqrt(1.4 * p0 / u0.rho);
    QVERIFY(std::abs(view->field()->values[0] - mach0) < 1e-12);

    // Undoing the solution takes the flow colours with it, and redo brings them back.
    window_->document()->undoStack()->undo();
    QVERIFY(!view->field());
    QVERIFY(view->colourArrayName().isEmpty());
    window_->document()->undoStack()->redo();
    QCOMPARE(view->colourArrayName(), QString("mach"));
  }

  void contourLinesAreDrawnAndFollowTheLevels() {
    const Case c = makeCase(dir_, linearField);
    openCase(c);
    MeshView* view = window_->view();
    window_->displayPanel()->setColourBy(ColourBy::byFlow(FlowScalar::Density));
    QTest::qWait(50);
    const QImage without = view->grabImage();
    QCOMPARE(view->contourLineCount(), 0LL);
    window_->displayPanel()->setContours(true, 4);
    const long long four = view->contourLineCount();
    QVERIFY(four > 0);
    QTest::qWait(50);
    const QImage with = view->grabImage();
    saveForInspection(with, "contours");
    // The lines are black over the coloured cells.
    QVERIFY(pixelsNear(with, MeshView::kContourColour, 8) >
            pixelsNear(without, MeshView::kContourColour, 8) + 50);
    window_->displayPanel()->setContours(true, 16);
    const long long sixteen = view->contourLineCount();
    QVERIFY2(sixteen > 2 * four,
             qPrintable(QString("%1 segments for 16 levels, %2 for 4").arg(sixteen).arg(four)));
    window_->displayPanel()->setContours(false, 16);
    QCOMPARE(view->contourLineCount(), 0LL);
  }

  void pickingInterpolatesTheSolution() {
    const Case c = makeCase(dir_, linearField);
    openCase(c);
    MeshView* view = window_->view();
    window_->displayPanel()->setColourBy(ColourBy::byFlow(FlowScalar::Density));
    for (const Point2 at : {Point2{0.31, 0.27}, Point2{1.73, 0.61}, Point2{1.0, 0.5}}) {
      const MeshView::Probe probe = view->probe(at);
      QVERIFY(probe.inCell);
      QVERIFY(probe.u.has_value());
      // Linear in U, so barycentric interpolation gives the field itself.
      QVERIFY(near(*probe.u, linearField(at), 1e-12));
      QVERIFY(probe.fieldValue && std::abs(*probe.fieldValue - linearField(at).rho) < 1e-12);
    }
    QVERIFY(!view->probe({3.0, 0.5}).inCell);
    // A click says so in words.
    QString picked;
    connect(view, &MeshView::picked, [&](const QString& text) { picked = text; });
    QTest::qWait(50);
    QTest::mouseClick(view, Qt::LeftButton, {}, view->rect().center());
    QVERIFY2(picked.contains("rho ") && picked.contains("Mach "), qPrintable(picked));
  }

  void theCameraStaysWhenTheDocumentChanges() {
    const Case c = makeCase(dir_, linearField);
    QCOMPARE(window_->openFile(QString::fromStdString(c.grid)), QString());
    MeshView* view = window_->view();
    QTest::qWait(50);
    const QPoint corner = view->rect().center() + QPoint(40, -30);
    const Point2 fitted = view->worldAt(corner);
    QWheelEvent wheel(corner, view->mapToGlobal(corner), {}, {0, 360}, Qt::NoButton, {}, Qt::NoScrollPhase,
                      false);
    QApplication::sendEvent(view, &wheel);
    const Point2 zoomedCentre = view->worldAt(view->rect().center());
    const auto same = [](Point2 a, Point2 b) {
      return std::abs(a.x - b.x) < 1e-12 && std::abs(a.y - b.y) < 1e-12;
    };
    QCOMPARE(window_->openSolution(QString::fromStdString(c.solution)), QString());
    QVERIFY(same(view->worldAt(view->rect().center()), zoomedCentre));
    QVERIFY(window_->startSmoothing());
    window_->job()->waitForOutcome();
    QVERIFY(same(view->worldAt(view->rect().center()), zoomedCentre));
    window_->document()->undoStack()->undo();
    QVERIFY(same(view->worldAt(view->rect().center()), zoomedCentre));
    // A new file is fitted again; so is the Fit action.
    QCOMPARE(window_->openFile(QString::fromStdString(c.grid)), QString());
    QVERIFY(same(view->worldAt(corner), fitted));
    QApplication::sendEvent(view, &wheel);
    view->fitToView();
    QVERIFY(same(view->worldAt(corner), fitted));
  }

  void adaptEqualsTheEngineAndTheCli() {
    const Case c = makeCase(dir_, jumpField);
    openCase(c);
    AdaptPanel* panel = window_->adaptPanel();
    panel->setMeasure(6);
    panel->setPower(0.5);
    panel->setMaxError(0.0);
    panel->setMaxCells(1500);
    const std::size_t before = window_->document()->domain().mesh.cellCount();
    adaptAndWait();
    const DocumentView m = window_->document()->view();
    QVERIFY(m.mesh->cellCount() > before);
    QVERIFY(m.mesh->cellCount() <= 1500);
    QVERIFY(panel->passCount() >= 2);
    QCOMPARE(m.solution->cycle, 1);
    QCOMPARE(m.solution->values.size(), std::size_t(m.mesh->vertexCount()));
    std::string why;
    QVERIFY2(m.mesh->isValid(&why), why.c_str());

    // The engine alone, with the same options.
    AdaptationOptions options;
    options.measure.ival = 6;
    options.measure.power = 0.5;
    options.maxCells = 1500;
    const AdaptiveDomain direct = adaptDirectly(c, options);
    QCOMPARE(m.mesh->cellCount(), direct.domain.mesh.cellCount());
    QCOMPARE(m.mesh->vertexCount(), direct.domain.mesh.vertexCount());
    QVERIFY(m.solution->values == direct.values);

    // The CLI, and the files: the studio's exports are the CLI's outputs.
    QCOMPARE(window_->exportGrid(QString::fromStdString(dir_ + "/studio.grid")), QString());
    QCOMPARE(window_->exportSolution(QString::fromStdString(dir_ + "/studio.soln")), QString());
    const std::string out =
        test::shellOutput("cd '" + dir_ + "' && '" HARLEY_EXE "' -ig '" + c.grid + "' -is '" + c.solution +
                          "' -a -r 6 --power 0.5 --max-cells 1500 -og cli.grid -os cli.soln < /dev/null");
    std::smatch match;
    QVERIFY2(std::regex_search(out, match, std::regex("\nNumber of cells (\\d+)\n")), out.c_str());
    QCOMPARE(std::size_t(std::stoul(match[1])), m.mesh->cellCount());
    QVERIFY(test::readFile(dir_ + "/studio.grid") == test::readFile(dir_ + "/cli.grid"));
    QVERIFY(test::readFile(dir_ + "/studio.soln") == test::readFile(dir_ + "/cli.soln"));
  }

  void adaptAgainIsTheNextCycleOneUndoStepEach() {
    const Case c = makeCase(dir_, jumpField);
    openCase(c);
    const DocumentCopy original = window_->document()->copy();
    AdaptPanel* panel = window_->adaptPanel();
    const std::size_t cells0 = original.domain.mesh.cellCount();
    panel->setMaxCells(2 * cells0);
    QUndoStack* stack = window_->document()->undoStack();
    const int steps = stack->count();
    adaptAndWait();
    const DocumentCopy first = window_->document()->copy();
    QCOMPARE(stack->count(), steps + 1);
    const std::size_t cells1 = first.domain.mesh.cellCount();
    QVERIFY(cells1 > cells0 && cells1 <= 2 * cells0);

    adaptAndWait(true);
    const DocumentCopy second = window_->document()->copy();
    QCOMPARE(stack->count(), steps + 2);
    QCOMPARE(second.state.solution->cycle, 2);
    // The cell limit grew by the first cycle's factor, 2.
    QCOMPARE(panel->maxCells(), std::size_t(std::llround(2.0 * double(cells1))));
    QVERIFY(second.domain.mesh.cellCount() > cells1);
    QVERIFY(second.domain.mesh.cellCount() <= 2 * cells1);
    // The second cycle is the engine's cycle on the first one's result.
    {
      Domain domain;
      domain = first.domain;
      std::vector<Conserved> values = first.state.solution->values;
      const InputSolution input(domain.mesh, values);
      AdaptationOptions options;
      options.maxCells = panel->maxCells();
      adaptDomain(domain, values, input, options);
      QCOMPARE(domain.mesh.cellCount(), second.domain.mesh.cellCount());
      QVERIFY(values == second.state.solution->values);
    }

    stack->undo();
    QVERIFY(test::sameMesh(window_->document()->domain().mesh, first.domain.mesh));
    QVERIFY(window_->document()->state().solution->values == first.state.solution->values);
    stack->undo();
    QVERIFY(test::sameMesh(window_->document()->domain().mesh, original.domain.mesh));
    QVERIFY(window_->document()->state().solution->values == original.state.solution->values);
    stack->redo();
    stack->redo();
    QVERIFY(test::sameMesh(window_->document()->domain().mesh, second.domain.mesh));
  }

  void cancellingAnAdaptationKeepsThePreviousMesh() {
    const Case c = makeCase(dir_, jumpField);
    openCase(c);
    const DocumentCopy before = window_->document()->copy();
    const int steps = window_->document()->undoStack()->count();
    // A limit far beyond what the test waits for, so that the job is still running when it is cancelled
    // (pass lines reach the panel in batches: waiting for one could outlast a smaller adaptation).
    window_->adaptPanel()->setMaxCells(4'000'000);
    bool cancelled = false, progressed = false;
    connect(window_->job(), &EngineJob::cancelled, [&] { cancelled = true; });
    connect(window_->job(), &EngineJob::progress, [&](const QString&, qulonglong done, qulonglong) {
      if (done > 0) progressed = true;
    });
    QVERIFY(window_->startAdaptation());
    QTRY_VERIFY_WITH_TIMEOUT(progressed || window_->adaptPanel()->passCount() >= 1, 20000);  // under way
    QVERIFY(window_->job()->isRunning());
    // Nothing is opened under a running operation (its result would land on another document).
    QVERIFY(window_->openFile(QString::fromStdString(c.grid)).contains("wait for the running operation"));
    QVERIFY(
        window_->openSolution(QString::fromStdString(c.solution)).contains("wait for the running operation"));
    window_->job()->cancel();
    window_->job()->waitForOutcome();
    QVERIFY(cancelled);
    QVERIFY(test::sameMesh(window_->document()->domain().mesh, before.domain.mesh));
    QVERIFY(window_->document()->state().solution->values == before.state.solution->values);
    QCOMPARE(window_->document()->undoStack()->count(), steps);
  }

  void exportsKeepTheEncodingAndTheField() {
    SolutionEncoding bigEndian;
    bigEndian.bigEndian = true;
    const Case c = makeCase(dir_, linearField, 250, bigEndian);
    openCase(c);
    QCOMPARE(window_->document()->state().solution->header.encoding, bigEndian);
    window_->adaptPanel()->setMaxCells(1200);
    adaptAndWait();
    QCOMPARE(window_->exportGrid(QString::fromStdString(dir_ + "/a.grid")), QString());
    QCOMPARE(window_->exportSolution(QString::fromStdString(dir_ + "/a.soln")), QString());
    QCOMPARE(window_->exportVtu(QString::fromStdString(dir_ + "/a.vtu")), QString());
    const Grid grid = readGridFile(dir_ + "/a.grid");
    const Solution solution = readSolutionFile(dir_ + "/a.soln");
    QCOMPARE(grid.cellCount, window_->document()->domain().mesh.cellCount());
    QCOMPARE(solution.values.size(), grid.points.size());
    QCOMPARE(solution.encoding, bigEndian);
    QCOMPARE(solution.fsmach, 0.85);
    QCOMPARE(solution.alpha, 1.25);
    QCOMPARE(solution.time, 0.5);
    // In grid order: every point carries the (linear) field at its position.
    for (std::size_t i = 0; i < grid.points.size(); ++i)
      QVERIFY(near(solution.values[i], linearField(grid.points[i]), 1e-12));

    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName((dir_ + "/a.vtu").c_str());
    reader->Update();
    vtkUnstructuredGrid* vtu = reader->GetOutput();
    QCOMPARE(test::vtuCells(vtu).triangles, static_cast<long long>(grid.cellCount));
    QCOMPARE(test::vtuCells(vtu).lines, static_cast<long long>(grid.boundaryEdges.size()));
    for (const char* name : {"rho", "momentum", "E", "p", "Mach", "s", "H"})
      QVERIFY2(vtu->GetPointData()->GetArray(name), name);
    QVERIFY(vtu->GetCellData()->GetArray(solutionMeasureTitle(6).c_str()));
    // The .vtu's points are the mesh's vertices: its rho is the field at each.
    for (vtkIdType k = 0; k < vtu->GetNumberOfPoints(); k += 7) {
      double q[3];
      vtu->GetPoint(k, q);
      if (q[0] < 0 || q[0] > 2 || q[1] < 0 || q[1] > 1) continue;  // the box corners round the domain
      QVERIFY(std::abs(vtu->GetPointData()->GetArray("rho")->GetTuple1(k) - linearField({q[0], q[1]}).rho) <
              1e-12);
    }
  }

  void droppedFilesAreToldApartByContent() {
    SolutionEncoding ascii;
    ascii.kind = SolutionEncoding::Kind::Ascii;
    const Case c = makeCase(dir_, linearField);
    writeSolutionFile(dir_ + "/ascii.soln", c.s, ascii);
    test::writeFile(dir_ + "/points.input", "1\n4\n0 0\n1 0\n1 1\n0 1\n");
    QCOMPARE(MainWindow::fileKind(QString::fromStdString(c.grid)), FileKind::Grid);
    QCOMPARE(MainWindow::fileKind(QString::fromStdString(c.solution)), FileKind::Solution);
    QCOMPARE(MainWindow::fileKind(QString::fromStdString(dir_ + "/ascii.soln")), FileKind::Solution);
    QCOMPARE(MainWindow::fileKind(QString::fromStdString(dir_ + "/points.input")), FileKind::Points);

    // The solution first in the list: the grid is still opened first.
    const auto mimeData = std::make_unique<QMimeData>();
    QMimeData* mime = mimeData.get();
    mime->setUrls({QUrl::fromLocalFile(QString::fromStdString(dir_ + "/ascii.soln")),
                   QUrl::fromLocalFile(QString::fromStdString(c.grid))});
    // As Qt delivers a drop: an enter the window accepts (which makes it the drop's target), then the drop.
    const QPointF at(window_->rect().center());
    QDragEnterEvent enter(at.toPoint(), Qt::CopyAction, mime, Qt::LeftButton, {});
    QApplication::sendEvent(window_.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(at, Qt::CopyAction, mime, Qt::LeftButton, {});
    QApplication::sendEvent(window_.get(), &drop);
    QVERIFY(drop.isAccepted());
    QVERIFY(window_->document()->hasMesh());
    QVERIFY(window_->document()->state().solution != nullptr);
    QVERIFY(window_->document()->state().solution->header.encoding == ascii);
    QCOMPARE(window_->document()->domain().mesh.cellCount(), c.g.cellCount);
  }

  void batchModeOpensColoursAdaptsAndExports() {
    const Case c = makeCase(dir_, jumpField);
    // The same adaptation by the engine: the batch's exports must hold it.
    AdaptationOptions options;
    options.measure.ival = 6;
    options.measure.power = 0.25;
    options.maxCells = 1300;
    const AdaptiveDomain direct = adaptDirectly(c, options);
    const std::string shot = dir_ + "/shot.png";
    const std::string out = test::shellOutput(
        "'" HARLEY_STUDIO_EXE "' --open-grid '" + c.grid + "' --open-solution '" + c.solution +
        "' --colour-by density --contours 8 --adapt 6 --power 0.25 --max-cells 1300 --export-grid '" + dir_ +
        "/b.grid' --export-solution '" + dir_ + "/b.soln' --export-vtu '" + dir_ + "/b.vtu' --screenshot '" +
        shot + "' --quit; echo exit=$?");
    QVERIFY2(out.find("exit=0") != std::string::npos, out.c_str());
    const Grid grid = readGridFile(dir_ + "/b.grid");
    QCOMPARE(grid.cellCount, direct.domain.mesh.cellCount());
    const Solution solution = readSolutionFile(dir_ + "/b.soln");
    QCOMPARE(solution.values.size(), grid.points.size());
    QVERIFY(std::filesystem::exists(dir_ + "/b.vtu"));
    const QImage image(QString::fromStdString(shot));
    QVERIFY(!image.isNull());
    QVERIFY(test::distinctColours(image) > 30);
    QVERIFY(pixelsNear(image, MeshView::kContourColour, 8) > 50);  // the contour lines

    // The command line form harley-studio GRID SOLN.
    BatchRequest request;
    QCOMPARE(parseBatchRequest({"harley-studio", "g.grid", "s.soln"}, request), QString());
    QCOMPARE(request.lines.size(), std::size_t(2));
    QCOMPARE(request.lines[0].text, QString("open g.grid"));
    QCOMPARE(request.lines[1].text, QString("open-solution s.soln"));
    BatchRequest colour;
    QCOMPARE(parseBatchRequest({"harley-studio", "--colour", "aspect-ratio"}, colour), QString());
    QCOMPARE(colour.lines.at(0).text, QString("colour-by aspect-ratio"));
    // A value the command refuses is refused before anything runs.
    const auto refused = [this](const QStringList& arguments) {
      BatchRequest r;
      const QString structure = parseBatchRequest(arguments, r);
      return !structure.isEmpty() ? structure : checkBatchLines(*window_->commands(), r);
    };
    QVERIFY(!refused({"harley-studio", "--colour-by", "sideways"}).isEmpty());
    QVERIFY(!refused({"harley-studio", "--adapt", "11"}).isEmpty());
    QVERIFY(refused({"harley-studio", "--adapt", "3", "--power", "1.5"}).contains("--power 1.5"));
    QVERIFY(refused({"harley-studio", "--power", "0.5"}).contains("--adapt IVAL"));  // no adapt to give it to
    // A bad solution in batch mode (here in this window, as the executable runs it): the batch fails and
    // the document stays.
    BatchRequest bad;
    QCOMPARE(parseBatchRequest({"harley-studio", "--open-grid", QString::fromStdString(c.grid),
                                "--open-solution", QString::fromStdString(c.grid)},
                               bad),
             QString());
    QCOMPARE(runBatch(*window_, bad), 1);
    QVERIFY(window_->document()->hasMesh());
    QVERIFY(!window_->document()->state().solution);
  }
};

int main(int argc, char** argv) { return test::runStudioTest<SolutionStudioTest>(argc, argv); }

#include "SolutionStudioTest.moc"
