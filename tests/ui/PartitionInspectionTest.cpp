// Inspecting a partition on a real window under Xvfb (issue 17): a click on a cell shows its part in the
// Properties panel, the part the document's partition gives its triangle slot; without a partition (after
// undo) there is no Part row.
#include <QLineEdit>
#include <QtTest>

#include "MainWindow.h"
#include "model/PartitionState.h"
#include "panels/ConsolePanel.h"
#include "panels/PropertiesPanel.h"
#include "render/MeshView.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"
#include "tools/EditToolbar.h"

using namespace harley;
using namespace harley::ui;

class PartitionInspectionTest : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window_;

  void type(const QString& line) {
    QLineEdit* input = window_->consolePanel()->input();
    input->setFocus();
    QTest::keyClicks(input, line);
    QTest::keyClick(input, Qt::Key_Return);
    QTRY_VERIFY(!window_->job()->isRunning());
  }
  // A click on the centroid of the cell in `slot`.
  void clickCell(TriangleId slot) {
    const Mesh& m = window_->document()->domain().mesh;
    const Triangle& T = m.triangle(slot);
    Point2 c{0, 0};
    for (VertexId v : T.v) c.x += m.point(v).x / 3, c.y += m.point(v).y / 3;
    QTest::mouseClick(window_->view(), Qt::LeftButton, {}, window_->view()->widgetAt(c).toPoint());
  }

 private slots:
  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->setBatchMode(true);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() { window_.reset(); }

  void propertiesShowThePickedCellsPart() {
    type("open \"" + QString::fromStdString(test::sourcePath("examples/case1.input")) + "\"");
    type("triangulate maxmin");
    type("partition 2 spectral");
    const auto parts = window_->document()->state().partition;
    QVERIFY(parts);
    PropertiesPanel* properties = window_->editing()->propertiesPanel();
    // The largest cell of each part: big enough to hit at its centroid.
    const Mesh& m = window_->document()->domain().mesh;
    for (std::uint32_t part = 0; part < 4; ++part) {
      TriangleId best = kNoId;
      double area = 0;
      for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
        if (!m.isCell(t) || parts->partOfSlot[t] != part) continue;
        const Triangle& T = m.triangle(t);
        const Point2 &a = m.point(T.v[0]), &b = m.point(T.v[1]), &c = m.point(T.v[2]);
        const double A = 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
        if (A > area) area = A, best = t;
      }
      QVERIFY(best != kNoId);
      clickCell(best);
      QCOMPARE(window_->view()->pickedCell(), std::optional<TriangleId>(best));
      QCOMPARE(properties->value("Part"), QString("%1 of 4").arg(part));
    }
    type("undo");
    QVERIFY(!window_->document()->state().partition);
    clickCell(window_->view()->pickedCell().value_or(0));
    QVERIFY(!properties->value("Cell").isEmpty());
    QCOMPARE(properties->value("Part"), QString());
  }
};

int main(int argc, char** argv) { return harley::test::runStudioTest<PartitionInspectionTest>(argc, argv); }
#include "PartitionInspectionTest.moc"
