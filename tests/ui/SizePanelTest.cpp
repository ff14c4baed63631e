// The Size field panel (issue 19) driven with real events: a part typed and added (run as its command), a
// row switched off with the keyboard and on again, a row edited in place (a bad edit refused with the
// reason, the rows and settings as they were), a row removed; Show h colouring the view by the size field
// (the drawn field's values are h at the vertices, checked against the field built here) with contour
// lines; and Refine to size, after which the panel's share of edges in [0.7, 1.4] of h and its histogram
// agree with the test's own count over the mesh's edges.
#include <QAbstractButton>
#include <QCheckBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "MainWindow.h"
#include "model/DisplaySettings.h"
#include "model/EngineJob.h"
#include "model/OperationSettings.h"
#include "panels/ConsolePanel.h"
#include "panels/HistogramWidget.h"
#include "panels/SizePanel.h"
#include "render/MeshView.h"
#include "size/BuildSizeField.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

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
    QVERIFY(c.sizeField);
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
    QVERIFY(window_->displaySettings()->colourBy().sizeField != first);
    QTRY_COMPARE(view->field()->max, std::min(0.3, field->largest()));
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
    QVERIFY2(window_->consolePanel()->transcript().contains("Refine to size: "),
             qPrintable(window_->consolePanel()->transcript()));
    // The test's own count: the cells' edges as vertex pairs, length over h at the midpoint.
    const Domain& domain = window_->document()->domain();
    const Mesh& mesh = domain.mesh;
    const auto field = buildSizeField(settings().spec, domain);
    std::map<std::pair<VertexId, VertexId>, bool> edges;
    for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
      if (!mesh.isCell(t)) continue;
      for (int i = 0; i < 3; ++i) {
        const VertexId a = mesh.triangle(t).v[i], b = mesh.triangle(t).v[(i + 1) % 3];
        edges[{std::min(a, b), std::max(a, b)}] = true;
      }
    }
    std::size_t within = 0;
    for (const auto& [e, unused] : edges) {
      const Point2 a = mesh.point(e.first), b = mesh.point(e.second);
      const double r = std::hypot(b.x - a.x, b.y - a.y) / field->sizeAt({(a.x + b.x) / 2, (a.y + b.y) / 2});
      within += r >= 0.7 && r <= 1.4;
    }
    const QString expected = QString("%1% of the %2 edges within [0.7, 1.4] of h")
                                 .arg(100.0 * double(within) / double(edges.size()), 0, 'f', 1)
                                 .arg(edges.size());
    const auto* sizePanel = window_->findChild<SizePanel*>();
    QVERIFY(sizePanel);
    QVERIFY2(sizePanel->shareText().startsWith(expected),
             qPrintable(sizePanel->shareText() + " / " + expected));
    QVERIFY(double(within) / double(edges.size()) > 0.9);
    const std::vector<std::size_t>& counts = sizePanel->histogram()->counts();
    QCOMPARE(std::accumulate(counts.begin(), counts.end(), std::size_t(0)), edges.size());
    QCOMPARE(counts[2] + counts[3] + counts[4] + counts[5], within);  // the window's four bins
    QVERIFY(window_->consolePanel()->transcript().contains(expected));
  }
};

int main(int argc, char** argv) { return test::runStudioTest<SizePanelTest>(argc, argv); }

#include "SizePanelTest.moc"
