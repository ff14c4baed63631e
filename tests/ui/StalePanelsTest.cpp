// The panels show the document as it is now, after undo, redo and opening another file (issue 17): the
// Properties panel's cell, the Partition panel's summary, the Adapt panel's passes and message, and the
// Display panel's "Colour by" once the parts it names were dropped. Driven on a real window under Xvfb by
// the console, the keyboard (Ctrl+Z, Ctrl+Y) and clicks on the view.
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QUndoStack>
#include <QtTest>

#include "MainWindow.h"
#include "model/Picking.h"
#include "panels/AdaptPanel.h"
#include "panels/ConsolePanel.h"
#include "panels/DisplayPanel.h"
#include "panels/PartitionPanel.h"
#include "panels/PropertiesPanel.h"
#include "render/MeshView.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"
#include "tools/EditToolbar.h"

using namespace harley;
using namespace harley::ui;

class StalePanelsTest : public QObject, test::StudioWindowFixture {
  Q_OBJECT

  // Ctrl+Z and Ctrl+Y to the widget with the focus (the window's shortcuts: KeyboardRules).
  void keys(Qt::Key key) {
    QWidget* target = QApplication::focusWidget();
    QVERIFY(target);
    const int steps = window_->document()->undoStack()->index();
    QTest::keyClick(target, key, Qt::ControlModifier);
    QTRY_VERIFY(!window_->job()->isRunning());
    QCOMPARE(window_->document()->undoStack()->index(), steps + (key == Qt::Key_Z ? -1 : 1));
  }
  void undoByKeys() { keys(Qt::Key_Z); }
  void redoByKeys() { keys(Qt::Key_Y); }
  PropertiesPanel* properties() { return window_->editing()->propertiesPanel(); }
  // What the Properties panel shows for a pick at `at` in the document's mesh now.
  QString expectedCell(const Point2& at) {
    PropertiesPanel fresh;
    fresh.setPick(pick(window_->document()->view(), at));
    return fresh.value("Cell");
  }
  QString partitionMessage() { return window_->partitionPanel()->message(); }
  QString colourByShown() {
    return window_->displayPanel()->findChild<QComboBox*>("colourBy")->currentText();
  }

 private slots:
  void init() { QVERIFY(openWindow(true)); }
  void cleanup() { closeWindow(); }

  // The picked cell's properties follow an edit of the mesh, and go with the pick after undo and another
  // file.
  void thePropertiesFollowTheDocument() {
    type("open " + test::quotedSource("examples/case2.input"));
    type("triangulate maxmin");
    Point2 at = test::largestCellCentroid(window_->document()->domain().mesh);
    {
      // The point picked is the pixel's, a little off the centroid.
      int picks = 0;
      const QMetaObject::Connection c =
          connect(window_->view(), &MeshView::pickedAt, [&](const Point2& p) { at = p, ++picks; });
      QTest::mouseClick(window_->view(), Qt::LeftButton, {}, window_->view()->widgetAt(at).toPoint());
      disconnect(c);
      QCOMPARE(picks, 1);
    }
    QVERIFY(window_->view()->pickedCell());
    const QString before = properties()->value("Cell");
    QVERIFY(!before.isEmpty());
    // An edit right there: the cell under the point is a new one, and the panel says so.
    type(QString("insert-vertex %1 %2").arg(at.x, 0, 'g', 17).arg(at.y + 1e-3, 0, 'g', 17));
    QVERIFY(window_->view()->pickedCell());
    QVERIFY2(properties()->value("Cell") == expectedCell(at),
             qPrintable(properties()->value("Cell") + " | " + expectedCell(at) + " | " + before));
    QVERIFY(properties()->value("Cell") != before);
    // Undoing the edit brings the cell back, in the view and the panel.
    undoByKeys();
    QVERIFY(window_->view()->pickedCell());
    QCOMPARE(properties()->value("Cell"), before);
    // An operation makes a new mesh (as undoing it does): the view drops its pick, and the panel its rows.
    type("smooth 0.5 2");
    QVERIFY(!window_->view()->pickedCell());
    QCOMPARE(properties()->value("Cell"), QString());
    QTest::mouseClick(window_->view(), Qt::LeftButton, {}, window_->view()->widgetAt(at).toPoint());
    QVERIFY(!properties()->value("Cell").isEmpty());
    undoByKeys();
    QVERIFY(!window_->view()->pickedCell());
    QCOMPARE(properties()->value("Cell"), QString());
    // Another file: nothing of the old mesh is left.
    QTest::mouseClick(window_->view(), Qt::LeftButton, {}, window_->view()->widgetAt(at).toPoint());
    QVERIFY(!properties()->value("Cell").isEmpty());
    type("open --discard " + test::quotedSource("examples/case1.input"));
    QCOMPARE(properties()->value("Cell"), QString());
    QCOMPARE(properties()->value("Vertex"), QString());
  }

  // The partition's summary and "Colour by: Part" go with the parts on undo and come back on redo.
  void thePartitionPanelAndTheColouringFollowTheParts() {
    type("open " + test::quotedSource("examples/case1.input"));
    type("triangulate maxmin");
    type("partition 2 coordinate");
    type("colour-by part");
    QVERIFY(partitionMessage().startsWith("4 parts, cut "));
    const QString summary = partitionMessage();
    QCOMPARE(colourByShown(), QString("Part (partition)"));
    QCOMPARE(window_->view()->colourArrayName(), QString("part"));
    undoByKeys();
    QVERIFY(!window_->document()->state().partition);
    QCOMPARE(partitionMessage(), QString());
    QCOMPARE(colourByShown(), QString("Uniform"));
    QCOMPARE(window_->view()->colourArrayName(), QString());
    redoByKeys();
    QVERIFY(window_->document()->state().partition);
    QCOMPARE(partitionMessage(), summary);
    QCOMPARE(colourByShown(), QString("Part (partition)"));
    QCOMPARE(window_->view()->colourArrayName(), QString("part"));
    // Another choice made meanwhile is not undone by the parts' return.
    undoByKeys();
    type("colour-by min-angle");
    redoByKeys();
    QCOMPARE(colourByShown(),
             window_->displayPanel()
                 ->findChild<QComboBox*>("colourBy")
                 ->itemText(window_->displayPanel()
                                ->findChild<QComboBox*>("colourBy")
                                ->findData(int(ColourBy::Kind::Quality) * 100 + int(CellMeasure::MinAngle))));
    QCOMPARE(window_->view()->colourBy().kind, ColourBy::Kind::Quality);
  }

  // The Adapt panel's passes and message are the cycle's while its result is the document's mesh.
  void theAdaptTableFollowsTheCycle() {
    type("open " + test::quotedSource("examples/case4/channel.grid"));
    type("open-solution " + test::quotedSource("examples/case4/channel.soln"));
    type("adapt 6 power 0.2 max-cells 4000");
    AdaptPanel* adapt = window_->adaptPanel();
    const int passes = adapt->passCount();
    const QString message = adapt->message();
    QVERIFY(passes > 0);
    QVERIFY(message.startsWith("Cycle 1: "));
    undoByKeys();
    QCOMPARE(window_->document()->state().solution->cycle, 0);
    QCOMPARE(adapt->passCount(), 0);
    QCOMPARE(adapt->message(), QString());
    redoByKeys();
    QCOMPARE(window_->document()->state().solution->cycle, 1);
    QCOMPARE(adapt->passCount(), passes);
    QCOMPARE(adapt->message(), message);
    type("open --discard " + test::quotedSource("examples/case1.input"));
    QCOMPARE(adapt->passCount(), 0);
    QCOMPARE(adapt->message(), QString());
  }
};

int main(int argc, char** argv) { return harley::test::runStudioTest<StalePanelsTest>(argc, argv); }
#include "StalePanelsTest.moc"
