// The Size field panel (issue 19) driven with real events: a part typed and added (run as its command), a
// row switched off with the keyboard and on again, a row edited in place (a bad edit refused with the
// reason, the rows and settings as they were), a row removed; Show h colouring the view by the size field
// (the drawn field's values are h at the vertices, checked against the field built here) with contour
// lines; and Refine to size, after which the panel's share of edges in [0.7, 1.4] of h and its histogram
// agree with the test's own count over the mesh's edges.
#include <vtkLookupTable.h>
#include <vtkNew.h>

#include <QAbstractButton>
#include <QCheckBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QRegularExpression>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "MainWindow.h"
#include "commands/CommandRegistry.h"
#include "model/DisplaySettings.h"
#include "model/EditController.h"
#include "model/EngineJob.h"
#include "model/OperationSettings.h"
#include "model/SizeFieldTask.h"
#include "model/SizeStatisticsTask.h"
#include "panels/ConsolePanel.h"
#include "panels/HistogramWidget.h"
#include "panels/SizePanel.h"
#include "render/MeshView.h"
#include "size/BuildSizeField.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"
#include "tools/EditToolbar.h"

using namespace harley;
using namespace harley::ui;

namespace {

// The test's own count of the panel's statistics: the cells' edges as vertex pairs, each once, and how many
// have a length over h at the midpoint within [0.7, 1.4]; with the share line the panel starts with.
struct OwnShare {
  std::size_t edges = 0;
  std::size_t within = 0;
  QString text;
};

OwnShare ownShare(const Mesh& mesh, const SizeField& field) {
  std::set<std::pair<VertexId, VertexId>> edges;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    for (int i = 0; i < 3; ++i) {
      const VertexId a = mesh.triangle(t).v[i], b = mesh.triangle(t).v[(i + 1) % 3];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  }
  OwnShare own;
  own.edges = edges.size();
  for (const auto& [u, v] : edges) {
    const Point2 a = mesh.point(u), b = mesh.point(v);
    const double r = std::hypot(b.x - a.x, b.y - a.y) / field.sizeAt({(a.x + b.x) / 2, (a.y + b.y) / 2});
    own.within += r >= 0.7 && r <= 1.4;
  }
  own.text = QString("%1% of the %2 edges within [0.7, 1.4] of h")
                 .arg(100.0 * double(own.within) / double(own.edges), 0, 'f', 1)
                 .arg(own.edges);
  return own;
}

}  // namespace

class SizePanelTest : public QObject, public test::StudioWindowFixture {
  Q_OBJECT

  template <class W>
  W* child(const char* name) {
    W* w = window_->findChild<W*>(name);
    if (!w) qWarning("no %s", name);
    return w;
  }
  const SizeSettings& settings() const { return window_->operationSettings()->size(); }
  void waitForJob() {
    window_->job()->waitForOutcome();
    QCoreApplication::processEvents();
  }
  void openCase3() {
    QVERIFY(
        window_->runCommandToEnd("open", {QString::fromStdString(test::sourcePath("examples/case3.input"))}));
    QVERIFY(window_->runCommandToEnd("triangulate", {"maxmin"}));
  }
  void showPanel() {
    QVERIFY(window_->runCommandToEnd("panel", {"size", "on"}));
    QTRY_VERIFY(child<QListWidget>("sizeParts")->isVisible());
  }
  void addPart(const QString& line) {
    QLineEdit* edit = child<QLineEdit>("sizePartLine");
    edit->setFocus();
    QTest::keyClicks(edit, line);
    QTest::mouseClick(child<QAbstractButton>("sizeAdd"), Qt::LeftButton);
    QCoreApplication::processEvents();
  }
  QStringList rows() {
    QStringList out;
    QListWidget* list = child<QListWidget>("sizeParts");
    for (int k = 0; k < list->count(); ++k)
      out << (list->item(k)->checkState() == Qt::Checked ? "on " : "off ") + list->item(k)->text();
    return out;
  }

 private slots:
  void init() { QVERIFY(openWindow()); }
  void cleanup() { closeWindow(); }

  void partsAreAddedSwitchedEditedAndRemoved() {
    openCase3();
    showPanel();
    addPart("attractor curve:2:0.02:0.1:0.5:2");
    QCOMPARE(settings().spec.attractors.size(), std::size_t(1));
    QVERIFY2(window_->consolePanel()->transcript().contains("> attractor curve:2:0.02:0.1:0.5:2"),
             qPrintable(window_->consolePanel()->transcript()));
    QCOMPARE(child<QLineEdit>("sizePartLine")->text(), QString());  // taken
    QLineEdit* line = child<QLineEdit>("sizePartLine");
    QTest::keyClicks(line, "size-disc 1,0,0.2:0.03:0.4");
    QTest::keyClick(line, Qt::Key_Return);
    QCOMPARE(rows(), QStringList({"on attractor curve:2:0.02:0.1:0.5:2", "on size-disc 1,0,0.2:0.03:0.4"}));
    // A refused part (a curve the input does not have) is the command's failure: nothing added, the line
    // kept for correcting.
    addPart("attractor curve:9:0.02:0.1:0.5:2");
    QCOMPARE(settings().spec.attractors.size(), std::size_t(1));
    QCOMPARE(line->text(), QString("attractor curve:9:0.02:0.1:0.5:2"));
    line->clear();

    // Space on the current row switches it off: in no field, kept in the list; Space again, back on.
    QListWidget* list = child<QListWidget>("sizeParts");
    list->setFocus();
    list->setCurrentRow(0);
    QTest::keyClick(list, Qt::Key_Space);
    QVERIFY(settings().spec.attractors.empty());
    QCOMPARE(settings().off, std::vector<std::string>{"attractor curve:2:0.02:0.1:0.5:2"});
    QCOMPARE(rows(), QStringList({"off attractor curve:2:0.02:0.1:0.5:2", "on size-disc 1,0,0.2:0.03:0.4"}));
    list->setCurrentRow(0);
    QTest::keyClick(list, Qt::Key_Space);
    QCOMPARE(settings().spec.attractors.size(), std::size_t(1));
    QVERIFY(settings().off.empty());

    // Edit the disc in place: F2 opens the editor, the new text replaces the part.
    const auto edit = [&](int row, const QString& text) {
      list->setCurrentRow(row);
      QTest::keyClick(list, Qt::Key_F2);
      // The editor open now (an earlier one may wait for its deferred deletion, hidden).
      QLineEdit* editor = nullptr;
      for (QLineEdit* e : list->viewport()->findChildren<QLineEdit*>())
        if (e->isVisible()) editor = e;
      QVERIFY(editor);
      editor->selectAll();
      QTest::keyClicks(editor, text);
      QTest::keyClick(editor, Qt::Key_Return);
      QCoreApplication::processEvents();
    };
    const int disc = rows().indexOf("on size-disc 1,0,0.2:0.03:0.4");
    QVERIFY(disc >= 0);
    edit(disc, "size-disc 1,0,0.2:0.05:0.4");
    if (QTest::currentTestFailed()) return;
    QCOMPARE(settings().spec.discs.size(), std::size_t(1));
    QCOMPARE(settings().spec.discs[0].size, 0.05);
    const QStringList before = rows();
    const SizeSettings kept = settings();
    edit(rows().indexOf("on size-disc 1,0,0.2:0.05:0.4"), "size-disc 1,0:0.05:0.4");
    QVERIFY2(
        child<QLabel>("sizeMessage")->text().contains("--size-disc takes X,Y,R:H:W, not \"1,0:0.05:0.4\""),
        qPrintable(child<QLabel>("sizeMessage")->text()));
    QTRY_COMPARE(rows(), before);  // the rows as they were, once the editor has closed
    QVERIFY(settings() == kept);
    edit(rows().indexOf("on size-disc 1,0,0.2:0.05:0.4"), "size-disc 1,0,0.2:0:0.4");
    QVERIFY2(child<QLabel>("sizeMessage")->text().contains("a size must be a positive number, not 0"),
             qPrintable(child<QLabel>("sizeMessage")->text()));
    QTRY_COMPARE(rows(), before);
    QVERIFY(settings() == kept);

    // Remove the selected row.
    list->setCurrentRow(rows().indexOf("on size-disc 1,0,0.2:0.05:0.4"));
    QTest::mouseClick(child<QAbstractButton>("sizeRemove"), Qt::LeftButton);
    QVERIFY(settings().spec.discs.empty());
    QCOMPARE(rows(), QStringList({"on attractor curve:2:0.02:0.1:0.5:2"}));
  }

  void showHColoursTheViewByTheField() {
    openCase3();
    showPanel();
    addPart("attractor curve:2:0.02:0.1:0.5:2");
    QCheckBox* show = child<QCheckBox>("sizeShowField");
    QTest::mouseClick(show, Qt::LeftButton, {}, QPoint(8, show->height() / 2));  // on its box
    const ColourBy& c = window_->displaySettings()->colourBy();
    QCOMPARE(c.kind, ColourBy::Kind::Size);
    QTRY_VERIFY(c.sizeField);
    QVERIFY(window_->displaySettings()->contoursOn());
    MeshView* view = window_->view();
    QTRY_COMPARE(view->colourArrayName(), QString("size"));
    QTRY_VERIFY(view->contourLineCount() > 0);
    // The drawn values are h at the vertices, from the field the parts give.
    const Domain& domain = window_->document()->domain();
    const auto field = buildSizeField(settings().spec, domain);
    const MeshField& drawn = *view->field();
    QCOMPARE(drawn.values.size(), domain.mesh.vertexCount());
    for (VertexId v = 0; v < domain.mesh.vertexCount(); v += 7)
      QCOMPARE(drawn.values[v], field->sizeAt(domain.mesh.point(v)));
    QVERIFY(test::distinctColours(view->grabImage()) > 20);  // a ramp, not one colour
    // A new part: the field drawn again from it.
    const auto first = c.sizeField;
    addPart("size-max 0.3");
    QTRY_VERIFY(window_->displaySettings()->colourBy().sizeField &&
                window_->displaySettings()->colourBy().sizeField != first);
    QTRY_COMPARE(view->field()->max, std::min(0.3, field->largest()));
  }

  // The field is built on a worker: when the command that changes the parts returns, there is none yet
  // (its result reaches the GUI thread only through the event loop) and the panel says it is being built;
  // then it is the field built here from the same parts over the document's domain, node for node, and the
  // view draws it.
  void theFieldIsBuiltOffTheGuiThread() {
    openCase3();
    QVERIFY(window_->runCommandToEnd("colour-by", {"size"}));
    SizeFieldTask* task = window_->sizeFieldTask();
    QVERIFY(!task->isBusy());  // no parts, no field
    const CommandResult none = window_->commands()->runToEnd(window_->commands()->parse("size-statistics"));
    QVERIFY(none.failedNow());
    QVERIFY2(none.message.contains("the size field has no parts"), qPrintable(none.message));
    QVERIFY(window_->runCommandToEnd("attractor", {"curve:2:0.02:0.1:0.5:2"}));
    QVERIFY(task->isBusy());
    QVERIFY(!task->field());
    QVERIFY(!window_->displaySettings()->colourBy().sizeField);
    QCOMPARE(child<QLabel>("sizeFieldNote")->text(), QString("Building the size field…"));
    task->waitForField();
    QVERIFY(task->field());
    const auto expected = buildSizeField(settings().spec, window_->document()->domain());
    QCOMPARE(task->field()->nodeSizes().size(), expected->nodeSizes().size());
    QVERIFY(task->field()->nodeSizes() == expected->nodeSizes());
    QCOMPARE(window_->displaySettings()->colourBy().sizeField,
             std::shared_ptr<const SizeField>(task->field()));
    QVERIFY2(child<QLabel>("sizeFieldNote")->text().startsWith("h from 0.02 to "),
             qPrintable(child<QLabel>("sizeFieldNote")->text()));
    QTRY_COMPARE(window_->view()->colourArrayName(), QString("size"));
    // A newer request wins: two changes in a row, and the field is the second's.
    QVERIFY(window_->runCommandToEnd("size-max", {"0.4"}));
    QVERIFY(window_->runCommandToEnd("size-max", {"0.3"}));
    task->waitForField();
    QCOMPARE(task->field()->largest(), 0.3);
  }

  // Before any triangulation (the input's curves alone), Show h draws h over the domain the curves bound,
  // with contour lines. h = 1.6 + 0.1 x (its slope is below the grading's, so grading keeps it): at points
  // between the contour levels the screenshot has the colour the view's ramp (blue to red over the range
  // the legend shows) gives that h, and outside the far-field circle the background.
  void hIsDrawnOverTheCurvesBeforeMeshing() {
    QVERIFY(
        window_->runCommandToEnd("open", {QString::fromStdString(test::sourcePath("examples/case3.input"))}));
    QVERIFY(!window_->document()->hasMesh());
    QVERIFY(window_->runCommandToEnd("size-expr", {"1.6 + 0.1 * x"}));
    QVERIFY(window_->runCommandToEnd("colour-by", {"size"}));
    QVERIFY(window_->runCommandToEnd("contours", {"10"}));
    QVERIFY(window_->sizeFieldTask()->isBusy());
    MeshView* view = window_->view();
    QTRY_VERIFY(view->field().has_value());
    QVERIFY(!window_->document()->hasMesh());
    QCOMPARE(view->colourArrayName(), QString("size"));
    QVERIFY(view->contourLineCount() > 0);
    // The range is h's over the far-field circle (to within one square of the picture: 0.005 in h).
    double xmin = 1e300, xmax = -1e300;
    for (const Point2& p : window_->document()->input().curves.back().points) {
      xmin = std::min(xmin, p.x);
      xmax = std::max(xmax, p.x);
    }
    const double lo = view->field()->colourMin, hi = view->field()->colourMax;
    QVERIFY2(std::abs(lo - (1.6 + 0.1 * xmin)) < 0.006 && std::abs(hi - (1.6 + 0.1 * xmax)) < 0.006,
             qPrintable(QString("%1 %2 over x from %3 to %4").arg(lo).arg(hi).arg(xmin).arg(xmax)));
    view->fitToView();
    const QImage image = view->grabImage();
    const auto drawnAt = [&](const Point2& p) {
      const QPointF w = view->widgetAt(p) * view->devicePixelRatioF();
      return image.pixelColor(int(std::lround(w.x())), int(std::lround(w.y())));
    };
    vtkNew<vtkLookupTable> ramp;
    ramp->SetNumberOfTableValues(256);
    ramp->SetHueRange(0.667, 0.0);
    ramp->SetRange(lo, hi);
    ramp->Build();
    // The circle spans x from -9.5 to 10.5: contour levels are at h = 0.75, 0.95, ..., 2.55 (x = -8.5, -6.5,
    // ..., 9.5); the samples are at even x, half a unit from the nearest.
    const Point2 samples[] = {{-6, 3}, {-2, -6}, {0, 6}, {4, -4}, {6, 2}};
    std::set<QRgb> seen;
    for (const Point2& p : samples) {
      double rgb[3];
      ramp->GetColor(1.6 + 0.1 * p.x, rgb);
      const QColor drawn = drawnAt(p);
      QVERIFY2(std::abs(drawn.redF() - rgb[0]) < 0.04 && std::abs(drawn.greenF() - rgb[1]) < 0.04 &&
                   std::abs(drawn.blueF() - rgb[2]) < 0.04,
               qPrintable(QString("at (%1, %2): drawn %3, the ramp's %4 %5 %6")
                              .arg(p.x)
                              .arg(p.y)
                              .arg(drawn.name())
                              .arg(rgb[0])
                              .arg(rgb[1])
                              .arg(rgb[2])));
      seen.insert(drawn.rgb());
    }
    QCOMPARE(seen.size(), std::size(samples));
    const QColor outside = drawnAt({-9, 9});  // 13.1 from the circle's centre (0.5, 0)
    QVERIFY2(std::abs(outside.redF() - 0.12) < 0.02 && std::abs(outside.greenF() - 0.14) < 0.02 &&
                 std::abs(outside.blueF() - 0.18) < 0.02,
             qPrintable(outside.name()));
    // Triangulating gives a mesh, which h then colours instead.
    QVERIFY(window_->runCommandToEnd("triangulate", {"maxmin"}));
    QTRY_COMPARE(view->field()->values.size(), window_->document()->domain().mesh.vertexCount());
  }

  void refineToSizeAndItsStatistics() {
    openCase3();
    showPanel();
    addPart("attractor curve:2:0.02:0.1:0.5:2");
    // The size alone, as the Refinement panel's "none" target and no cell limit would have it.
    RefineSettings refine = window_->operationSettings()->refine();
    refine.target = 0;
    refine.maxCells = 0;
    window_->operationSettings()->setRefine(refine);
    QTest::mouseClick(child<QAbstractButton>("sizeRefine"), Qt::LeftButton);
    waitForJob();
    window_->sizeFieldTask()->waitForField();            // the statistics follow the field
    window_->sizeStatisticsTask()->waitForStatistics();  // computed on their own worker
    QVERIFY2(window_->consolePanel()->transcript().contains("Refine to size: "),
             qPrintable(window_->consolePanel()->transcript()));
    const Domain& domain = window_->document()->domain();
    const auto field = buildSizeField(settings().spec, domain);
    const OwnShare own = ownShare(domain.mesh, *field);
    const QString expected = own.text;
    const std::size_t within = own.within;
    const auto* sizePanel = window_->findChild<SizePanel*>();
    QVERIFY(sizePanel);
    QVERIFY2(sizePanel->shareText().startsWith(expected),
             qPrintable(sizePanel->shareText() + " / " + expected));
    QVERIFY(double(within) / double(own.edges) > 0.9);
    const std::vector<std::size_t>& counts = sizePanel->histogram()->counts();
    QCOMPARE(std::accumulate(counts.begin(), counts.end(), std::size_t(0)), own.edges);
    QCOMPARE(counts[2] + counts[3] + counts[4] + counts[5], within);  // the window's four bins
    QVERIFY(window_->consolePanel()->transcript().contains(expected));

    // size-statistics prints the same share and the histogram's counts, for command files.
    const CommandResult printed =
        window_->commands()->runToEnd(window_->commands()->parse("size-statistics"));
    QVERIFY2(printed.output.startsWith(expected), qPrintable(printed.output));
    QVERIFY2(
        printed.output.contains(QString("[0.875, 1.05) %1, ").arg(counts[3])) &&
            printed.output.contains(QString("[1.225, 1.4] %1, (1.4, 2) %2, ").arg(counts[5]).arg(counts[6])),
        qPrintable(printed.output));
    // Every bin's count, after its closing bracket: they add up to the test's edges, the window's four to
    // its count within [0.7, 1.4].
    std::vector<std::size_t> printedCounts;
    auto numbers = QRegularExpression("[\\])] (\\d+)").globalMatch(printed.output.section("length / h: ", 1));
    while (numbers.hasNext()) printedCounts.push_back(numbers.next().captured(1).toULongLong());
    QCOMPARE(printedCounts.size(), std::size(kSizeRatioBins));
    QCOMPARE(std::accumulate(printedCounts.begin(), printedCounts.end(), std::size_t(0)), own.edges);
    QCOMPARE(printedCounts[2] + printedCounts[3] + printedCounts[4] + printedCounts[5], within);
  }

  // The statistics are computed on a worker, not in the change that asks for them: right after an edit the
  // panel says they are being computed, then shows the edited mesh's, which the test counts itself.
  void statisticsArriveOffTheGuiThread() {
    openCase3();
    QVERIFY(window_->runCommandToEnd("attractor", {"curve:2:0.02:0.1:0.5:2"}));
    window_->sizeFieldTask()->waitForField();
    SizeStatisticsTask* statistics = window_->sizeStatisticsTask();
    statistics->waitForStatistics();
    const auto* sizePanel = window_->findChild<SizePanel*>();
    const auto field = buildSizeField(settings().spec, window_->document()->domain());
    const OwnShare before = ownShare(window_->document()->domain().mesh, *field);
    QVERIFY2(sizePanel->shareText().startsWith(before.text), qPrintable(sizePanel->shareText()));
    QVERIFY(statistics->ratios() && statistics->ratios()->ratios.size() == before.edges);

    QVERIFY(window_->editing()->controller()->insertVertex({3.1416, 2.7183}).ok());
    QVERIFY(statistics->isBusy());
    QVERIFY(!statistics->ratios());
    QCOMPARE(sizePanel->shareText(), QString("Computing the statistics…"));
    QVERIFY(!sizePanel->histogram()->isVisible());
    statistics->waitForStatistics();
    const OwnShare after = ownShare(window_->document()->domain().mesh, *field);
    QCOMPARE(after.edges, before.edges + 3);  // a vertex inside a cell: three new edges
    QVERIFY2(sizePanel->shareText().startsWith(after.text),
             qPrintable(sizePanel->shareText() + " / " + after.text));
    QCOMPARE(statistics->ratios()->within, after.within);
  }
};

int main(int argc, char** argv) { return test::runStudioTest<SizePanelTest>(argc, argv); }

#include "SizePanelTest.moc"
