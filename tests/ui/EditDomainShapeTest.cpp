// Issue 17 in the studio, with real key and mouse events on the view under Xvfb: the Delete and Move tools
// and the commands refuse an edit that would change the domain's shape, say why (vertex, curve), and make
// it when forced (Ctrl with the tool, --force with the command); a click with the Move tool moves nothing;
// and Refine region leaves no cell at the region's border worse than the mesh was (Case 3), measured here
// from the coordinates, with a report that says what it reached.
#include <QAction>
#include <QStatusBar>
#include <QUndoStack>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "MainWindow.h"
#include "commands/CommandRegistry.h"
#include "io/PointFile.h"
#include "model/EditController.h"
#include "model/EngineJob.h"
#include "model/Picking.h"
#include "panels/RefinementPanel.h"
#include "render/MeshView.h"
#include "support/Generators.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"
#include "tools/EditToolbar.h"
#include "tools/RegionTool.h"

using namespace harley;
using namespace harley::ui;

namespace {

// The smallest angle of every cell, in degrees, by the law of cosines in long double.
long double smallestAngle(const Mesh& m) {
  long double smallest = 180.0L;
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    const Triangle& T = m.triangle(t);
    long double len2[3];
    for (int k = 0; k < 3; ++k) {
      const Point2 &p = m.point(T.v[(k + 1) % 3]), &q = m.point(T.v[(k + 2) % 3]);
      const long double dx = (long double)p.x - q.x, dy = (long double)p.y - q.y;
      len2[k] = dx * dx + dy * dy;
    }
    for (int k = 0; k < 3; ++k) {
      const long double c = (len2[(k + 1) % 3] + len2[(k + 2) % 3] - len2[k]) /
                            (2.0L * std::sqrt(len2[(k + 1) % 3] * len2[(k + 2) % 3]));
      smallest = std::min(smallest,
                          std::acos(std::clamp(c, -1.0L, 1.0L)) * 180.0L / std::numbers::pi_v<long double>);
    }
  }
  return smallest;
}

VertexId vertexAt(const Mesh& m, const Point2& p) {
  for (VertexId v = 0; v < m.vertexCount(); ++v)
    if (m.point(v) == p) return v;
  return kNoId;
}

}  // namespace

class EditDomainShapeTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;

  Document* doc() { return window_->document(); }
  const Mesh& mesh() { return doc()->domain().mesh; }
  MeshView* view() { return window_->view(); }
  EditToolbar* editing() { return window_->editing(); }
  EditController* controller() { return editing()->controller(); }
  QPoint pixelOf(const Point2& p) { return view()->widgetAt(p).toPoint(); }
  QString status() { return window_->statusBar()->currentMessage(); }
  std::vector<Point2> points() { return mesh().points(); }

  void chooseTool(Qt::Key key, EditToolbar::Tool expected) {
    view()->setFocus();
    QTest::keyClick(view(), key);
    QCOMPARE(editing()->tool(), expected);
  }
  void checkValid() {
    std::string why;
    QVERIFY2(mesh().isValid(&why), why.c_str());
  }
  void zoomTo(const Point2& lo, const Point2& hi) {
    view()->zoomToBox(lo, hi);
    QTest::qWait(20);
  }

  // A vertex's number in the exported grid, as the editing messages give it (model/Picking.h).
  std::size_t gridNumber(VertexId v) { return gridVertexIds(window_->document()->view())[v]; }

 private slots:
  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->setBatchMode(true);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    // A square with a square hole, 120 random points (none within 0.05 of the outer sides).
    PointInput input;
    input.curves.push_back({{{1.5, 1.5}, {1.5, 2.5}, {2.5, 2.5}, {2.5, 1.5}}, {}});
    input.curves.push_back({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {}});
    input.interior = test::uniformPoints(120, 5, 0.05, 3.95);
    doc()->replaceInput(std::move(input), "generated");
    QVERIFY(window_->startTriangulation(SwapCriterion::MaxMin));
    window_->job()->waitForOutcome();
    QTRY_VERIFY(doc()->hasMesh());
    // Curve points next to the corner (4, 0), so that deleting it is possible (nothing is cut off), and
    // one in the middle of the bottom side: all exactly on the sides.
    for (const Point2& p : {Point2{3.96, 0.0}, Point2{4.0, 0.04}, Point2{2.0, 0.0}})
      QVERIFY2(controller()->insertVertex(p).ok(), "a curve point was not inserted");
    view()->fitToView();
    QTest::qWait(50);
  }
  void cleanup() { window_.reset(); }

  // Clicking the corner (4, 0) with the Delete tool is refused with the reason; Ctrl+click deletes it.
  void deleteToolRefusesACornerAndCtrlForcesIt() {
    zoomTo({3.8, -0.1}, {4.1, 0.2});
    chooseTool(Qt::Key_D, EditToolbar::Tool::Delete);
    const VertexId corner = vertexAt(mesh(), {4.0, 0.0});
    QVERIFY(corner != kNoId);
    const std::vector<Point2> before = points();
    const int steps = doc()->undoStack()->count();
    QTest::mouseClick(view(), Qt::LeftButton, {}, pixelOf({4.0, 0.0}));
    QCOMPARE(points().size(), before.size());
    QCOMPARE(vertexAt(mesh(), {4.0, 0.0}), corner);
    QCOMPARE(doc()->undoStack()->count(), steps);
    QVERIFY2(status().startsWith("Refused") &&
                 status().contains(QString("vertex %1 is a corner of curve 2").arg(gridNumber(corner))) &&
                 status().contains("Ctrl"),
             qPrintable(status()));
    QTest::mouseClick(view(), Qt::LeftButton, Qt::ControlModifier, pixelOf({4.0, 0.0}));
    QCOMPARE(points().size(), before.size() - 1);
    QCOMPARE(vertexAt(mesh(), {4.0, 0.0}), kNoId);
    QCOMPARE(doc()->undoStack()->count(), steps + 1);
    checkValid();
    doc()->undoStack()->undo();
    QVERIFY(points() == before);
  }

  // The commands: refused with the typed reason, made with --force, which help shows.
  void deleteCommandTakesForce() {
    for (const char* name : {"delete-vertex", "move-vertex"}) {
      const auto command = window_->commands()->find(name);
      QVERIFY(command);
      QVERIFY2(command->syntax().endsWith(" [--force]") && command->help.contains("--force"),
               qPrintable(command->syntax()));
    }
    const std::size_t n = mesh().vertexCount();
    QVERIFY(!window_->runCommandToEnd("delete-vertex", {"4", "0"}));
    QCOMPARE(mesh().vertexCount(), n);
    const EditResult r = controller()->deleteVertexNear({4.0, 0.0});
    QCOMPARE(r.refusal, EditRefusal::ChangesDomain);
    QCOMPARE(r.curve, 1u);
    QVERIFY(window_->runCommandToEnd("delete-vertex", {"4", "0", "--force"}));
    QCOMPARE(mesh().vertexCount(), n - 1);
    checkValid();
    // A move of a corner too.
    const std::size_t m = mesh().vertexCount();
    const Point2 was = mesh().point(controller()->nearestVertex({4.0, 4.0}));
    QVERIFY(!window_->runCommandToEnd("move-vertex", {"4", "4", "3.9", "3.95"}));
    QCOMPARE(mesh().point(controller()->nearestVertex({4.0, 4.0})), was);
    QCOMPARE(mesh().vertexCount(), m);
  }

  // A plain click with the Move tool near a curve point moves nothing; a drag slides it along its side,
  // exactly on it.
  void moveToolClickMovesNoBoundaryVertex() {
    zoomTo({1.7, -0.2}, {2.3, 0.4});
    chooseTool(Qt::Key_M, EditToolbar::Tool::Move);
    const VertexId v = vertexAt(mesh(), {2.0, 0.0});
    QVERIFY(v != kNoId);
    const std::vector<Point2> before = points();
    const int steps = doc()->undoStack()->count();
    // Within the grab distance of the vertex, inside the domain.
    QTest::mouseClick(view(), Qt::LeftButton, {}, pixelOf({2.0, 0.0}) + QPoint(5, -6));
    QVERIFY(points() == before);
    QCOMPARE(doc()->undoStack()->count(), steps);
    // A drag along the side: the point stays exactly on it.
    const QPoint from = pixelOf({2.0, 0.0}), to = from + QPoint(40, -7);
    QTest::mousePress(view(), Qt::LeftButton, {}, from);
    QTest::mouseMove(view(), from + QPoint(10, -2));
    QTest::mouseMove(view(), to);
    QTest::mouseRelease(view(), Qt::LeftButton, {}, to);
    QCOMPARE(doc()->undoStack()->count(), steps + 1);
    QCOMPARE(mesh().point(v).y, 0.0);
    QVERIFY(mesh().point(v).x > 2.0);
    checkValid();
  }

  // Dragging a corner is refused with the reason; with Ctrl held it slides as before.
  void moveToolRefusesACornerAndCtrlForcesIt() {
    zoomTo({3.8, -0.1}, {4.1, 0.2});
    chooseTool(Qt::Key_M, EditToolbar::Tool::Move);
    const VertexId corner = vertexAt(mesh(), {4.0, 0.0});
    const std::vector<Point2> before = points();
    const QPoint from = pixelOf({4.0, 0.0}), to = pixelOf({3.985, 0.005});
    QVERIFY((to - from).manhattanLength() > 10);
    QTest::mousePress(view(), Qt::LeftButton, {}, from);
    QTest::mouseMove(view(), to);
    QTest::mouseRelease(view(), Qt::LeftButton, {}, to);
    QVERIFY(points() == before);
    QVERIFY2(status().contains(QString("vertex %1 is a corner of curve 2").arg(gridNumber(corner))),
             qPrintable(status()));
    QTest::mousePress(view(), Qt::LeftButton, Qt::ControlModifier, from);
    QTest::mouseMove(view(), to);
    QTest::mouseRelease(view(), Qt::LeftButton, Qt::ControlModifier, to);
    QVERIFY2(!(mesh().point(corner) == Point2{4.0, 0.0}), qPrintable(status()));
    checkValid();
  }

  // Case 3 refined to 25 degrees, a box drawn round the three elements, refined there to 30 with at most
  // 3000 new cells: no cell of the mesh below min(25-degree mesh's smallest angle, 30), and the report
  // tells what it reached. Before the fix the mesh's smallest angle fell to 9.65 degrees.
  void regionRefinementKeepsCase3sQualityAtTheBorder() {
    doc()->replaceInput(readPointFile(test::sourcePath("examples/case3.input")), "case3.input");
    QVERIFY(window_->startTriangulation(SwapCriterion::MaxMin));
    window_->job()->waitForOutcome();
    QTRY_VERIFY(doc()->hasMesh());
    window_->refinementPanel()->setMeasure(ShapeMeasure::MinAngle, 25.0);
    window_->refinementPanel()->setMaxCells(0);
    QVERIFY(window_->startRefinement());
    window_->job()->waitForOutcome();
    QTRY_VERIFY(!window_->job()->isRunning());
    const long double before = smallestAngle(mesh());
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    const auto& curves = curveVertices(doc()->domain().curves);
    for (std::size_t k = 0; k + 1 < curves.size(); ++k)
      for (VertexId v : curves[k]) {
        x0 = std::min(x0, mesh().point(v).x);
        x1 = std::max(x1, mesh().point(v).x);
        y0 = std::min(y0, mesh().point(v).y);
        y1 = std::max(y1, mesh().point(v).y);
      }
    const double mx = 0.05 * (x1 - x0), my = 0.05 * (y1 - y0);
    zoomTo({x0 - 4 * mx, y0 - 4 * my}, {x1 + 4 * mx, y1 + 4 * my});
    chooseTool(Qt::Key_B, EditToolbar::Tool::BoxRegion);
    const QPoint from = pixelOf({x0 - mx, y1 + my}), to = pixelOf({x1 + mx, y0 - my});
    QTest::mousePress(view(), Qt::LeftButton, {}, from);
    QTest::mouseMove(view(), (from + to) / 2);
    QTest::mouseMove(view(), to);
    QTest::mouseRelease(view(), Qt::LeftButton, {}, to);
    QVERIFY(editing()->boxTool()->region());
    window_->refinementPanel()->setMeasure(ShapeMeasure::MinAngle, 30.0);
    window_->refinementPanel()->setMaxCells(3000);
    const std::size_t cells = mesh().cellCount();
    editing()->refineRegionAction()->trigger();
    window_->job()->waitForOutcome();
    QTRY_VERIFY(!window_->job()->isRunning());
    QTRY_VERIFY(mesh().cellCount() > cells);
    checkValid();
    const long double after = smallestAngle(mesh());
    const QString note = doc()->state().note;
    qInfo("smallest angle %.3f before, %.3f after: %s", double(before), double(after), qPrintable(note));
    QVERIFY2(after >= std::min<long double>(before, 30.0L) - 1e-9L, qPrintable(note));
    // The report gives the figures it reached, the whole mesh's among them.
    QVERIFY2(note.contains("in the whole mesh") || note.contains("the whole mesh's"), qPrintable(note));
  }
};

int main(int argc, char** argv) {
  return test::runStudioTest<EditDomainShapeTest>(argc, argv,
                                                  [] { QApplication::setAttribute(Qt::AA_Use96Dpi); });
}
#include "EditDomainShapeTest.moc"
