// Inspecting a partition on a real window under Xvfb (issue 17): a click on a cell shows its part in the
// Properties panel, the part the document's partition gives its triangle slot; without a partition (after
// undo) there is no Part row. The Partition panel offers harley's --coordinate-axis, --cm-split and
// --metis-scheme, and the parts they give are the engine's with those options; a click on a part's row or
// on one of its cells highlights the part (the others dimmed under a veil).
#include <QComboBox>
#include <QDockWidget>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QtTest>

#include "MainWindow.h"
#include "model/OperationSettings.h"
#include "model/PartitionState.h"
#include "panels/ConsolePanel.h"
#include "panels/PartitionPanel.h"
#include "panels/PropertiesPanel.h"
#include "render/MeshView.h"
#include "render/PartitionOverlay.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"
#include "tools/EditToolbar.h"

using namespace harley;
using namespace harley::ui;

class PartitionInspectionTest : public QObject, test::StudioWindowFixture {
  Q_OBJECT

  // A click on the centroid of the cell in `slot`.
  void clickCell(TriangleId slot) {
    QTest::mouseClick(window_->view(), Qt::LeftButton, {},
                      window_->view()->widgetAt(centroid(slot)).toPoint());
  }
  Point2 centroid(TriangleId slot) {
    const Mesh& m = window_->document()->domain().mesh;
    const Triangle& T = m.triangle(slot);
    Point2 c{0, 0};
    for (VertexId v : T.v) c.x += m.point(v).x / 3, c.y += m.point(v).y / 3;
    return c;
  }
  // The largest cell of part `part`: big enough to hit at its centroid.
  TriangleId largestCellOf(std::uint32_t part) {
    const Mesh& m = window_->document()->domain().mesh;
    const auto& parts = window_->document()->state().partition;
    TriangleId best = kNoId;
    double area = 0;
    for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
      if (!m.isCell(t) || parts->partOfSlot[t] != part) continue;
      const Triangle& T = m.triangle(t);
      const Point2 &a = m.point(T.v[0]), &b = m.point(T.v[1]), &c = m.point(T.v[2]);
      const double A = 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
      if (A > area) area = A, best = t;
    }
    return best;
  }
  template <class T>
  T* panelWidget(const char* name) {
    T* w = window_->partitionPanel()->findChild<T*>(name);
    if (!w) qFatal("no widget %s in the Partition panel", name);
    return w;
  }
  // Moves a combo box to the item with `data` by the keyboard, as a user would.
  void chooseByKeys(QComboBox* box, int data) {
    const int target = box->findData(data);
    QVERIFY(target >= 0);
    box->setFocus();
    while (box->currentIndex() != target) {
      const int before = box->currentIndex();
      QTest::keyClick(box, box->currentIndex() < target ? Qt::Key_Down : Qt::Key_Up);
      QVERIFY(box->currentIndex() != before);
    }
  }
  // The view's colour at a world point, as drawn.
  QColor drawnAt(const Point2& p) {
    const QImage image = window_->view()->grabImage();
    const QPointF w = window_->view()->widgetAt(p) * window_->view()->devicePixelRatioF();
    return image.pixelColor(int(std::lround(w.x())), int(std::lround(w.y())));
  }
  static bool near(const QColor& c, double r, double g, double b) {
    return std::abs(c.red() - r * 255) <= 3 && std::abs(c.green() - g * 255) <= 3 &&
           std::abs(c.blue() - b * 255) <= 3;
  }

 private slots:
  void init() { QVERIFY(openWindow()); }
  void cleanup() { closeWindow(); }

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

  // Each method's own choice, set in the panel by keys, is the settings' and the request's, and the parts
  // are the engine's for those options (and not the default's, so the choice was not ignored).
  void thePanelTakesEachMethodsOwnChoice() {
    type("open \"" + QString::fromStdString(test::sourcePath("examples/case2.input")) + "\"");
    type("triangulate maxmin");
    type("refine min-angle 25 max-cells 2000");
    window_->findChild<QDockWidget*>("partitionDock")->raise();
    auto* method = panelWidget<QComboBox>("partitionType");
    auto* axis = panelWidget<QComboBox>("coordinateAxis");
    auto* split = panelWidget<QComboBox>("cmSplit");
    auto* scheme = panelWidget<QComboBox>("metisScheme");
    auto* solver = panelWidget<QComboBox>("spectralSolver");
    struct Case {
      PartitionMethod method;
      QComboBox* box;
      int choice;
      void (*apply)(PartitionOptions&);
    };
    const Case cases[] = {
        {PartitionMethod::CoordinateBisection, axis, int(CoordinateAxis::LongerExtent),
         [](PartitionOptions& o) { o.axis = CoordinateAxis::LongerExtent; }},
        {PartitionMethod::CuthillMcKee, split, int(CuthillMcKeeSplit::LevelSet),
         [](PartitionOptions& o) { o.cuthillMcKeeSplit = CuthillMcKeeSplit::LevelSet; }},
        {PartitionMethod::Metis, scheme, int(MetisScheme::KWay),
         [](PartitionOptions& o) { o.metisScheme = MetisScheme::KWay; }},
        {PartitionMethod::Spectral, solver, int(SpectralSolver::Exact),
         [](PartitionOptions& o) { o.spectralSolver = SpectralSolver::Exact; }},
    };
    // 16 parts: enough levels for each choice to tell.
    auto* dimension = panelWidget<QSpinBox>("partitionDimension");
    dimension->setFocus();
    dimension->selectAll();
    QTest::keyClicks(dimension, "4");
    QCOMPARE(window_->operationSettings()->partition().dimension, 4);
    for (const Case& c : cases) {
      chooseByKeys(method, int(c.method));
      // Only the method's own choice is offered with it.
      for (QComboBox* box : {axis, split, scheme, solver}) QCOMPARE(box->isEnabled(), box == c.box);
      chooseByKeys(c.box, c.choice);
      QTest::mouseClick(panelWidget<QPushButton>("partitionRun"), Qt::LeftButton);
      QTRY_VERIFY(!window_->job()->isRunning());
      const auto parts = window_->document()->state().partition;
      QVERIFY(parts);
      const PartitionRequest asked = window_->operationSettings()->partition().request();
      QCOMPARE(parts->request, asked);
      PartitionOptions options;
      options.dimension = asked.dimension;
      options.method = c.method;
      options.balance = asked.balance;
      const PartitionResult byDefault = partitionGrid(parts->grid, options);
      c.apply(options);
      const PartitionResult chosen = partitionGrid(parts->grid, options);
      QVERIFY(parts->result.part == chosen.part);
      QVERIFY2(chosen.part != byDefault.part,
               qPrintable(QString("%1: the choice changes nothing on this mesh").arg(c.box->objectName())));
    }
    // The choices are the settings a session keeps.
    const PartitionSettings kept = partitionSettingsFrom(toJson(window_->operationSettings()->partition()));
    QCOMPARE(kept.axis, CoordinateAxis::LongerExtent);
    QCOMPARE(kept.cuthillMcKeeSplit, CuthillMcKeeSplit::LevelSet);
    QCOMPARE(kept.metisScheme, MetisScheme::KWay);
    QCOMPARE(kept.spectralSolver, SpectralSolver::Exact);
  }

  // A click on a part's row, or on a cell of it in the view, highlights it: its cells keep their colour,
  // the other parts' are dimmed under the white veil.
  void aClickHighlightsAPart() {
    type("open \"" + QString::fromStdString(test::sourcePath("examples/case1.input")) + "\"");
    type("triangulate maxmin");
    type("partition 2 coordinate");
    type("colour-by part");
    window_->findChild<QDockWidget*>("partitionDock")->raise();
    const auto parts = window_->document()->state().partition;
    QVERIFY(parts);
    const std::vector<std::array<double, 3>> palette = categoricalPalette(parts->paletteSize);
    auto* table = panelWidget<QTableWidget>("partitionTable");
    PartitionOverlay* overlay = window_->partitionOverlay();
    const auto colourOf = [&](std::uint32_t p) { return palette[parts->colourOfPart[p]]; };
    const auto veiled = [&](double c) {
      return PartitionOverlay::kVeilOpacity + (1 - PartitionOverlay::kVeilOpacity) * c;
    };
    const auto expectHighlighted = [&](std::uint32_t part) {
      QCOMPARE(overlay->highlightedPart(), int(part));
      QCOMPARE(window_->partitionPanel()->selectedPart(), int(part));
      long long others = 0;
      for (std::uint32_t k : parts->result.part) others += k != part;
      QCOMPARE(overlay->veiledCellCount(), others);
      for (std::uint32_t p = 0; p < 4; ++p) {
        const auto rgb = colourOf(p);
        const QColor drawn = drawnAt(centroid(largestCellOf(p)));
        if (p == part)
          QVERIFY2(near(drawn, rgb[0], rgb[1], rgb[2]),
                   qPrintable(QString("part %1 drawn %2").arg(p).arg(drawn.name())));
        else
          QVERIFY2(near(drawn, veiled(rgb[0]), veiled(rgb[1]), veiled(rgb[2])),
                   qPrintable(QString("part %1 drawn %2").arg(p).arg(drawn.name())));
      }
    };
    // Nothing is highlighted at first: every part in its own colour.
    QCOMPARE(overlay->highlightedPart(), -1);
    for (std::uint32_t p = 0; p < 4; ++p) {
      const auto rgb = colourOf(p);
      QVERIFY(near(drawnAt(centroid(largestCellOf(p))), rgb[0], rgb[1], rgb[2]));
    }
    // A click on row 2.
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {},
                      table->visualItemRect(table->item(2, 1)).center());
    expectHighlighted(2);
    // A click on a cell of part 1 in the view.
    clickCell(largestCellOf(1));
    expectHighlighted(1);
    // Undo drops the parts and the highlight with them.
    type("undo");
    QCOMPARE(overlay->highlightedPart(), -1);
    QCOMPARE(overlay->veiledCellCount(), 0);
  }
};

int main(int argc, char** argv) { return harley::test::runStudioTest<PartitionInspectionTest>(argc, argv); }
#include "PartitionInspectionTest.moc"
