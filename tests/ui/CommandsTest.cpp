// The command language (ui/commands) on a real window under Xvfb: lines are parsed with their errors named
// by line and command before anything runs; a commands file opens the example, triangulates, refines, smooths
// and exports a grid that is read back and checked against the input's geometry; the console runs the same
// commands from typed keys; the real harley-studio executable stops at the first failing line with its
// number and status 1; and a menu item, a panel button and the command are one mechanism.
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QLineEdit>
#include <QMenuBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>

#include "MainWindow.h"
#include "commands/CommandLine.h"
#include "commands/CommandRegistry.h"
#include "commands/CommandScript.h"
#include "domain/DomainFromGrid.h"
#include "domain/DomainTriangulation.h"
#include "io/GridFile.h"
#include "io/PointFile.h"
#include "model/EngineJob.h"
#include "model/PartitionState.h"
#include "panels/ConsolePanel.h"
#include "panels/SmoothingPanel.h"
#include "render/VtkRenderWidget.h"
#include "support/RunProgram.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

std::vector<ScriptLine> numbered(const QStringList& texts, const QString& file = "t.cmd") {
  std::vector<ScriptLine> lines;
  for (int k = 0; k < texts.size(); ++k) lines.push_back({texts[k], file + ':' + QString::number(k + 1)});
  return lines;
}

// The menu item whose text (without its & marks) starts with `text`.
QAction* menuAction(QMainWindow& window, const QString& menu, const QString& text) {
  for (QAction* m : window.menuBar()->actions()) {
    if (!m->menu() || m->text().remove('&') != menu) continue;
    for (QAction* a : m->menu()->actions())
      if (a->text().remove('&').startsWith(text)) return a;
  }
  return nullptr;
}

double shoelace(const std::vector<Point2>& polygon) {
  double twice = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return twice / 2;
}

// The domain's area from the input file: the outer curve (the last) less the holes.
double domainArea(const PointInput& input) {
  double area = std::abs(shoelace(input.curves.back().points));
  for (std::size_t k = 0; k + 1 < input.curves.size(); ++k)
    area -= std::abs(shoelace(input.curves[k].points));
  return area;
}

std::size_t cellsReported(const QString& output) {
  std::smatch m;
  const std::string text = output.toStdString();
  if (!std::regex_search(text, m, std::regex("(\\d+) cells"))) return 0;
  return std::stoul(m[1]);
}

std::string inQuotes(const std::string& path) { return "\"" + path + "\""; }

}  // namespace

class CommandsTest : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window_;
  std::string dir_;
  std::string case2_;

  void waitForJob() {
    window_->job()->waitForOutcome();
    QCoreApplication::processEvents();
  }

 private slots:
  void initTestCase() {
    dir_ = test::scratchDirectory("commands");
    case2_ = test::sourcePath("examples/case2.input");
  }

  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->setBatchMode(true);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }

  void cleanup() { window_.reset(); }

  void wordsQuotesAndComments() {
    LineWords w = splitCommandLine("  export-grid \"my dir/a \\\"b\\\".grid\" 'x y' # the rest");
    QCOMPARE(w.error, QString());
    QCOMPARE(w.words, QStringList({"export-grid", "my dir/a \"b\".grid", "x y"}));
    QCOMPARE(splitCommandLine("# only a comment").words.size(), 0);
    QVERIFY(!splitCommandLine("open \"no end").error.isEmpty());
    // Quoting for a line and splitting again gives the word back.
    const QString odd = "a b#c\"d\\e";
    QCOMPARE(splitCommandLine("open " + quoteCommandWord(odd)).words, QStringList({"open", odd}));
  }

  void parseErrorsNameTheLineAndTheCommand() {
    CommandRegistry& r = *window_->commands();
    struct Case {
      QStringList lines;
      QString where;     // the failing line
      QString mustHave;  // a part of what is wrong
    };
    const Case cases[] = {
        {{"frobnicate 1"}, "t.cmd:1: frobnicate: ", "unknown command"},
        {{"# a comment", "", "fit # trailing words are a comment", "refine aspect-ratio x"},
         "t.cmd:4: refine: ",
         "'x'"},
        {{"refine aspect-ratio"}, "t.cmd:1: refine: ", "TARGET missing"},
        {{"refine min-angle 70"}, "t.cmd:1: refine: ", "60 degrees"},
        {{"smooth 0.5"}, "t.cmd:1: smooth: ", "ITERS missing"},
        {{"smooth 1.5 3"}, "t.cmd:1: smooth: ", "[0, 1]"},
        {{"contours 3.5"}, "t.cmd:1: contours: ", "whole number"},
        {{"contours"}, "t.cmd:1: contours: ", "N missing"},
        {{"triangulate sideways"}, "t.cmd:1: triangulate: ", "maxmin or minmax"},
        {{"adapt 3 power"}, "t.cmd:1: adapt: ", "power needs P"},
        {{"adapt 3 max-cells 10 max-cells 20"}, "t.cmd:1: adapt: ", "given twice"},
        {{"fit now"}, "t.cmd:1: fit: ", "too many arguments"},
        {{"open \"unterminated"}, "t.cmd:1: open: ", "not closed"},
        {{"insert-vertex 0"}, "t.cmd:1: insert-vertex: ", "Y missing"},
        {{"delete-vertex 1 2 --force --force"}, "t.cmd:1: delete-vertex: ", "--force given twice"},
        {{"delete-vertex 1 --force"}, "t.cmd:1: delete-vertex: ", "Y missing"},
        {{"move-vertex 1 2 3 4 --forced"}, "t.cmd:1: move-vertex: ", "too many arguments ('--forced')"},
        {{"partition 13"}, "t.cmd:1: partition: ", "DIM takes a whole number in [0, 12]"},
        {{"partition 2 spectral balance weight"}, "t.cmd:1: partition: ", "balance takes cells or edges"},
    };
    for (const Case& c : cases) {
      const ScriptOutcome out = runCommandLines(r, numbered(c.lines));
      QVERIFY2(!out.ok, qPrintable(c.lines.join(" / ")));
      QVERIFY2(out.failure.startsWith(c.where) && out.failure.contains(c.mustHave), qPrintable(out.failure));
    }
    // Every line is parsed before any runs: a bad line 2 leaves line 1's open undone.
    const ScriptOutcome out =
        runCommandLines(r, numbered({"open " + QString::fromStdString(inQuotes(case2_)), "smooth x 3"}));
    QVERIFY(out.failure.startsWith("t.cmd:2: smooth: "));
    QVERIFY(!window_->document()->hasInput());
  }

  void unavailableCommandsAnswerUntilReplaced() {
    // A registry of its own: the window's has the real editing commands.
    CommandRegistry r(window_->job());
    r.addUnavailable("insert-vertex",
                     {CommandParam::real("X", -1e9, 1e9), CommandParam::real("Y", -1e9, 1e9)},
                     "Inserts a vertex.", "editing is not built");
    QVERIFY(r.find("insert-vertex") && !r.isAvailable("insert-vertex"));
    ScriptOutcome out = runCommandLines(r, numbered({"insert-vertex 0.5 0.25"}));
    QVERIFY2(out.failure.startsWith("t.cmd:1: insert-vertex: not available yet"), qPrintable(out.failure));
    QVERIFY(r.helpText("insert-vertex").contains("insert-vertex X Y"));

    // Another part registers the real command under the same name: it replaces the placeholder.
    double gotX = 0, gotY = 0;
    Command real;
    real.name = "insert-vertex";
    real.params = {CommandParam::real("X", -1e9, 1e9), CommandParam::real("Y", -1e9, 1e9)};
    real.help = "test";
    real.run = [&](const CommandArgs& a) {
      gotX = a.real("X");
      gotY = a.real("Y");
      return CommandResult::ok("inserted");
    };
    r.add(real);
    QVERIFY(r.isAvailable("insert-vertex"));
    out = runCommandLines(r, numbered({"insert-vertex 0.5 -0.25"}));
    QVERIFY2(out.ok, qPrintable(out.failure));
    QCOMPARE(gotX, 0.5);
    QCOMPARE(gotY, -0.25);
    QCOMPARE(out.output, QStringList({"inserted"}));
    // The window's editing commands are the real ones.
    for (const char* name : {"insert-vertex", "delete-vertex", "move-vertex", "swap-edge"})
      QVERIFY2(window_->commands()->isAvailable(name), name);
  }

  // A commands file edits the triangulated case 2 mesh (swap an edge, move a vertex, insert two vertices and
  // delete one) and exports it; the grid read back holds exactly those edits, found by coordinates.
  void aCommandsFileEditsAMeshAndExportsIt() {
    QVERIFY2(
        runCommandLines(*window_->commands(),
                        numbered({"open " + QString::fromStdString(inQuotes(case2_)), "triangulate maxmin"}))
            .ok,
        "open and triangulate");
    const DocumentCopy snapshot = window_->document()->copy();
    const Mesh& m = snapshot.domain.mesh;
    std::vector<bool> onCurve(m.vertexCount(), false);
    for (const DomainCurve& c : snapshot.domain.curves)
      for (VertexId v : c.vertices) onCurve[v] = true;
    const auto centroid = [&](TriangleId t) {
      const Triangle& T = m.triangle(t);
      return Point2{(m.point(T.v[0]).x + m.point(T.v[1]).x + m.point(T.v[2]).x) / 3,
                    (m.point(T.v[0]).y + m.point(T.v[1]).y + m.point(T.v[2]).y) / 3};
    };
    const auto orient = [](const Point2& a, const Point2& b, const Point2& c) {
      return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    };
    std::vector<TriangleId> cells;
    for (TriangleId t = 0; t < m.triangleSlotCount(); ++t)
      if (m.isCell(t)) cells.push_back(t);
    QVERIFY(cells.size() > 20);
    // Two cells far apart for the insertions; the swap and the move far from both.
    const Point2 p1 = centroid(cells.front()), p2 = centroid(cells.back());
    const auto farFromInsertions = [&](const Point2& q) {
      return std::hypot(q.x - p1.x, q.y - p1.y) > 0.3 && std::hypot(q.x - p2.x, q.y - p2.y) > 0.3;
    };
    // An interior vertex, away from all that, moved a twentieth of the way to its neighbours' centroid.
    VertexId moved = kNoId;
    Point2 from{}, to{};
    for (VertexId v = 0; v < m.vertexCount() && moved == kNoId; ++v) {
      if (onCurve[v]) continue;
      const Point2 p = m.point(v);
      if (!farFromInsertions(p)) continue;
      double sx = 0, sy = 0;
      int k = 0;
      bool inCell = false;
      for (TriangleId t : cells) {
        const Triangle& T = m.triangle(t);
        const int at = T.indexOf(v);
        if (at < 0) continue;
        inCell = true;
        for (int j = 1; j < 3; ++j) {
          sx += m.point(T.v[(at + j) % 3]).x;
          sy += m.point(T.v[(at + j) % 3]).y;
          ++k;
        }
      }
      if (!inCell || k == 0) continue;
      moved = v;
      from = p;
      to = {p.x + 0.05 * (sx / k - p.x), p.y + 0.05 * (sy / k - p.y)};
    }
    QVERIFY(moved != kNoId);
    // Counted now: the edits change the document's one mesh in place (ui/model/Document.h).
    std::vector<bool> ofCell(m.vertexCount(), false);  // the grid holds the vertices of cells only
    for (TriangleId t : cells)
      for (VertexId v : m.triangle(t).v) ofCell[v] = true;
    const std::size_t before = std::count(ofCell.begin(), ofCell.end(), true);
    const auto num = [](double x) { return QString::number(x, 'g', 17); };
    const std::string grid = dir_ + "/edited.grid";
    ScriptOutcome out = runCommandLines(
        *window_->commands(),
        numbered({"move-vertex " + num(from.x) + " " + num(from.y) + " " + num(to.x) + " " + num(to.y),
                  "insert-vertex " + num(p1.x) + " " + num(p1.y),
                  "insert-vertex " + num(p2.x) + " " + num(p2.y),
                  "delete-vertex " + num(p1.x) + " " + num(p1.y)}));
    QVERIFY2(out.ok, qPrintable(out.failure));
    // The swap last, on the mesh as the edits left it (in place), so that no later edit flips it back.
    // A swappable edge: between two cells, not a boundary segment, its quadrilateral strictly convex.
    Point2 mid{}, c{}, d{};
    bool haveSwap = false;
    for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
      if (!m.isCell(t)) continue;
      for (int i = 0; i < 3 && !haveSwap; ++i) {
        const Triangle& T = m.triangle(t);
        const TriangleId u = T.n[i];
        if (u == kNoId || !m.isCell(u) || m.isConstrained(t, i)) continue;
        const Triangle& U = m.triangle(u);
        const VertexId a = T.v[(i + 1) % 3], b = T.v[(i + 2) % 3], apexT = T.v[i];
        const VertexId apexU = U.v[U.neighbourIndex(t)];
        const Point2 &pa = m.point(a), &pb = m.point(b), &pc = m.point(apexT), &pd = m.point(apexU);
        if (!(orient(pc, pd, pa) * orient(pc, pd, pb) < 0 && orient(pa, pb, pc) * orient(pa, pb, pd) < 0))
          continue;
        mid = {(pa.x + pb.x) / 2, (pa.y + pb.y) / 2};
        c = pc;
        d = pd;
        haveSwap = true;
      }
      if (haveSwap) break;
    }
    QVERIFY(haveSwap);
    out = runCommandLines(*window_->commands(),
                          numbered({"swap-edge " + num(mid.x) + " " + num(mid.y),
                                    "export-grid " + QString::fromStdString(inQuotes(grid))}));
    QVERIFY2(out.ok, qPrintable(out.failure));

    const Grid g = readGridFile(grid);
    const Domain domain = domainFromGrid(g);
    std::string why;
    QVERIFY2(domain.mesh.isValid(&why), why.c_str());
    const auto has = [&](const Point2& p) {
      return std::any_of(g.points.begin(), g.points.end(),
                         [&](const Point2& q) { return q.x == p.x && q.y == p.y; });
    };
    QCOMPARE(g.points.size(), before + 1);
    QVERIFY(has(p2));
    QVERIFY(!has(p1));
    QVERIFY(has(to));
    QVERIFY(!has(from));
    bool swapped = false;  // the new diagonal joins the two apexes
    for (const auto& e : g.edgeVertices) {
      const Point2 &a = g.points[e[0]], &b = g.points[e[1]];
      if ((a.x == c.x && a.y == c.y && b.x == d.x && b.y == d.y) ||
          (a.x == d.x && a.y == d.y && b.x == c.x && b.y == c.y))
        swapped = true;
    }
    QVERIFY(swapped);
    // Five edits, each one undo step after triangulate.
    QCOMPARE(window_->document()->undoStack()->count(), 6);
  }

  // Issue 17: a commands file never drops unexported changes. An `open` after an edit fails at its line
  // with the reason, typed (CommandRefusal::UnexportedChanges, not read from the text), and the edited mesh,
  // its undo history and the lines after it are kept from harm; `open --discard FILE` opens, and help and
  // the real executable say so.
  void aCommandsFileKeepsUnexportedChangesUnlessToldToDiscard() {
    const QString grid = QString::fromStdString(test::sourcePath("examples/case4/channel.grid"));
    const QString soln = QString::fromStdString(test::sourcePath("examples/case4/channel.soln"));
    const QString case1 = QString::fromStdString(test::sourcePath("examples/case1.input"));
    const std::string after = dir_ + "/after-refused-open.grid";
    std::filesystem::remove(after);
    CommandRegistry& r = *window_->commands();
    ScriptOutcome out = runCommandLines(
        r, numbered({"open " + quoteCommandWord(grid), "open-solution " + quoteCommandWord(soln),
                     "insert-vertex 1.0 0.5", "open " + quoteCommandWord(case1),
                     "export-grid " + QString::fromStdString(inQuotes(after))}));
    QVERIFY(!out.ok);
    QVERIFY2(out.failure.startsWith("t.cmd:4: open: ") && out.failure.contains("open --discard"),
             qPrintable(out.failure));
    QVERIFY(!std::filesystem::exists(after));
    QCOMPARE(window_->document()->inputPath(), grid);
    QVERIFY(window_->document()->isModified());
    const int steps = window_->document()->undoStack()->count();
    QVERIFY(steps >= 2);  // the solution and the edit
    // The refusal is data.
    ParsedCommand open = r.parse("open " + quoteCommandWord(case1));
    open.source = CommandSource::Script;
    const CommandResult refused = r.runToEnd(open);
    QVERIFY(refused.failedNow());
    QCOMPARE(refused.refusal, CommandRefusal::UnexportedChanges);
    QCOMPARE(window_->document()->undoStack()->count(), steps);
    // Told to drop them, it opens; the keyword stands in the syntax.
    QVERIFY2(r.helpText("open").startsWith("open [--discard] FILE"), qPrintable(r.helpText("open")));
    out = runCommandLines(r, numbered({"open --discard " + quoteCommandWord(case1)}));
    QVERIFY2(out.ok, qPrintable(out.failure));
    QCOMPARE(window_->document()->inputPath(), case1);
    QVERIFY(!window_->document()->isModified());
    QVERIFY(runCommandLines(r, numbered({"open --discard --discard x"})).failure.contains("given twice"));

    // The executable stops there with status 1 and the line's number.
    const std::string script = dir_ + "/refused-open.cmd";
    test::writeFile(script, "open " + inQuotes(grid.toStdString()) + "\ninsert-vertex 1.0 0.5\nopen " +
                                inQuotes(case1.toStdString()) + "\nexport-grid " + inQuotes(after) + "\n");
    test::ProgramOutcome run = test::runProgram(dir_, HARLEY_STUDIO_EXE, "--commands '" + script + "'");
    QVERIFY2(run.exitCode == 1, run.out.c_str());
    QVERIFY2(
        run.out.find(script + ":3: open: the mesh has changes that are not exported") != std::string::npos,
        run.out.c_str());
    QVERIFY(!std::filesystem::exists(after));
  }

  // The summary of an opened grid counts the grid's points, not the mesh's vertices (which include the four
  // corners of the box round the curves).
  void theOpenSummaryCountsTheGridsPoints() {
    const std::string path = test::sourcePath("examples/case4/channel.grid");
    const Grid grid = readGridFile(path);
    const CommandResult r =
        window_->commands()->runToEnd(window_->commands()->parse("open", {QString::fromStdString(path)}));
    QVERIFY2(!r.failedNow(), qPrintable(r.message));
    const QString expected = QString("%1 cells, %2 vertices").arg(grid.cellCount).arg(grid.points.size());
    QVERIFY2(r.output.contains(expected), qPrintable(r.output + " lacks " + expected));
    QCOMPARE(window_->document()->domain().mesh.vertexCount(), grid.points.size() + kBoxCornerCount);
  }

  void aCommandsFileRefinesSmoothsAndExportsAGridThatReadsBack() {
    const std::string grid = dir_ + "/refined smoothed.grid";  // a space: the name is quoted
    const std::string script = dir_ + "/refine.cmd";
    test::writeFile(script,
                    "# case 2, refined and smoothed\n"
                    "open " +
                        inQuotes(case2_) +
                        "\n"
                        "triangulate maxmin\n"
                        "refine min-angle 25 max-cells 20000   # stops at the angle or the count\n"
                        "smooth 0.5 3\n"
                        "export-grid " +
                        inQuotes(grid) + "\n");
    QString error;
    const std::vector<ScriptLine> lines = readCommandsFile(QString::fromStdString(script), error);
    QCOMPARE(error, QString());
    QCOMPARE(int(lines.size()), 6);
    const ScriptOutcome out = runCommandLines(*window_->commands(), lines);
    QVERIFY2(out.ok, qPrintable(out.failure));
    // What the commands said: the refinement's and the smoothing's cell counts (smoothing moves, adds none).
    QString triangulated, refined, smoothed;
    for (const QString& o : out.output) {
      if (o.startsWith("Triangulate")) triangulated = o;
      if (o.startsWith("Refine:")) refined = o;
      if (o.startsWith("Smooth:")) smoothed = o;
    }
    const QString said = out.output.join('\n');
    QVERIFY2(!triangulated.isEmpty() && !refined.isEmpty() && !smoothed.isEmpty(), qPrintable(said));
    const std::size_t cells = cellsReported(smoothed);
    QCOMPARE(cellsReported(refined), cells);
    QVERIFY2(cells > cellsReported(triangulated) && cells <= 20000, qPrintable(said));

    // The grid, read back by the engine's reader, is that mesh: valid, as many cells, and it tiles the
    // domain the input file describes (area, and Euler's formula for a domain with holes).
    const Grid g = readGridFile(grid);
    QCOMPARE(std::size_t(g.cellCount), cells);
    const Domain domain = domainFromGrid(g);
    std::string why;
    QVERIFY2(domain.mesh.isValid(&why), why.c_str());
    const PointInput input = readPointFile(case2_);
    QCOMPARE(g.curveCount(), input.curves.size());
    const long long euler =
        (long long)g.points.size() - (long long)g.edgeVertices.size() + (long long)g.cellCount;
    QCOMPARE(euler, 2LL - (long long)input.curves.size());
    double area = 0;
    for (TriangleId t = 0; t < domain.mesh.triangleSlotCount(); ++t) {
      if (!domain.mesh.isCell(t)) continue;
      const Triangle& tri = domain.mesh.triangle(t);
      area +=
          shoelace({domain.mesh.point(tri.v[0]), domain.mesh.point(tri.v[1]), domain.mesh.point(tri.v[2])});
    }
    // The area the grid's boundary edges enclose (each oriented with its cell on the left)...
    double enclosed = 0;
    for (std::uint32_t e : g.boundaryEdges) {
      Point2 a = g.points[g.edgeVertices[e][0]], b = g.points[g.edgeVertices[e][1]];
      if (g.edgeCells[e][0] == kNoId) std::swap(a, b);
      enclosed += (a.x * b.y - b.x * a.y) / 2;
    }
    QVERIFY2(std::abs(area - enclosed) < 1e-12 * enclosed,
             qPrintable(QString("%1 vs %2").arg(area, 0, 'g', 17).arg(enclosed, 0, 'g', 17)));
    // ... is the input's, but for the boundary points refinement put on the smooth curves.
    QVERIFY2(std::abs(area - domainArea(input)) < 1e-6 * domainArea(input),
             qPrintable(QString("%1 vs %2").arg(area, 0, 'g', 17).arg(domainArea(input), 0, 'g', 17)));
    // Undo steps: triangulate, refine, smooth.
    QCOMPARE(window_->document()->undoStack()->count(), 3);

    // The partition command splits that mesh into 2^2 parts, each cell in one.
    const ScriptOutcome parted = runCommandLines(*window_->commands(), numbered({"partition 2 coordinate"}));
    QVERIFY2(parted.ok, qPrintable(parted.failure));
    QVERIFY2(parted.output.join(' ').contains("4 parts"), qPrintable(parted.output.join(' ')));
    const auto& partition = window_->document()->state().partition;
    QVERIFY(partition && partition->result.partCount == 4);
    QCOMPARE(partition->result.part.size(), cells);
  }

  void theConsoleRunsTypedCommands() {
    ConsolePanel* console = window_->consolePanel();
    QLineEdit* input = console->input();
    QVERIFY(input->isVisible());
    input->setFocus();
    QTest::keyClicks(input, "open " + QString::fromStdString(inQuotes(case2_)));
    QTest::keyClick(input, Qt::Key_Return);
    window_->job()->waitForOutcome();  // the file is read off the GUI thread
    QVERIFY(window_->document()->hasInput());
    QTest::keyClicks(input, "triangulate minmax");
    QTest::keyClick(input, Qt::Key_Return);
    QVERIFY(window_->job()->isRunning() || window_->document()->hasMesh());
    waitForJob();
    QVERIFY(window_->document()->hasMesh());
    const std::size_t cells = window_->document()->domain().mesh.cellCount();
    QString transcript = console->transcript();
    QVERIFY2(transcript.contains("> triangulate minmax"), qPrintable(transcript));
    QVERIFY2(transcript.contains(QString("Triangulate (MinMax): %1 cells").arg(cells)),
             qPrintable(transcript));

    // A bad line is named by its number in the console's session, and changes nothing.
    QTest::keyClicks(input, "smooth 2 3");
    QTest::keyClick(input, Qt::Key_Return);
    transcript = console->transcript();
    QVERIFY2(transcript.contains("line 3: smooth: COEFF takes a number in [0, 1], not '2'"),
             qPrintable(transcript));
    QCOMPARE(window_->document()->undoStack()->count(), 1);

    // History: Up recalls the last line, Up again the one before, Down goes back.
    QTest::keyClick(input, Qt::Key_Up);
    QCOMPARE(input->text(), QString("smooth 2 3"));
    QTest::keyClick(input, Qt::Key_Up);
    QCOMPARE(input->text(), QString("triangulate minmax"));
    QTest::keyClick(input, Qt::Key_Down);
    QCOMPARE(input->text(), QString("smooth 2 3"));
    input->clear();

    // undo from the console is the document's undo; help lists the commands.
    QTest::keyClicks(input, "undo");
    QTest::keyClick(input, Qt::Key_Return);
    QVERIFY(!window_->document()->hasMesh());
    QTest::keyClicks(input, "help");
    QTest::keyClick(input, Qt::Key_Return);
    transcript = console->transcript();
    for (const QString& name : window_->commands()->names())
      QVERIFY2(transcript.contains("  " + name), qPrintable(name));

    // The View menu hides and shows the console dock.
    QAction* toggle = menuAction(*window_, "View", "Console");
    QVERIFY(toggle);
    auto* dock = window_->findChild<QDockWidget*>("consoleDock");
    QVERIFY(dock && dock->isVisible());
    toggle->trigger();
    QVERIFY(!dock->isVisible());
    toggle->trigger();
    QVERIFY(dock->isVisible());
  }

  void theMenuItemThePanelButtonAndTheCommandAreOneMechanism() {
    CommandRegistry& r = *window_->commands();
    QSignalSpy finished(&r, &CommandRegistry::commandFinished);
    const QString path = QString::fromStdString(case2_);
    QCOMPARE(r.runToEnd(r.parse("open", {path})).failedNow(), false);

    // The menu item runs the command `triangulate maxmin` through the registry.
    QAction* item = menuAction(*window_, "Mesh", "Triangulate MaxMin");
    QVERIFY(item);
    item->trigger();
    waitForJob();
    QVERIFY(window_->document()->hasMesh());
    QVERIFY(!finished.isEmpty());
    QCOMPARE(finished.last().at(0).toString(), QString("triangulate maxmin"));
    const Mesh* byMenu = &window_->document()->domain().mesh;

    // The command in a second window gives the same document.
    MainWindow other;
    other.setBatchMode(true);
    const ScriptOutcome out = runCommandLines(
        *other.commands(), numbered({"open " + quoteCommandWord(path), "triangulate maxmin"}));
    QVERIFY2(out.ok, qPrintable(out.failure));
    const Mesh* byCommand = &other.document()->domain().mesh;
    QCOMPARE(byCommand->cellCount(), byMenu->cellCount());
    QVERIFY(byCommand->points() == byMenu->points());
    QCOMPARE(other.document()->undoStack()->count(), window_->document()->undoStack()->count());

    // The Smoothing panel's button runs `smooth` with the panel's values, as the command does.
    window_->smoothingPanel()->setValues(0.4, 2);
    auto* button = window_->smoothingPanel()->findChild<QPushButton*>();
    QVERIFY(button && button->isEnabled());
    QTest::mouseClick(button, Qt::LeftButton);
    waitForJob();
    QCOMPARE(finished.last().at(0).toString(), QString("smooth"));
    QVERIFY(runCommandLines(*other.commands(), numbered({"smooth 0.4 2"})).ok);
    QVERIFY(window_->document()->domain().mesh.points() == other.document()->domain().mesh.points());

    // Edit > Undo is the undo command; the undone state is the same in both.
    QAction* undo = menuAction(*window_, "Edit", "Undo");
    QVERIFY(undo && undo->isEnabled());
    undo->trigger();
    QCOMPARE(finished.last().at(0).toString(), QString("undo"));
    QVERIFY(runCommandLines(*other.commands(), numbered({"undo"})).ok);
    QVERIFY(window_->document()->domain().mesh.points() == other.document()->domain().mesh.points());
    QVERIFY(window_->document()->domain().mesh.points() == byMenu->points());
  }

  void theExecutableStopsAtTheFirstFailingLine() {
    const std::string exported = dir_ + "/before.grid";
    const std::string after = dir_ + "/after.grid";
    std::filesystem::remove(exported);
    std::filesystem::remove(after);
    const std::string square = dir_ + "/square.input";  // small: the program starts three times
    test::writeFile(square, "1\n4\n0 0\n1 0\n1 1\n0 1\n");
    const std::string script = dir_ + "/fails.cmd";
    test::writeFile(script,
                    "# a run that fails on line 5\n"
                    "open " +
                        inQuotes(square) +
                        "\n"
                        "triangulate maxmin\n"
                        "export-grid " +
                        inQuotes(exported) +
                        "\n"
                        "export-solution x.soln   # there is no solution\n"
                        "export-grid " +
                        inQuotes(after) + "\n");
    test::ProgramOutcome run = test::runProgram(dir_, HARLEY_STUDIO_EXE, "--commands '" + script + "'");
    QVERIFY2(run.exitCode == 1, run.out.c_str());
    QVERIFY2(
        run.out.find(script + ":5: export-solution: There is no solution to export.") != std::string::npos,
        run.out.c_str());
    QVERIFY(std::filesystem::exists(exported));  // the lines before ran
    QVERIFY(!std::filesystem::exists(after));    // the ones after did not

    // A file that ends at quit exits 0 and runs nothing after it.
    test::writeFile(script, "open " + inQuotes(square) + "\nquit\nexport-grid " + inQuotes(after) + "\n");
    run = test::runProgram(dir_, HARLEY_STUDIO_EXE, "--commands '" + script + "'");
    QVERIFY2(run.exitCode == 0, run.out.c_str());
    QVERIFY(!std::filesystem::exists(after));

    // A bad argument is found before anything runs, with its line.
    test::writeFile(script, "export-grid " + inQuotes(after) + "\nrefine min-angle many\n");
    run = test::runProgram(dir_, HARLEY_STUDIO_EXE, "--commands '" + script + "'");
    QVERIFY2(run.exitCode == 1, run.out.c_str());
    QVERIFY2(run.out.find(script + ":2: refine: TARGET takes a number") != std::string::npos,
             run.out.c_str());
    QVERIFY(!std::filesystem::exists(after));

    // A commands file that cannot be read.
    run = test::runProgram(dir_, HARLEY_STUDIO_EXE, "--commands '" + dir_ + "/none.cmd'");
    QVERIFY2(run.exitCode == 1 && run.out.find("none.cmd") != std::string::npos, run.out.c_str());
  }
};

int main(int argc, char** argv) { return test::runStudioTest<CommandsTest>(argc, argv); }

#include "CommandsTest.moc"
