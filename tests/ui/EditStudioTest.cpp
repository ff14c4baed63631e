// Editing in the studio as a user does it, on a real window under Xvfb: each tool of the editing toolbar
// driven by real key and mouse events on the view (model coordinates mapped to widget pixels through the
// camera), the mesh checked against what the click asked for and Mesh::isValid(); refusals leave the mesh
// bit for bit as it was and say why; undo and redo give identical meshes; the Properties panel shows what
// the test computes itself; the view's data after an edit equals a rebuild's; the camera stays.
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <QAction>
#include <QLabel>
#include <QRegularExpression>
#include <QStatusBar>
#include <QUndoStack>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "MainWindow.h"
#include "edit/EditStep.h"
#include "io/GridFile.h"
#include "io/SolutionFile.h"
#include "mesh/GridConversion.h"
#include "model/EditController.h"
#include "model/EngineJob.h"
#include "panels/ConsolePanel.h"
#include "panels/LogPanel.h"
#include "panels/PropertiesPanel.h"
#include "panels/RefinementPanel.h"
#include "render/DisplayOptions.h"
#include "render/MeshView.h"
#include "support/Generators.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"
#include "tools/EditToolbar.h"
#include "tools/MoveTool.h"
#include "tools/RegionTool.h"
#include "vtk/MeshToVtk.h"

using namespace harley;
using namespace harley::ui;

namespace {

// A deep copy of what the document holds, to compare bit for bit.
struct State {
  std::vector<Point2> points;
  std::vector<Triangle> triangles;
  std::vector<std::uint8_t> flags;
  std::vector<std::vector<VertexId>> curves;
  std::vector<Conserved> solution;
};

State capture(const Document& d) {
  State s;
  const Mesh& m = d.domain().mesh;
  s.points = m.points();
  s.triangles = m.triangles();
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) s.flags.push_back(m.flags(t));
  s.curves = curveVertices(d.domain().curves);
  if (d.state().solution) s.solution = d.state().solution->values;
  return s;
}

bool same(const State& a, const State& b) {
  if (a.points.size() != b.points.size() || a.triangles.size() != b.triangles.size()) return false;
  for (std::size_t k = 0; k < a.points.size(); ++k)
    if (a.points[k].x != b.points[k].x || a.points[k].y != b.points[k].y) return false;
  for (std::size_t k = 0; k < a.triangles.size(); ++k)
    if (a.triangles[k].v != b.triangles[k].v || a.triangles[k].n != b.triangles[k].n) return false;
  return a.flags == b.flags && a.curves == b.curves && a.solution == b.solution;
}

// The vertices of cells (the box corners round a domain are in none).
std::set<VertexId> cellVertices(const Mesh& m) {
  std::set<VertexId> out;
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t)
    if (m.isCell(t))
      for (VertexId v : m.triangle(t).v) out.insert(v);
  return out;
}

bool onCurve(const Document& d, VertexId v) {
  for (const auto& c : curveVertices(d.domain().curves))
    if (std::find(c.begin(), c.end(), v) != c.end()) return true;
  return false;
}

double dist(const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

double distanceToSegment(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return dist(p, {a.x + t * dx, a.y + t * dy});
}

bool hasEdge(const Mesh& m, VertexId a, VertexId b) {
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    const Triangle& T = m.triangle(t);
    if (T.indexOf(a) >= 0 && T.indexOf(b) >= 0) return true;
  }
  return false;
}

}  // namespace

class EditStudioTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;

  Document* doc() { return window_->document(); }
  const Mesh& mesh() { return doc()->domain().mesh; }
  MeshView* view() { return window_->view(); }
  EditToolbar* editing() { return window_->editing(); }

  // The pixel a world point is drawn at, and the world point a click on that pixel means.
  QPoint pixelOf(const Point2& p) { return view()->widgetAt(p).toPoint(); }
  Point2 clickPoint(const Point2& p) { return view()->worldAt(QPointF(pixelOf(p))); }

  void chooseTool(Qt::Key key, EditToolbar::Tool expected) {
    view()->setFocus();
    QTest::keyClick(view(), key);
    QCOMPARE(editing()->tool(), expected);
    QVERIFY(editing()->toolAction(expected)->isChecked());
  }

  void click(const Point2& at) { QTest::mouseClick(view(), Qt::LeftButton, {}, pixelOf(at)); }

  void checkValid() {
    std::string why;
    QVERIFY2(mesh().isValid(&why), why.c_str());
  }

  // The view's render data equals a rebuild's from the mesh (points in mesh order, cells in slot order).
  void checkViewData() {
    vtkPolyData* data = view()->meshData();
    QVERIFY(data);
    vtkSmartPointer<vtkPolyData> rebuilt = vtkio::meshToPolyData(mesh(), false);
    QCOMPARE(data->GetNumberOfPoints(), rebuilt->GetNumberOfPoints());
    for (vtkIdType k = 0; k < data->GetNumberOfPoints(); ++k) {
      double a[3], b[3];
      data->GetPoint(k, a);
      rebuilt->GetPoint(k, b);
      QVERIFY(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]);
    }
    vtkCellArray *x = data->GetPolys(), *y = rebuilt->GetPolys();
    QCOMPARE(x->GetNumberOfCells(), y->GetNumberOfCells());
    for (vtkIdType c = 0; c < x->GetNumberOfCells(); ++c) {
      vtkIdType nx, ny;
      const vtkIdType *px, *py;
      x->GetCellAtId(c, nx, px);
      y->GetCellAtId(c, ny, py);
      QCOMPARE(nx, ny);
      for (vtkIdType k = 0; k < nx; ++k) QCOMPARE(px[k], py[k]);
    }
  }

  QString status() { return window_->statusBar()->currentMessage(); }

  // Undo then redo the newest step: the states before and after it come back exactly.
  void checkUndoRedo(const State& before, const State& after) {
    doc()->undoStack()->undo();
    QVERIFY(same(capture(*doc()), before));
    checkValid();
    checkViewData();
    doc()->undoStack()->redo();
    QVERIFY(same(capture(*doc()), after));
    checkValid();
    checkViewData();
  }

  // A free vertex (in cells, on no curve) near the middle of the view, far enough from the others in
  // pixels that a click on it means it.
  VertexId interiorVertexNear(const Point2& target) {
    const std::set<VertexId> inCells = cellVertices(mesh());
    VertexId best = kNoId;
    double bestD = std::numeric_limits<double>::infinity();
    for (VertexId v : inCells)
      if (!onCurve(*doc(), v) && dist(mesh().point(v), target) < bestD) {
        bestD = dist(mesh().point(v), target);
        best = v;
      }
    return best;
  }

 private slots:
  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->setBatchMode(true);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    // A square with a square hole, 120 random points.
    PointInput input;
    input.curves.push_back({{{1.5, 1.5}, {1.5, 2.5}, {2.5, 2.5}, {2.5, 1.5}}, {}});
    input.curves.push_back({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {}});
    input.interior = test::uniformPoints(120, 5, 0.05, 3.95);
    doc()->replaceInput(std::move(input), "generated");
    QVERIFY(window_->startTriangulation(SwapCriterion::MaxMin));
    window_->job()->waitForOutcome();
    QTRY_VERIFY(doc()->hasMesh());
    view()->fitToView();
    QTest::qWait(50);
  }
  void cleanup() { window_.reset(); }

  void insertToolAddsTheClickedPoint() {
    chooseTool(Qt::Key_I, EditToolbar::Tool::Insert);
    QVERIFY(editing()->toolLabel()->text().startsWith("Insert"));
    const State before = capture(*doc());
    const int steps = doc()->undoStack()->count();
    double focal[3], focalAfter[3];
    view()->renderer()->GetActiveCamera()->GetFocalPoint(focal);
    const double scale = view()->renderer()->GetActiveCamera()->GetParallelScale();
    const Point2 target{0.7, 3.1};
    const Point2 at = clickPoint(target);
    click(target);
    QCOMPARE(mesh().vertexCount(), before.points.size() + 1);
    const Point2 added = mesh().point(VertexId(mesh().vertexCount() - 1));
    QCOMPARE(added.x, at.x);
    QCOMPARE(added.y, at.y);
    checkValid();
    QCOMPARE(doc()->undoStack()->count(), steps + 1);
    QVERIFY(doc()->isModified());
    QVERIFY(view()->incrementalUpdates() > 0);
    checkViewData();
    // The camera did not move.
    view()->renderer()->GetActiveCamera()->GetFocalPoint(focalAfter);
    QCOMPARE(focalAfter[0], focal[0]);
    QCOMPARE(focalAfter[1], focal[1]);
    QCOMPARE(view()->renderer()->GetActiveCamera()->GetParallelScale(), scale);
    checkUndoRedo(before, capture(*doc()));
  }

  // With a quality threshold on, an edit rebuilds the shown cells: the view's cells are then exactly the
  // cells whose smallest angle (computed here) is below the threshold, in slot order.
  void insertWithAThresholdShowsTheThresholdedCells() {
    view()->setThreshold(CellThreshold{CellMeasure::MinAngle, 40.0});
    chooseTool(Qt::Key_I, EditToolbar::Tool::Insert);
    const std::size_t vertices = mesh().vertexCount();
    const int rebuilds = view()->rebuildUpdates();
    click({0.7, 3.1});
    QCOMPARE(mesh().vertexCount(), vertices + 1);
    QCOMPARE(view()->rebuildUpdates(), rebuilds + 1);
    const Mesh& m = mesh();
    const auto angle = [](const Point2& p, const Point2& q, const Point2& r) {
      const double ux = q.x - p.x, uy = q.y - p.y, vx = r.x - p.x, vy = r.y - p.y;
      return std::acos((ux * vx + uy * vy) / (std::hypot(ux, uy) * std::hypot(vx, vy))) * 180.0 / M_PI;
    };
    std::vector<TriangleId> expected;
    for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
      if (!m.isCell(t)) continue;
      const Triangle& T = m.triangle(t);
      const Point2 &a = m.point(T.v[0]), &b = m.point(T.v[1]), &c = m.point(T.v[2]);
      if (std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)}) < 40.0) expected.push_back(t);
    }
    QVERIFY(!expected.empty() && expected.size() < m.cellCount());
    vtkCellArray* polys = view()->meshData()->GetPolys();
    QCOMPARE(polys->GetNumberOfCells(), vtkIdType(expected.size()));
    QCOMPARE(view()->meshData()->GetNumberOfPoints(), vtkIdType(m.vertexCount()));
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c) {
      vtkIdType n;
      const vtkIdType* ids;
      polys->GetCellAtId(c, n, ids);
      QCOMPARE(n, vtkIdType(3));
      for (int k = 0; k < 3; ++k) QCOMPARE(ids[k], vtkIdType(m.triangle(expected[std::size_t(c)]).v[k]));
    }
    // Off again: every cell, and the next edit is made by parts.
    view()->setThreshold(std::nullopt);
    checkViewData();
    const int incremental = view()->incrementalUpdates();
    click({3.3, 0.6});
    QCOMPARE(view()->incrementalUpdates(), incremental + 1);
    checkViewData();
  }

  // A shift-drag zooms to its box even with a tool on, and edits nothing.
  void shiftDragZoomsWhateverTheTool() {
    chooseTool(Qt::Key_I, EditToolbar::Tool::Insert);
    const State before = capture(*doc());
    const double scale = view()->renderer()->GetActiveCamera()->GetParallelScale();
    const QPoint from = pixelOf({1.0, 1.0}), to = pixelOf({2.0, 2.0});
    QTest::mousePress(view(), Qt::LeftButton, Qt::ShiftModifier, from);
    QTest::mouseMove(view(), to);
    QTest::mouseRelease(view(), Qt::LeftButton, Qt::ShiftModifier, to);
    QVERIFY(same(capture(*doc()), before));
    QVERIFY(view()->renderer()->GetActiveCamera()->GetParallelScale() < 0.5 * scale);
    // The box's corners are now near the view's edges: (1, 1) to (2, 2) fills it.
    const MeshView::ModelWindow w = view()->modelWindow();
    QVERIFY(std::abs(w.centre.x - 1.5) < 0.05 && std::abs(w.centre.y - 1.5) < 0.05);
  }

  void insertOutsideIsRefusedAndChangesNothing() {
    chooseTool(Qt::Key_I, EditToolbar::Tool::Insert);
    const State before = capture(*doc());
    const int steps = doc()->undoStack()->count();
    click({2.0, 2.0});  // in the hole
    QVERIFY(same(capture(*doc()), before));
    QCOMPARE(doc()->undoStack()->count(), steps);
    QVERIFY2(status().startsWith("Refused"), qPrintable(status()));
    // The typed result, as the console sees it.
    const EditResult r = editing()->controller()->insertVertex({2.0, 2.1});
    QCOMPARE(r.refusal, EditRefusal::OutsideDomain);
    QVERIFY(same(capture(*doc()), before));
  }

  void deleteToolRemovesTheNearestVertex() {
    chooseTool(Qt::Key_D, EditToolbar::Tool::Delete);
    const VertexId v = interiorVertexNear({3.2, 0.8});
    const Point2 p = mesh().point(v);
    const State before = capture(*doc());
    click(p);
    QCOMPARE(mesh().vertexCount(), before.points.size() - 1);
    for (VertexId w = 0; w < mesh().vertexCount(); ++w) QVERIFY(dist(mesh().point(w), p) > 0);
    checkValid();
    checkViewData();
    checkUndoRedo(before, capture(*doc()));
  }

  void moveToolDragsWithAPreview() {
    chooseTool(Qt::Key_M, EditToolbar::Tool::Move);
    const VertexId v = interiorVertexNear({1.0, 1.0});
    const Point2 p = mesh().point(v);
    std::size_t starCells = 0;
    for (TriangleId t = 0; t < mesh().triangleSlotCount(); ++t)
      if (mesh().isCell(t) && mesh().triangle(t).indexOf(v) >= 0) ++starCells;
    const State before = capture(*doc());
    const QPoint from = pixelOf(p), to = from + QPoint(4, -3);
    QTest::mousePress(view(), Qt::LeftButton, {}, from);
    QTest::mouseMove(view(), from + QPoint(2, -1));
    QTest::mouseMove(view(), to);
    // The rubber band: every cell round the vertex, three sides each; the mesh itself is untouched.
    QCOMPARE(view()->overlayLineCount(), (long long)(3 * starCells));
    QVERIFY(same(capture(*doc()), before));
    QTest::mouseRelease(view(), Qt::LeftButton, {}, to);
    QCOMPARE(view()->overlayLineCount(), 0LL);
    const Point2 target = view()->worldAt(QPointF(to));
    QCOMPARE(mesh().vertexCount(), before.points.size());
    QCOMPARE(mesh().point(v).x, target.x);
    QCOMPARE(mesh().point(v).y, target.y);
    checkValid();
    checkViewData();
    checkUndoRedo(before, capture(*doc()));
    // Through the API: a move that would fold a cell is refused and changes nothing.
    const State now = capture(*doc());
    const EditResult r = editing()->controller()->moveVertex(mesh().point(v), {2.0, 2.0});
    QVERIFY(!r.ok());
    QVERIFY(same(capture(*doc()), now));
  }

  void swapToolFlipsTheNearestEdge() {
    chooseTool(Qt::Key_W, EditToolbar::Tool::Swap);
    // An interior edge between two cells whose quadrilateral is strictly convex, long on the screen, and
    // the nearest edge of the mesh to the point a click on its middle means.
    const Mesh& m = mesh();
    VertexId a = kNoId, b = kNoId, c = kNoId, d = kNoId;
    Point2 at;
    for (TriangleId t = 0; t < m.triangleSlotCount() && a == kNoId; ++t) {
      if (!m.isCell(t)) continue;
      for (int i = 0; i < 3 && a == kNoId; ++i) {
        const TriangleId u = m.triangle(t).n[i];
        if (u == kNoId || !m.isCell(u) || m.isConstrained(t, i)) continue;
        const VertexId p = m.triangle(t).v[(i + 1) % 3], q = m.triangle(t).v[(i + 2) % 3];
        const VertexId r = m.triangle(t).v[i];
        const VertexId s = m.triangle(u).v[m.triangle(u).neighbourIndex(t)];
        const auto ccw = [&](VertexId x, VertexId y, VertexId z) {
          const Point2 &X = m.point(x), &Y = m.point(y), &Z = m.point(z);
          return (Y.x - X.x) * (Z.y - X.y) - (Y.y - X.y) * (Z.x - X.x) > 1e-9;
        };
        if (!(ccw(r, p, s) && ccw(s, q, r))) continue;  // the new cells r-p-s and s-q-r must be proper
        const Point2 mid{(m.point(p).x + m.point(q).x) / 2, (m.point(p).y + m.point(q).y) / 2};
        if ((view()->widgetAt(m.point(p)) - view()->widgetAt(m.point(q))).manhattanLength() < 40) continue;
        const Point2 click = clickPoint(mid);
        double own = distanceToSegment(click, m.point(p), m.point(q)), other = 1e300;
        for (TriangleId w = 0; w < m.triangleSlotCount(); ++w) {
          if (!m.isCell(w)) continue;
          for (int k = 0; k < 3; ++k) {
            const VertexId e0 = m.triangle(w).v[(k + 1) % 3], e1 = m.triangle(w).v[(k + 2) % 3];
            if ((e0 == p && e1 == q) || (e0 == q && e1 == p)) continue;
            other = std::min(other, distanceToSegment(click, m.point(e0), m.point(e1)));
          }
        }
        if (own * 4 < other) {
          a = p, b = q, c = r, d = s;
          at = mid;
        }
      }
    }
    QVERIFY(a != kNoId);
    const State before = capture(*doc());
    click(at);
    QVERIFY2(!hasEdge(mesh(), a, b), qPrintable(status()));
    QVERIFY(hasEdge(mesh(), c, d));
    QCOMPARE(mesh().vertexCount(), before.points.size());
    checkValid();
    checkViewData();
    checkUndoRedo(before, capture(*doc()));
  }

  void swappingABoundarySegmentIsRefused() {
    chooseTool(Qt::Key_W, EditToolbar::Tool::Swap);
    const State before = capture(*doc());
    const int steps = doc()->undoStack()->count();
    click({2.0, 0.0});  // the middle of the outer square's bottom side
    QVERIFY(same(capture(*doc()), before));
    QCOMPARE(doc()->undoStack()->count(), steps);
    QVERIFY2(status().startsWith("Refused"), qPrintable(status()));
    QCOMPARE(editing()->controller()->swapEdgeNear({2.0, 0.001}).refusal, EditRefusal::ConstrainedEdge);
  }

  void boxRegionSmoothsOnlyInside() {
    chooseTool(Qt::Key_B, EditToolbar::Tool::BoxRegion);
    QVERIFY(!editing()->smoothRegionAction()->isEnabled());
    const QPoint from = pixelOf({0.2, 0.2}), to = pixelOf({1.4, 3.8});
    QTest::mousePress(view(), Qt::LeftButton, {}, from);
    QTest::mouseMove(view(), to);
    QCOMPARE(view()->overlayLineCount(), 4LL);  // the rubber band
    QTest::mouseRelease(view(), Qt::LeftButton, {}, to);
    QVERIFY(editing()->boxTool()->region());
    QVERIFY(editing()->smoothRegionAction()->isEnabled());
    const Point2 lo = view()->worldAt(QPointF(from)), hi = view()->worldAt(QPointF(to));
    const auto inside = [&](const Point2& p) {
      return p.x >= std::min(lo.x, hi.x) && p.x <= std::max(lo.x, hi.x) && p.y >= std::min(lo.y, hi.y) &&
             p.y <= std::max(lo.y, hi.y);
    };
    const State before = capture(*doc());
    editing()->smoothRegionAction()->trigger();
    // A job: made on a copy off the GUI thread, the document untouched until its step is redone here.
    QVERIFY(window_->job()->isRunning());
    QCOMPARE(capture(*doc()).points, before.points);
    window_->job()->waitForOutcome();
    const State after = capture(*doc());
    QCOMPARE(after.points.size(), before.points.size());
    std::size_t moved = 0;
    for (std::size_t k = 0; k < before.points.size(); ++k) {
      const bool changed = before.points[k].x != after.points[k].x || before.points[k].y != after.points[k].y;
      if (changed) {
        ++moved;
        QVERIFY(inside(before.points[k]));
        QVERIFY(!onCurve(*doc(), VertexId(k)));
      }
    }
    QVERIFY(moved > 0);
    checkValid();
    checkViewData();
    checkUndoRedo(before, after);
  }

  // Issue 17: an edit made with a tool is the command it ran: the console shows its line (the click's model
  // coordinates) and the log its result; a refused edit's whole reason is in the log and in the tooltip of
  // the status bar's message, however little of it the bar has room for.
  void toolEditsAreEchoedInTheConsoleAndTheLog() {
    const auto number = [](double x) { return QString::number(x, 'g', QLocale::FloatingPointShortest); };
    const auto console = [this] { return window_->consolePanel()->transcript(); };
    const auto log = [this] { return window_->logPanel()->text(); };
    chooseTool(Qt::Key_I, EditToolbar::Tool::Insert);
    const std::size_t vertices = mesh().vertexCount();
    const Point2 at = clickPoint({0.7, 3.1});
    click({0.7, 3.1});
    QCOMPARE(mesh().vertexCount(), vertices + 1);
    const QString insert = "insert-vertex " + number(at.x) + " " + number(at.y);
    QVERIFY2(console().contains("> " + insert), qPrintable(console()));
    QVERIFY2(log().contains(insert + ": inserted vertex"), qPrintable(log()));

    // Refused: a click in the hole. The reason is the editor's, in full.
    const Point2 hole = clickPoint({2.0, 2.0});
    const State before = capture(*doc());
    click({2.0, 2.0});
    QVERIFY(same(capture(*doc()), before));
    const QString reason = QString::fromStdString(editing()->controller()->insertVertex(hole).message);
    QVERIFY(reason.contains("outside the domain"));
    const QString refused = "insert-vertex " + number(hole.x) + " " + number(hole.y);
    QVERIFY2(console().contains("> " + refused), qPrintable(console()));
    QVERIFY2(log().contains("error: " + refused + ": " + reason), qPrintable(log()));
    QVERIFY2(window_->statusBar()->toolTip().contains(reason), qPrintable(window_->statusBar()->toolTip()));

    // Delete and move: their commands too.
    chooseTool(Qt::Key_D, EditToolbar::Tool::Delete);
    const VertexId v = interiorVertexNear({3.2, 0.8});
    const Point2 gone = clickPoint(mesh().point(v));
    click(mesh().point(v));
    const QString remove = "delete-vertex " + number(gone.x) + " " + number(gone.y);
    QVERIFY2(console().contains("> " + remove), qPrintable(console()));
    QVERIFY2(log().contains(remove + ": deleted vertex"), qPrintable(log()));
    chooseTool(Qt::Key_M, EditToolbar::Tool::Move);
    const VertexId w = interiorVertexNear({1.0, 1.0});
    const Point2 from = mesh().point(w);
    const QPoint press = pixelOf(from), to = press + QPoint(4, -3);
    QTest::mousePress(view(), Qt::LeftButton, {}, press);
    QTest::mouseMove(view(), to);
    QTest::mouseRelease(view(), Qt::LeftButton, {}, to);
    const Point2 target = view()->worldAt(QPointF(to));
    QCOMPARE(mesh().point(w).x, target.x);
    const QString move = "move-vertex " + number(from.x) + " " + number(from.y) + " " + number(target.x) +
                         " " + number(target.y);
    QVERIFY2(console().contains("> " + move), qPrintable(console()));
    QVERIFY2(log().contains(move + ": moved "), qPrintable(log()));
  }

  void propertiesPanelShowsThePick() {
    chooseTool(Qt::Key_S, EditToolbar::Tool::Select);
    const Mesh& m = mesh();
    // The cell under a point, found here by the test's own scan, and the corner nearest to it.
    const Point2 target = clickPoint({3.3, 3.1});
    TriangleId cell = kNoId;
    std::size_t cellNumber = 0;
    for (TriangleId t = 0, n = 0; t < m.triangleSlotCount() && cell == kNoId; ++t) {
      if (!m.isCell(t)) continue;
      ++n;
      const Triangle& T = m.triangle(t);
      bool in = true;
      for (int k = 0; k < 3; ++k) {
        const Point2 &A = m.point(T.v[k]), &B = m.point(T.v[(k + 1) % 3]);
        in = in && (B.x - A.x) * (target.y - A.y) - (B.y - A.y) * (target.x - A.x) >= 0;
      }
      if (in) cell = t, cellNumber = n;
    }
    QVERIFY(cell != kNoId);
    click({3.3, 3.1});
    PropertiesPanel* panel = editing()->propertiesPanel();
    QCOMPARE(panel->value("Cell"), QString::number(cellNumber));
    // Grid numbers as the exported grid has them.
    std::vector<VertexId> meshVertexOfGridPoint;
    const Grid grid = gridFromDomain(m, curveVertices(doc()->domain().curves), &meshVertexOfGridPoint);
    std::vector<std::size_t> gridNumber(m.vertexCount(), 0);
    for (std::size_t g = 0; g < meshVertexOfGridPoint.size(); ++g)
      gridNumber[meshVertexOfGridPoint[g]] = g + 1;
    const Triangle& T = m.triangle(cell);
    QCOMPARE(panel->value("Cell vertices"),
             QString("%1 %2 %3").arg(gridNumber[T.v[0]]).arg(gridNumber[T.v[1]]).arg(gridNumber[T.v[2]]));
    // The angles by the law of cosines.
    QStringList angles;
    double sum = 0;
    for (int k = 0; k < 3; ++k) {
      const Point2 &A = m.point(T.v[k]), &B = m.point(T.v[(k + 1) % 3]), &C = m.point(T.v[(k + 2) % 3]);
      const double ab = dist(A, B), ac = dist(A, C), bc = dist(B, C);
      const double angle = std::acos((ab * ab + ac * ac - bc * bc) / (2 * ab * ac)) * 180.0 / M_PI;
      sum += angle;
      angles << QString::number(angle, 'g', 10) + "°";
    }
    QVERIFY(std::abs(sum - 180.0) < 1e-9);
    const QStringList shown = panel->value("Angles").split(' ');
    QCOMPARE(shown.size(), 3);
    for (int k = 0; k < 3; ++k) {
      const double s = shown[k].chopped(1).toDouble(), e = angles[k].chopped(1).toDouble();
      QVERIFY2(std::abs(s - e) < 1e-7, qPrintable(shown[k] + " vs " + angles[k]));
    }
    VertexId nearest = T.v[0];
    for (VertexId v : T.v)
      if (dist(m.point(v), target) < dist(m.point(nearest), target)) nearest = v;
    QCOMPARE(panel->value("Vertex"), QString::number(gridNumber[nearest]));
    QCOMPARE(panel->value("Coordinates"), QString("(%1, %2)")
                                              .arg(QString::number(m.point(nearest).x, 'g', 10))
                                              .arg(QString::number(m.point(nearest).y, 'g', 10)));
  }

  // The status bar's pick text and the Properties panel give the same cell and vertex numbers, the
  // exported grid's (gridFromDomain's numbering), on meshes whose vertex ids are not those numbers less
  // one: the triangulated domain (the box's corners come first) and an opened grid with a vertex inserted
  // (the box's corners come before it).
  void thePickTextGivesTheGridsNumbersAsThePanelDoes() {
    const auto pickLabel = window_->statusBar()->findChild<QLabel*>("pickLabel");
    QVERIFY(pickLabel);
    PropertiesPanel* panel = editing()->propertiesPanel();
    int shifted = 0;  // numbers the old text (mesh id + 1) would have got wrong
    const auto checkPickAt = [&](const Point2& target) {
      chooseTool(Qt::Key_S, EditToolbar::Tool::Select);
      click(target);
      const Mesh& m = mesh();
      std::vector<VertexId> meshVertexOfGridPoint;
      gridFromDomain(m, curveVertices(doc()->domain().curves), &meshVertexOfGridPoint);
      std::vector<std::size_t> gridNumber(m.vertexCount(), 0);
      for (std::size_t g = 0; g < meshVertexOfGridPoint.size(); ++g)
        gridNumber[meshVertexOfGridPoint[g]] = g + 1;
      const QRegularExpressionMatch match =
          QRegularExpression(R"(^Cell (\d+): vertices (\d+) (\d+) (\d+),.*\| nearest vertex (\d+) at )")
              .match(pickLabel->text());
      QVERIFY2(match.hasMatch(), qPrintable(pickLabel->text()));
      QCOMPARE(match.captured(1), panel->value("Cell"));
      QCOMPARE(match.captured(2) + " " + match.captured(3) + " " + match.captured(4),
               panel->value("Cell vertices"));
      QCOMPARE(match.captured(5), panel->value("Vertex"));
      // The numbers are the exported grid's: each names a grid point at a corner of the cell clicked.
      const Point2 at = clickPoint(target);
      std::set<VertexId> corners;
      for (int k = 2; k <= 5; ++k) {
        const std::size_t number = match.captured(k).toULongLong();
        QVERIFY(number >= 1 && number <= meshVertexOfGridPoint.size());
        const VertexId v = meshVertexOfGridPoint[number - 1];
        QCOMPARE(gridNumber[v], number);
        shifted += number != std::size_t(v) + 1;
        if (k < 5) corners.insert(v);
      }
      QCOMPARE(corners.size(), std::size_t(3));
      const Point2 &a = m.point(*corners.begin()), &b = m.point(*std::next(corners.begin())),
                   &c = m.point(*corners.rbegin());
      const auto side = [&at](const Point2& p, const Point2& q) {
        return (q.x - p.x) * (at.y - p.y) - (q.y - p.y) * (at.x - p.x);
      };
      const double s1 = side(a, b), s2 = side(b, c), s3 = side(c, a);
      QVERIFY((s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0));  // the point is in it
      const VertexId nearest = meshVertexOfGridPoint[match.captured(5).toULongLong() - 1];
      QVERIFY(corners.count(nearest) == 1);
      for (const VertexId v : corners) QVERIFY(dist(m.point(nearest), at) <= dist(m.point(v), at));
    };
    for (const Point2 target : {Point2{3.3, 3.1}, Point2{0.6, 2.2}, Point2{2.9, 0.4}}) {
      checkPickAt(target);
      if (QTest::currentTestFailed()) return;  // a check in the lambda failed
    }
    QVERIFY(shifted > 0);

    // The domain as an exported grid, opened, and a vertex inserted: its mesh id is after the box's corners.
    const std::string dir = test::scratchDirectory(QTest::currentTestFunction());
    QCOMPARE(window_->exportGrid(QString::fromStdString(dir + "/domain.grid")), QString());
    QCOMPARE(window_->openFile(QString::fromStdString(dir + "/domain.grid")), QString());
    view()->fitToView();
    QTest::qWait(50);
    chooseTool(Qt::Key_I, EditToolbar::Tool::Insert);
    const std::size_t vertices = mesh().vertexCount();
    click({0.8, 3.3});
    QCOMPARE(mesh().vertexCount(), vertices + 1);
    shifted = 0;
    checkPickAt({0.8, 3.3});  // the inserted vertex is the nearest
    if (QTest::currentTestFailed()) return;
    QVERIFY(shifted > 0);
  }

  void lassoRegionRefinesInside() {
    chooseTool(Qt::Key_L, EditToolbar::Tool::LassoRegion);
    // A triangle drawn round the lower-left corner.
    const std::vector<Point2> path = {{0.1, 0.1}, {1.3, 0.1}, {1.3, 0.7}, {0.7, 1.3}, {0.1, 1.3}};
    QTest::mousePress(view(), Qt::LeftButton, {}, pixelOf(path[0]));
    for (std::size_t k = 1; k < path.size(); ++k) QTest::mouseMove(view(), pixelOf(path[k]));
    QTest::mouseRelease(view(), Qt::LeftButton, {}, pixelOf(path.back()));
    QVERIFY(editing()->lassoTool()->region());
    QVERIFY(!editing()->lassoTool()->region()->isBox());
    QVERIFY(editing()->refineRegionAction()->isEnabled());
    window_->refinementPanel()->setMeasure(ShapeMeasure::MinAngle, 30.0);
    window_->refinementPanel()->setMaxCells(200);
    const State before = capture(*doc());
    editing()->refineRegionAction()->trigger();
    QVERIFY(window_->job()->isRunning());
    QCOMPARE(capture(*doc()).points.size(), before.points.size());
    window_->job()->waitForOutcome();
    const State after = capture(*doc());
    QVERIFY2(after.points.size() > before.points.size(), qPrintable(status()));
    // Every new vertex near the lasso (its bounding box is [0.1, 1.3]^2): circumcentres may fall just
    // outside it, and an encroached boundary segment (the sides are 4 long) splits at its middle.
    for (std::size_t k = before.points.size(); k < after.points.size(); ++k)
      QVERIFY2(after.points[k].x <= 2.0 && after.points[k].y <= 2.0,
               qPrintable(QString("(%1, %2)").arg(after.points[k].x).arg(after.points[k].y)));
    // The cells far from it are those there were.
    std::set<std::array<VertexId, 3>> farBefore, farAfter;
    for (const auto* s : {&before, &after})
      for (std::size_t t = 0; t < s->triangles.size(); ++t) {
        const Triangle& T = s->triangles[t];
        if (T.hasInfinite()) continue;
        bool right = true, top = true;
        for (VertexId v : T.v) {
          right = right && s->points[v].x > 3.0;
          top = top && s->points[v].y > 3.0;
        }
        const bool far = right || top;
        if (far) (s == &before ? farBefore : farAfter).insert({T.v[0], T.v[1], T.v[2]});
      }
    QVERIFY(farBefore == farAfter);
    checkValid();
    checkViewData();
    checkUndoRedo(before, after);
  }

  void theSolutionFollowsAnInsertion() {
    // A grid and a linear solution on it: an inserted vertex's value, interpolated in its cell, is the
    // linear field at the point.
    const std::string dir = test::scratchDirectory("edit_studio_solution");
    const auto field = [](const Point2& p) {
      return Conserved{1.0 + 0.1 * p.x + 0.2 * p.y, 0.3 - 0.05 * p.x, 0.1 * p.y, 2.5 + 0.01 * p.x};
    };
    std::vector<std::vector<VertexId>> curves = curveVertices(doc()->domain().curves);
    const Grid grid = gridFromDomain(mesh(), curves);
    writeGridFile(dir + "/g.grid", grid);
    Solution solution;
    solution.fsmach = 0.5;
    for (const Point2& p : grid.points) solution.values.push_back(field(p));
    writeSolutionFile(dir + "/g.soln", solution, {});
    QCOMPARE(window_->openFile(QString::fromStdString(dir + "/g.grid")), QString());
    QCOMPARE(window_->openSolution(QString::fromStdString(dir + "/g.soln")), QString());
    view()->fitToView();
    QTest::qWait(50);
    chooseTool(Qt::Key_I, EditToolbar::Tool::Insert);
    const State before = capture(*doc());
    const Point2 at = clickPoint({3.4, 0.6});
    click({3.4, 0.6});
    QCOMPARE(mesh().vertexCount(), before.points.size() + 1);
    const std::vector<Conserved>& values = doc()->state().solution->values;
    QCOMPARE(values.size(), mesh().vertexCount());
    const Conserved got = values.back(), want = field(at);
    QVERIFY(std::abs(got.rho - want.rho) < 1e-12 && std::abs(got.rhoU - want.rhoU) < 1e-12 &&
            std::abs(got.rhoV - want.rhoV) < 1e-12 && std::abs(got.E - want.E) < 1e-12);
    // The other vertices keep theirs.
    for (std::size_t k = 0; k < before.solution.size(); ++k) QVERIFY(values[k] == before.solution[k]);
    QCOMPARE(doc()->state().gridPointCount, std::size_t(0));
    checkUndoRedo(before, capture(*doc()));
    // A deletion compacts the values with the vertices.
    chooseTool(Qt::Key_D, EditToolbar::Tool::Delete);
    const VertexId v = interiorVertexNear({1.0, 3.0});
    const VertexId last = VertexId(mesh().vertexCount() - 1);
    const Point2 lastPoint = mesh().point(last);
    const Conserved lastValue = values[last];
    const State beforeDelete = capture(*doc());
    click(mesh().point(v));
    QCOMPARE(mesh().vertexCount(), beforeDelete.points.size() - 1);
    const std::vector<Conserved>& now = doc()->state().solution->values;
    QCOMPARE(now.size(), mesh().vertexCount());
    for (VertexId w = 0; w < mesh().vertexCount(); ++w)
      if (mesh().point(w).x == lastPoint.x && mesh().point(w).y == lastPoint.y) QVERIFY(now[w] == lastValue);
    checkUndoRedo(beforeDelete, capture(*doc()));
    // Undone to the grid as read: a solution can be opened on it again.
    doc()->undoStack()->undo();
    doc()->undoStack()->undo();
    QVERIFY(doc()->state().gridPointCount > 0);
  }

  void theUndoLimitIsAPreference() {
    editing()->controller()->setUndoLimit(3);
    QCOMPARE(doc()->undoLimit(), 3);
    // The history is not empty: the limit takes effect with the next document.
    PointInput input;
    input.curves.push_back({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {}});
    input.interior = test::uniformPoints(60, 9, 0.05, 3.95);
    doc()->replaceInput(std::move(input), "generated");
    QCOMPARE(doc()->undoStack()->undoLimit(), 3);
    QVERIFY(window_->startTriangulation(SwapCriterion::MaxMin));
    window_->job()->waitForOutcome();
    QTRY_VERIFY(doc()->hasMesh());
    int made = 0;
    for (double x = 0.5; x < 3.6; x += 0.5)
      if (editing()->controller()->insertVertex({x, 0.37 + 0.1 * x}).ok()) ++made;
    QVERIFY(made > 3);
    QCOMPARE(doc()->undoStack()->count(), 3);
    for (int k = 0; k < 3; ++k) doc()->undoStack()->undo();
    checkValid();
    QVERIFY(!doc()->undoStack()->canUndo());
    editing()->controller()->setUndoLimit(200);  // the preference as it was
  }

  void aPointCloudMeshIsEditedToo() {
    // Case 1: no curves; its hull is the boundary. Every edit either keeps the mesh valid or is refused
    // with the mesh unchanged.
    QCOMPARE(window_->openFile(QString::fromStdString(test::sourcePath("examples/case1.input"))), QString());
    QVERIFY(window_->startTriangulation(SwapCriterion::MaxMin));
    window_->job()->waitForOutcome();
    QTRY_VERIFY(doc()->hasMesh());
    EditController* c = editing()->controller();
    const Mesh& m = mesh();
    Point2 lo = m.point(0), hi = m.point(0);
    for (VertexId v : cellVertices(m)) {
      lo = {std::min(lo.x, m.point(v).x), std::min(lo.y, m.point(v).y)};
      hi = {std::max(hi.x, m.point(v).x), std::max(hi.y, m.point(v).y)};
    }
    const Point2 mid{(lo.x + hi.x) / 2, (lo.y + hi.y) / 2};
    const std::vector<Point2> probes = {
        mid, lo, hi, {lo.x, hi.y}, {mid.x, lo.y}, {hi.x + (hi.x - lo.x), mid.y}};
    for (const Point2& p : probes)
      for (int kind = 0; kind < 4; ++kind) {
        const State before = capture(*doc());
        const EditResult r = kind == 0   ? c->insertVertex(p)
                             : kind == 1 ? c->deleteVertexNear(p)
                             : kind == 2 ? c->moveVertex(p, {p.x + 0.01 * (hi.x - lo.x), p.y})
                                         : c->swapEdgeNear(p);
        if (!r.ok()) QVERIFY(same(capture(*doc()), before));
        checkValid();
        checkViewData();
      }
  }

  void editsAreRefusedWhileAJobRuns() {
    // A long refinement: the edit is refused (typed) and nothing changes.
    RegionRefinementOptions o;
    PointInput big;
    big.interior = test::uniformPoints(300'000, 3);
    doc()->replaceInput(std::move(big), "generated");
    QVERIFY(window_->startTriangulation(SwapCriterion::MaxMin));
    QVERIFY(window_->job()->isRunning());
    const EditResult r = editing()->controller()->insertVertex({0.5, 0.5});
    QCOMPARE(r.refusal, EditRefusal::Busy);
    window_->job()->cancel();
    window_->job()->waitForOutcome();
  }
};

int main(int argc, char** argv) {
  // 96 dpi, as QTEST_MAIN sets it.
  return test::runStudioTest<EditStudioTest>(argc, argv, [] { QApplication::setAttribute(Qt::AA_Use96Dpi); });
}
#include "EditStudioTest.moc"
