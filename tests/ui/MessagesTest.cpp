// What the studio says (issue 17): a running operation the user cancels is reported as cancelled, in the
// console's plain text and the log's, not as an error; undo says what it undid and the mesh it is back to,
// without the note of the step before (which belongs to that step, not to the one undone), and redo gives
// the redone step's own note; an edit's message numbers vertices as the exported grid does. On a real
// window under Xvfb, driven by the console.
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QRegularExpression>
#include <QTextDocument>
#include <QtTest>
#include <cmath>

#include "MainWindow.h"
#include "io/GridFile.h"
#include "panels/ConsolePanel.h"
#include "panels/LogPanel.h"
#include "support/Generators.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

// The grid point (1-based) at exactly `p` in a grid file, or 0.
std::size_t gridPointAt(const Grid& grid, const Point2& p) {
  for (std::size_t k = 0; k < grid.points.size(); ++k)
    if (grid.points[k].x == p.x && grid.points[k].y == p.y) return k + 1;
  return 0;
}

// The whole number after `word ` in `text` (0 when there is none).
std::size_t numberAfter(const QString& text, const QString& word) {
  const QRegularExpressionMatch m = QRegularExpression(word + " (\\d+)").match(text);
  return m.hasMatch() ? m.captured(1).toULongLong() : 0;
}

QString coordinates(const Point2& p) {
  return QString::number(p.x, 'g', 17) + " " + QString::number(p.y, 'g', 17);
}

}  // namespace

class MessagesTest : public QObject, test::StudioWindowFixture {
  Q_OBJECT

  QString transcript() { return window_->consolePanel()->transcript(); }
  QString consoleHtml() {
    return window_->consolePanel()->findChild<QPlainTextEdit*>("consoleOutput")->document()->toHtml();
  }
  QString lastLine() { return transcript().section('\n', -1); }
  Grid exported(const char* name) {
    const std::string path = dir_ + "/" + name;
    type("export-grid \"" + QString::fromStdString(path) + "\"");
    return readGridFile(path);
  }

 private slots:
  void init() { QVERIFY(openWindow()); }
  void cleanup() { closeWindow(); }

  void aCancelledOperationIsNoError() {
    // Far more points than one progress report's 16384: the cancel is seen before the end.
    const std::string dir = test::scratchDirectory("aCancelledOperationIsNoError");
    std::string points = "0\n400000\n";
    for (const Point2& p : test::uniformPoints(400'000, 3))
      points += std::to_string(p.x) + " " + std::to_string(p.y) + "\n";
    test::writeFile(dir + "/many.input", points);
    type("open \"" + QString::fromStdString(dir + "/many.input") + "\"");
    QVERIFY(window_->document()->hasInput());
    QVERIFY(!window_->document()->hasMesh());
    typeOnly("triangulate maxmin");
    QVERIFY(window_->job()->isRunning());
    typeOnly("cancel");
    QTRY_VERIFY(!window_->job()->isRunning());
    QVERIFY(!window_->document()->hasMesh());
    QTRY_VERIFY2(transcript().contains("cancelled; the mesh is as it was"), qPrintable(transcript()));
    QVERIFY2(!consoleHtml().contains("#b00020"), qPrintable(consoleHtml()));
    const QString log = window_->logPanel()->text();
    QVERIFY2(log.contains("cancelled; the mesh is as it was") && !log.contains("error: "), qPrintable(log));
  }

  void undoSaysWhatItUndid() {
    type("open " + test::quotedSource("examples/case2.input"));
    type("triangulate maxmin");
    type("refine aspect-ratio 1.6 max-cells 2000");
    const QString note = window_->document()->state().note;
    QVERIFY(!note.isEmpty());  // why the refinement stopped
    type("smooth 0.5 3");
    type("undo");
    const QString undid = lastLine();
    QVERIFY2(undid.startsWith("Undid Smooth"), qPrintable(undid));
    QVERIFY2(undid.contains(QString("back to %1 cells").arg(window_->document()->domain().mesh.cellCount())),
             qPrintable(undid));
    QVERIFY2(!undid.contains(note), qPrintable(undid + " has the refinement's note " + note));
    type("undo");
    type("redo");
    const QString redid = lastLine();
    QVERIFY2(redid.startsWith("Redid Refine") && redid.contains(note), qPrintable(redid));
  }

  // An edit's message numbers vertices as the exported grid does (and the Properties panel and the pick
  // text), not by the mesh's own ids: "deleted vertex N" names the point the grid exported before the
  // deletion has at that place, "inserted vertex N" the one the grid exported after the insertion has, and a
  // curve point's deletion says its curve as the grid's curves count them.
  void editMessagesNumberVerticesAsTheGrid() {
    type("open " + test::quotedSource("examples/case2.input"));
    type("triangulate maxmin");
    const Grid before = exported("before.grid");
    // An interior point: the last one the grid numbers, so its number is far from its mesh id.
    const Point2 inner = before.points.back();
    type("delete-vertex " + coordinates(inner));
    QVERIFY2(lastLine().startsWith("deleted vertex "), qPrintable(lastLine()));
    QCOMPARE(numberAfter(lastLine(), "vertex"), gridPointAt(before, inner));

    // A curve point: the first of the first curve whose deletion is allowed.
    const Grid interiorGone = exported("interior-gone.grid");
    bool deleted = false;
    for (std::size_t k = 0; k < interiorGone.points.size() && !deleted; ++k) {
      const Point2 p = interiorGone.points[k];
      type("delete-vertex " + coordinates(p) + " --force");  // a curve point changes the domain's shape
      if (!lastLine().startsWith("deleted vertex ")) continue;
      deleted = true;
      QCOMPARE(numberAfter(lastLine(), "vertex"), gridPointAt(interiorGone, p));
      QVERIFY2(lastLine().contains("from curve 1"), qPrintable(lastLine()));
      QVERIFY2(!lastLine().contains("is now vertex"), qPrintable(lastLine()));
    }
    QVERIFY(deleted);

    // An inserted vertex (at the largest cell's centroid), numbered as the grid written after it has it.
    const Point2 at = test::largestCellCentroid(window_->document()->domain().mesh);
    type("insert-vertex " + coordinates(at));
    const QString inserted = lastLine();
    QVERIFY2(inserted.startsWith("inserted vertex "), qPrintable(inserted));
    const Grid after = exported("after.grid");
    const std::size_t number = numberAfter(inserted, "vertex");
    QVERIFY(number >= 1 && number <= after.points.size());
    const Point2 there = after.points[number - 1];
    QVERIFY2(std::hypot(there.x - at.x, there.y - at.y) < 1e-12,
             qPrintable(QString("grid point %1 is at %2").arg(number).arg(coordinates(there))));
  }
};

int main(int argc, char** argv) { return harley::test::runStudioTest<MessagesTest>(argc, argv); }
#include "MessagesTest.moc"
