// The boundary layer in the studio (issue 19) as a user meets it: the y+ calculator against the formula
// computed here, as the command prints it and as the panel shows it while the values are typed; walls
// picked by a click on a curve in the view; the Grow button growing the layer, whose statistics the panel
// shows as figures this test measures itself from the mesh's points (the first cell's height at each wall
// point, the growth up each column, the columns and points per wall, the largest angle of the cells
// between two columns; not LayerStatistics); undo giving the mesh before back bit for bit; refinement
// after it leaving the layer as it was; and bad requests (layers thicker than the gap, a wall that does not
// exist, a zero height) refused with the engine's message naming the option and the curve, the document
// and the settings unchanged, and in a commands file with FILE:LINE.
#include <QCheckBox>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRegularExpression>
#include <QUndoStack>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "MainWindow.h"
#include "commands/CommandRegistry.h"
#include "layers/LayerPlan.h"
#include "model/EngineJob.h"
#include "model/LayerOperation.h"
#include "model/LayerState.h"
#include "model/OperationSettings.h"
#include "panels/ConsolePanel.h"
#include "panels/LayerPanel.h"
#include "render/MeshView.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

// A square wall [-0.5, 0.5]^2 (curve 1, spacing 0.05) in a square far field [-1, 1]^2 (curve 2, 0.1).
std::string squareInSquare() {
  std::string s = "2\n80\n";
  const auto side = [&s](double x0, double y0, double dx, double dy, int n, double step) {
    char line[64];
    for (int k = 0; k < n; ++k) {
      std::snprintf(line, sizeof line, "%.17g %.17g\n", x0 + dx * step * k, y0 + dy * step * k);
      s += line;
    }
  };
  side(-0.5, -0.5, 1, 0, 20, 0.05);
  side(0.5, -0.5, 0, 1, 20, 0.05);
  side(0.5, 0.5, -1, 0, 20, 0.05);
  side(-0.5, 0.5, 0, -1, 20, 0.05);
  s += "80\n";
  side(-1, -1, 1, 0, 20, 0.1);
  side(1, -1, 0, 1, 20, 0.1);
  side(1, 1, -1, 0, 20, 0.1);
  side(-1, 1, 0, -1, 20, 0.1);
  return s;
}

// The flat-plate estimate, written here from the formula.
double firstHeightFor(double yplus, double re, double length) {
  const double cf = std::pow(2.0 * std::log10(re) - 0.65, -2.3);
  return yplus * length / (re * std::sqrt(cf / 2.0));
}

QString heightLine(double h) {
  char text[64];
  std::snprintf(text, sizeof text, "First layer height: %.3e", h);
  return text;
}

struct MeshImage {
  std::vector<Point2> points;
  std::vector<std::array<VertexId, 3>> cells;
  bool operator==(const MeshImage& o) const {
    if (points.size() != o.points.size() || cells != o.cells) return false;
    for (std::size_t k = 0; k < points.size(); ++k)
      if (points[k].x != o.points[k].x || points[k].y != o.points[k].y) return false;
    return true;
  }
};

MeshImage imageOf(const Mesh& m) {
  MeshImage image;
  for (VertexId v = 0; v < m.vertexCount(); ++v) image.points.push_back(m.point(v));
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t)
    if (m.isCell(t)) image.cells.push_back({m.triangle(t).v[0], m.triangle(t).v[1], m.triangle(t).v[2]});
  return image;
}

double distance(const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The layer on curve 1 as this test finds it in the mesh: from each wall vertex, the neighbours at the first
// height H (to 1e-9 relative) start a column, which goes on through the neighbour straight ahead (the
// angle to the column's direction below 1e-6 radians, not a curve's point) while there is one.
struct MeasuredLayer {
  std::size_t columns = 0, points = 0, mostLayers = 0;
  double firstMin = INFINITY, firstMax = 0, growthMin = INFINITY, growthMax = 0, largestAngle = 0;
};

MeasuredLayer measureLayer(const Domain& domain, double h) {
  const Mesh& mesh = domain.mesh;
  const std::vector<VertexId>& wall = domain.curves[0].vertices;
  std::set<VertexId> onCurve;
  for (const DomainCurve& c : domain.curves) onCurve.insert(c.vertices.begin(), c.vertices.end());
  std::map<VertexId, std::set<VertexId>> neighbours;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    const auto& v = mesh.triangle(t).v;
    for (int i = 0; i < 3; ++i) {
      neighbours[v[i]].insert(v[(i + 1) % 3]);
      neighbours[v[(i + 1) % 3]].insert(v[i]);
    }
  }
  const std::set<VertexId> onWall(wall.begin(), wall.end());
  MeasuredLayer m;
  std::map<VertexId, std::set<std::size_t>> columnsOf;  // a vertex's columns (a fan's wall vertex: several)
  for (const VertexId w : wall) {
    for (const VertexId first : neighbours[w]) {
      const double d = distance(mesh.point(first), mesh.point(w));
      if (onWall.count(first) || std::abs(d - h) > 1e-9 * h) continue;
      const std::size_t column = m.columns++;
      columnsOf[w].insert(column);
      m.firstMin = std::min(m.firstMin, d);
      m.firstMax = std::max(m.firstMax, d);
      VertexId below = w, at = first;
      std::size_t layers = 1;
      columnsOf[at].insert(column);
      for (;;) {
        const Point2 a = mesh.point(below), b = mesh.point(at);
        const double ux = (b.x - a.x) / distance(a, b), uy = (b.y - a.y) / distance(a, b);
        VertexId ahead = kNoId;
        for (const VertexId n : neighbours[at]) {
          const Point2 c = mesh.point(n);
          const double len = distance(b, c);
          const double cross = ux * (c.y - b.y) - uy * (c.x - b.x), dot = ux * (c.x - b.x) + uy * (c.y - b.y);
          if (dot > 0 && std::abs(cross) < 1e-6 * len && !onCurve.count(n)) ahead = n;
        }
        if (ahead == kNoId) break;
        const double ratio = distance(b, mesh.point(ahead)) / distance(a, b);
        m.growthMin = std::min(m.growthMin, ratio);
        m.growthMax = std::max(m.growthMax, ratio);
        below = at;
        at = ahead;
        columnsOf[at].insert(column);
        ++layers;
      }
      m.points += layers;
      m.mostLayers = std::max(m.mostLayers, layers);
    }
  }
  // The layer's cells: every corner a column's point, and two columns hold all three.
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    const auto& v = mesh.triangle(t).v;
    if (!columnsOf.count(v[0]) || !columnsOf.count(v[1]) || !columnsOf.count(v[2])) continue;
    std::set<std::size_t> all;
    for (int i = 0; i < 3; ++i) all.insert(columnsOf[v[i]].begin(), columnsOf[v[i]].end());
    bool twoColumns = false;
    for (const std::size_t a : all)
      for (const std::size_t b : all) {
        const auto holds = [&](VertexId x) { return columnsOf[x].count(a) || columnsOf[x].count(b); };
        twoColumns = twoColumns || (holds(v[0]) && holds(v[1]) && holds(v[2]));
      }
    if (!twoColumns) continue;
    for (int i = 0; i < 3; ++i) {  // the law of cosines, in long double
      const Point2 p = mesh.point(v[i]), q = mesh.point(v[(i + 1) % 3]), r = mesh.point(v[(i + 2) % 3]);
      const long double a2 = (long double)(q.x - r.x) * (q.x - r.x) + (long double)(q.y - r.y) * (q.y - r.y);
      const long double b2 = (long double)(p.x - r.x) * (p.x - r.x) + (long double)(p.y - r.y) * (p.y - r.y);
      const long double c2 = (long double)(p.x - q.x) * (p.x - q.x) + (long double)(p.y - q.y) * (p.y - q.y);
      const long double cosine = (b2 + c2 - a2) / (2 * std::sqrt(b2) * std::sqrt(c2));
      const double angle = double(std::acos(std::clamp(cosine, -1.0L, 1.0L)) * 180.0L / M_PIl);
      m.largestAngle = std::max(m.largestAngle, angle);
    }
  }
  return m;
}

// The numbers of the report's lines.
struct ShownReport {
  std::size_t columns = 0, fewest = 0, most = 0, points = 0, cells = 0;
  double firstMin = 0, firstMax = 0, growthMin = 0, growthMax = 0, largestAngle = 0;
  bool found = false;
};

ShownReport parseReport(const QString& text, int curve) {
  ShownReport r;
  const QRegularExpression wall(QStringLiteral("Boundary layer on curve %1: (\\d+) columns, (\\d+) to (\\d+) "
                                               "layers, (\\d+) points\n  fronts stopped: requested \\d+")
                                    .arg(curve));
  const QRegularExpression stats(
      "Boundary layer cells: (\\d+), first height (\\S+) to (\\S+), growth (\\S+) to (\\S+), largest angle "
      "(\\S+) \\(99th percentile \\S+\\)");
  const QRegularExpressionMatch w = wall.match(text), s = stats.match(text);
  if (!w.hasMatch() || !s.hasMatch()) return r;
  r.found = true;
  r.columns = w.captured(1).toULong();
  r.fewest = w.captured(2).toULong();
  r.most = w.captured(3).toULong();
  r.points = w.captured(4).toULong();
  r.cells = s.captured(1).toULong();
  r.firstMin = s.captured(2).toDouble();
  r.firstMax = s.captured(3).toDouble();
  r.growthMin = s.captured(4).toDouble();
  r.growthMax = s.captured(5).toDouble();
  r.largestAngle = s.captured(6).toDouble();
  return r;
}

bool near(double shown, double measured, double relative) {
  return std::abs(shown - measured) <= relative * std::abs(measured);
}

}  // namespace

class LayerStudioTest : public QObject, public test::StudioWindowFixture {
  Q_OBJECT

  CommandResult run(const QString& line) {
    const CommandResult r = window_->commands()->runToEnd(window_->commands()->parse(line));
    QCoreApplication::processEvents();
    return r;
  }
  void type(const QString& line) {
    QLineEdit* input = window_->consolePanel()->input();
    input->setFocus();
    QTest::keyClicks(input, line);
    QTest::keyClick(input, Qt::Key_Return);
    window_->job()->waitForOutcome();
    QCoreApplication::processEvents();
  }
  LayerPanel* panel() { return window_->layerPanel(); }
  MeshView* view() { return window_->view(); }
  const LayerSettings& settings() { return window_->operationSettings()->layers(); }
  void openSquares() {
    const std::string path = dir_ + "/squares.input";
    test::writeFile(path, squareInSquare());
    type("open \"" + QString::fromStdString(path) + "\"");
    type("triangulate maxmin");
    QVERIFY(window_->document()->hasMesh());
    QCOMPARE(window_->document()->domain().curves.size(), std::size_t(2));
  }

 private slots:
  void init() { QVERIFY(openWindow()); }
  void cleanup() { closeWindow(); }

  // The command prints the height as harley does, from the formula; the panel shows it live.
  void theYPlusCalculatorGivesTheFormulasHeight() {
    const CommandResult r = run("yplus 1 reynolds 6e6 ref-length 1");
    QVERIFY2(!r.failedNow(), qPrintable(r.message));
    QCOMPARE(heightLine(firstHeightFor(1, 6e6, 1)), QString("First layer height: 4.465e-06"));
    QVERIFY2(r.output.startsWith(heightLine(firstHeightFor(1, 6e6, 1)) + "\n"), qPrintable(r.output));
    QVERIFY(settings().fromYPlus);
    QCOMPARE(settings().reynolds, 6e6);
    QCOMPARE(panel()->heightText(), heightLine(firstHeightFor(1, 6e6, 1)));
    // Typing into the panel's boxes: the height follows at once, and the settings with it.
    auto* re = panel()->findChild<QLineEdit*>("layerReynolds");
    auto* length = panel()->findChild<QLineEdit*>("layerRefLength");
    auto* yplus = panel()->findChild<QLineEdit*>("layerYPlus");
    QVERIFY(re && length && yplus);
    re->selectAll();
    QTest::keyClicks(re, "250000");
    QCOMPARE(panel()->heightText(), heightLine(firstHeightFor(1, 2.5e5, 1)));
    length->selectAll();
    QTest::keyClicks(length, "0.3");
    yplus->selectAll();
    QTest::keyClicks(yplus, "30");
    QCOMPARE(panel()->heightText(), heightLine(firstHeightFor(30, 2.5e5, 0.3)));
    QCOMPARE(settings().reynolds, 2.5e5);
    QCOMPARE(settings().refLength, 0.3);
    QCOMPARE(settings().yplus, 30.0);
    // A value the estimate cannot take: the engine's words, naming the option.
    re->selectAll();
    QTest::keyClicks(re, "5");
    QCOMPARE(panel()->heightText(),
             QString("--reynolds 5: the flat-plate estimate needs a Reynolds number of at least 10"));
  }

  // Pick walls: a click on a curve switches it; the wall list's boxes follow, and a box runs `layers`.
  void wallsArePickedInTheViewAndTheList() {
    openSquares();
    view()->fitToView();
    QCoreApplication::processEvents();
    auto* pick = panel()->findChild<QCheckBox*>("layerPick");
    QVERIFY(pick);
    pick->setChecked(true);
    const QPoint onWall = view()->widgetAt({0.5, 0.0}).toPoint();
    QTest::mouseClick(view(), Qt::LeftButton, {}, onWall);
    QTRY_COMPARE(settings().walls, std::vector<std::size_t>{1});
    auto* list = panel()->findChild<QListWidget*>("layerWalls");
    QCOMPARE(list->count(), 2);
    QCOMPARE(list->item(0)->checkState(), Qt::Checked);
    QCOMPARE(list->item(1)->checkState(), Qt::Unchecked);
    QVERIFY(window_->consolePanel()->transcript().contains("layers 1"));
    QTest::mouseClick(view(), Qt::LeftButton, {}, view()->widgetAt({1.0, 0.3}).toPoint());
    QTRY_COMPARE(settings().walls, (std::vector<std::size_t>{1, 2}));
    QTest::mouseClick(view(), Qt::LeftButton, {}, onWall);
    QTRY_COMPARE(settings().walls, std::vector<std::size_t>{2});
    list->item(1)->setCheckState(Qt::Unchecked);
    QTRY_VERIFY(settings().walls.empty());
    list->item(0)->setCheckState(Qt::Checked);
    QTRY_COMPARE(settings().walls, std::vector<std::size_t>{1});
    // By marker name: every curve it names.
    QVERIFY(!run("marker 2 farfield farfield").failedNow());
    QVERIFY(!run("layers farfield").failedNow());
    QCOMPARE(settings().walls, std::vector<std::size_t>{2});
    QCOMPARE(list->item(1)->checkState(), Qt::Checked);
    // Without Pick walls a click picks a cell only.
    pick->setChecked(false);
    QTest::mouseClick(view(), Qt::LeftButton, {}, onWall);
    QCoreApplication::processEvents();
    QCOMPARE(settings().walls, std::vector<std::size_t>{2});
  }

  // Grow, the panel's statistics against the mesh measured here, refinement outside the layer, undo.
  void growingShowsWhatTheMeshMeasures() {
    openSquares();
    type("layers 1");
    type("first-height 0.002");
    type("growth 1.25");
    type("max-layers 6");
    type("fan 4");
    const MeshImage before = imageOf(window_->document()->domain().mesh);
    const int steps = window_->document()->undoStack()->count();
    QCOMPARE(panel()->reportText(), QString("No boundary layer in the mesh."));
    auto* grow = panel()->findChild<QPushButton*>("layerGrow");
    QVERIFY(grow && grow->isEnabled());
    QTest::mouseClick(grow, Qt::LeftButton);
    window_->job()->waitForOutcome();
    QTRY_VERIFY(window_->document()->state().layers);
    QCOMPARE(window_->document()->undoStack()->count(), steps + 1);
    const Domain& d = window_->document()->domain();
    std::string why;
    QVERIFY2(d.mesh.isValid(&why), why.c_str());
    const MeasuredLayer m = measureLayer(d, 0.002);
    const ShownReport shown = parseReport(panel()->reportText(), 1);
    QVERIFY2(shown.found, qPrintable(panel()->reportText()));
    QVERIFY2(m.columns >= 80 && m.mostLayers >= 2, qPrintable(QString::number(m.columns)));
    QCOMPARE(shown.columns, m.columns);
    QCOMPARE(shown.most, m.mostLayers);
    QCOMPARE(shown.points, m.points);
    QVERIFY2(near(shown.firstMin, m.firstMin, 5e-4) && near(shown.firstMax, m.firstMax, 5e-4),
             qPrintable(panel()->reportText()));
    QVERIFY2(near(shown.growthMin, m.growthMin, 5e-4) && near(shown.growthMax, m.growthMax, 5e-4),
             qPrintable(QStringLiteral("%1 %2").arg(m.growthMin).arg(m.growthMax)));
    QVERIFY2(std::abs(shown.largestAngle - m.largestAngle) <= 0.051,
             qPrintable(QStringLiteral("shown %1, measured %2").arg(shown.largestAngle).arg(m.largestAngle)));
    QVERIFY(near(m.growthMin, 1.25, 1e-6) && near(m.growthMax, 1.25, 1e-6));
    // The console said the same lines as the panel.
    QVERIFY(window_->consolePanel()->transcript().contains(panel()->reportText().section('\n', -1)));
    // Refinement meshes the region outside: the layer's points and what they measure stay.
    type("refine min-angle 25 max-cells 20000");
    // The layer's stretched cells are not the 25-degree target's: with them kept out, it is reached.
    QCOMPARE(window_->document()->state().note, QString("target reached"));
    QVERIFY(window_->document()->domain().mesh.cellCount() > before.cells.size() + 200);
    const Domain& refined = window_->document()->domain();
    const MeasuredLayer after = measureLayer(refined, 0.002);
    QCOMPARE(after.columns, m.columns);
    QCOMPARE(after.points, m.points);
    QCOMPARE(after.largestAngle, m.largestAngle);
    QVERIFY(window_->document()->state().layers);
    // Undo twice: the mesh before the layer, bit for bit, and no layer.
    QVERIFY(!run("undo").failedNow());
    QVERIFY(!run("undo").failedNow());
    QVERIFY(imageOf(window_->document()->domain().mesh) == before);
    QVERIFY(!window_->document()->state().layers);
    QCOMPARE(panel()->reportText(), QString("No boundary layer in the mesh."));
  }

  // The layer worker's observer follows the growth (the job's progress bar moves through the points and
  // cells, to their total) and a Cancel from it stops the growth midway: OperationCancelled, which leaves
  // the document its mesh, and the copy given unchanged.
  void theLayerWorkerReportsProgressAndStopsAtCancel() {
    openSquares();
    type("layers 1");
    type("first-height 0.002");
    type("growth 1.25");
    type("max-layers 6");
    const DocumentCopy current = window_->document()->copy();
    const pipeline::BoundaryLayerRequest request = settings().request(current.state.criterion);
    struct Follower : ProgressObserver {
      std::vector<std::pair<std::size_t, std::size_t>> inserted;  // done, total
      std::size_t cancelAfter = 0;                                // 0: never
      void progress(std::string_view stage, std::size_t done, std::size_t total) override {
        if (stage == kLayerInsertStage) inserted.push_back({done, total});
      }
      bool cancelRequested() const override { return cancelAfter && inserted.size() >= cancelAfter; }
    };
    Follower follow;
    const MeshOutcome grown = growLayersSnapshot(current, request, std::nullopt, follow);
    QVERIFY(grown.snapshot.state.layers);
    QVERIFY2(follow.inserted.size() >= 10, qPrintable(QString::number(follow.inserted.size())));
    for (std::size_t k = 1; k < follow.inserted.size(); ++k)
      QVERIFY(follow.inserted[k].first >= follow.inserted[k - 1].first);
    QCOMPARE(follow.inserted.back().first, follow.inserted.back().second);

    // The worker's Cancel stops the growth where it is asked. (That the domain given is left as it was is
    // BoundaryLayerProgressTest's: the worker grows a copy of its snapshot, so no check here could fail.)
    Follower cancel;
    cancel.cancelAfter = 3;
    QVERIFY_THROWS_EXCEPTION(OperationCancelled, growLayersSnapshot(current, request, std::nullopt, cancel));
    QCOMPARE(cancel.inserted.size(), std::size_t(3));
    QVERIFY(cancel.inserted.back().first < cancel.inserted.back().second);
  }

  // Smoothing keeps the layer (its points are ends of constrained edges); an edit by hand drops it, and its
  // undo brings it back; a second layer on a mesh with one is refused.
  void smoothingKeepsTheLayerAndAnEditDropsIt() {
    openSquares();
    type("layers 1");
    type("first-height 0.002");
    type("max-layers 4");
    type("grow-layers");
    QVERIFY(window_->document()->state().layers);
    const MeasuredLayer grown = measureLayer(window_->document()->domain(), 0.002);
    QVERIFY(grown.columns >= 80);
    type("smooth 0.5 3");
    QVERIFY(window_->document()->state().layers);
    const MeasuredLayer smoothed = measureLayer(window_->document()->domain(), 0.002);
    QCOMPARE(smoothed.points, grown.points);
    QCOMPARE(smoothed.largestAngle, grown.largestAngle);
    const CommandResult again = run("grow-layers");
    QVERIFY(again.failedNow());
    QVERIFY2(again.message.contains("boundary layer already"), qPrintable(again.message));
    QVERIFY(!run("insert-vertex 0.8 0.8").failedNow());
    QVERIFY(!window_->document()->state().layers);
    QCOMPARE(panel()->reportText(), QString("No boundary layer in the mesh."));
    QVERIFY(!run("undo").failedNow());
    QVERIFY(window_->document()->state().layers);
    QVERIFY(parseReport(panel()->reportText(), 1).found);
  }

  void badRequestsNameTheOptionAndTheCurveAndChangeNothing() {
    openSquares();
    QVERIFY(!run("layers 1").failedNow());
    const LayerSettings kept = settings();
    const std::pair<const char*, const char*> refused[] = {
        {"layers 7", "--layers 7: there is no curve 7 (the input has 2 curves)"},
        {"layers 1,wing", "layers wing: no curve is named wing (the curves' markers: curve_1, curve_2)"},
        {"first-height 0", "--first-height 0: the height must be positive"},
        {"growth 0.9", "--growth 0.9: the growth ratio must be at least 1"},
        {"max-layers 0", "--max-layers 0: grow at least one layer"},
        {"yplus 1 reynolds 6e6 ref-length -2", "--ref-length -2: the reference length must be positive"},
    };
    for (const auto& [line, message] : refused) {
      const CommandResult r = run(line);
      QVERIFY2(r.failedNow(), line);
      QCOMPARE(r.message, QString(message));
      QVERIFY2(settings() == kept, line);
    }
    // Thicker than the gap (0.5 here, of which a front takes 0.45): the engine's refusal, nothing changed.
    QVERIFY(!run("first-height 0.01").failedNow());
    QVERIFY(!run("growth 1").failedNow());
    QVERIFY(!run("layer-thickness 0.5").failedNow());
    const MeshImage before = imageOf(window_->document()->domain().mesh);
    const quint64 revision = window_->document()->revision();
    const int steps = window_->document()->undoStack()->count();
    const CommandResult r = run("grow-layers");
    QVERIFY(r.failedNow());
    QVERIFY2(r.message.startsWith("--layer-thickness 0.5: the layer cannot fit on curve 1: at its point ("),
             qPrintable(r.message));
    QCOMPARE(window_->document()->revision(), revision);
    QCOMPARE(window_->document()->undoStack()->count(), steps);
    QVERIFY(imageOf(window_->document()->domain().mesh) == before);
    QVERIFY(!window_->document()->state().layers);
    // No wall: the engine's words too.
    QVERIFY(!run("layers none").failedNow());
    QCOMPARE(run("grow-layers").message, QString("--layers: name at least one wall curve"));
  }

  // The settings travel as JSON (the session's settings and the autosave) and come back the same.
  void theSettingsComeBackFromTheirJson() {
    QVERIFY(!run("layers 2").failedNow());
    QVERIFY(!run("yplus 2 reynolds 3e6 ref-length 0.5").failedNow());
    QVERIFY(!run("growth 1.15").failedNow());
    QVERIFY(!run("max-layers 30").failedNow());
    QVERIFY(!run("layer-thickness 0.02").failedNow());
    QVERIFY(!run("fan 5").failedNow());
    const LayerSettings s = settings();
    QCOMPARE(s.walls, std::vector<std::size_t>{2});
    QVERIFY(s.fromYPlus && s.yplus == 2 && s.reynolds == 3e6 && s.refLength == 0.5);
    QVERIFY(s.growth == 1.15 && s.maxLayers == 30 && s.thickness == 0.02 && s.fan == 5);
    const QJsonObject json = window_->operationSettings()->toJson();
    QVERIFY(!run("clear-layers").failedNow());
    QVERIFY(settings() == LayerSettings{});
    window_->operationSettings()->setFromJson(json);
    QVERIFY(settings() == s);
    // The panel shows them.
    QCOMPARE(panel()->findChild<QLineEdit*>("layerGrowth")->text(), QString("1.15"));
    QCOMPARE(panel()->heightText(), heightLine(firstHeightFor(2, 3e6, 0.5)));
    QVERIFY(!run("max-layers none").failedNow());
    QCOMPARE(settings().maxLayers, std::size_t(0));
  }

  // A commands file's bad line is named FILE:LINE, and the program exits 1.
  void aCommandsFileNamesTheLine() {
    test::writeFile(dir_ + "/squares.input", squareInSquare());
    test::writeFile(dir_ + "/run.cmd",
                    "open squares.input\ntriangulate maxmin\nfirst-height 0.002\nlayers 9\ngrow-layers\n");
    const std::string out = test::shellOutput("cd '" + dir_ + "' && '" + HARLEY_STUDIO_EXE +
                                              "' --commands run.cmd < /dev/null; echo \"exit $?\"");
    QVERIFY2(out.find("run.cmd:4: layers: --layers 9: there is no curve 9 (the input has 2 curves)") !=
                 std::string::npos,
             out.c_str());
    QVERIFY2(out.ends_with("exit 1\n"), out.c_str());
  }
};

int main(int argc, char** argv) { return harley::test::runStudioTest<LayerStudioTest>(argc, argv); }

#include "LayerStudioTest.moc"
