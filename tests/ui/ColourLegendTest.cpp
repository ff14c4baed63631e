// The view's colour legend on a real window under Xvfb (issue 17): the parts of a partition get a
// categorical key (a swatch of each part's own colour beside its number) instead of a continuous -0.5..N
// bar; a fit leaves the legend's width free, so it never covers the mesh; and a long title and long numbers
// are drawn whole inside the view (nothing but background in the view's outermost columns and rows), in
// the window and in a batch screenshot alike.
#include <QLineEdit>
#include <QtTest>
#include <cmath>

#include "MainWindow.h"
#include "model/OperationSettings.h"
#include "model/PartitionState.h"
#include "panels/ConsolePanel.h"
#include "render/ColourLegend.h"
#include "render/MeshView.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

bool near(const QColor& c, const std::array<double, 3>& rgb, int tolerance = 3) {
  return std::abs(c.red() - rgb[0] * 255) <= tolerance && std::abs(c.green() - rgb[1] * 255) <= tolerance &&
         std::abs(c.blue() - rgb[2] * 255) <= tolerance;
}

// The view's background (VtkRenderWidget).
const std::array<double, 3> kBackground = {0.12, 0.14, 0.18};

// Pixels other than the background in the image's outermost `band` columns and rows.
int pixelsOnTheEdges(const QImage& image, int band = 2) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const bool edge = x < band || y < band || x >= image.width() - band || y >= image.height() - band;
      if (edge && !near(image.pixelColor(x, y), kBackground, 2)) ++n;
    }
  return n;
}

}  // namespace

class ColourLegendTest : public QObject, test::StudioWindowFixture {
  Q_OBJECT

  MeshView* view() { return window_->view(); }
  // The legend's box in the grabbed image's pixels (x0, y0 top, x1, y1 bottom).
  QRectF legendInImage() {
    const std::array<double, 4>& b = view()->legend().box();
    const double h = view()->height() * view()->devicePixelRatioF();
    return QRectF(QPointF(b[0], h - b[3]), QPointF(b[2], h - b[1]));
  }
  // The mesh's cells' extent in the grabbed image's pixels.
  QRectF meshInImage() {
    const Mesh& m = window_->document()->domain().mesh;
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
      if (!m.isCell(t)) continue;
      for (const VertexId v : m.triangle(t).v) {
        const QPointF p = view()->widgetAt(m.point(v)) * view()->devicePixelRatioF();
        x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()),
        y1 = std::max(y1, p.y());
      }
    }
    return QRectF(QPointF(x0, y0), QPointF(x1, y1));
  }

 private slots:
  void init() { QVERIFY(openWindow()); }
  void cleanup() { closeWindow(); }

  // A swatch per part, in the part's colour, numbered as the Partition panel numbers the parts.
  void thePartsGetACategoricalLegend() {
    type("open " + test::quotedSource("examples/case1.input"));
    type("triangulate maxmin");
    type("partition 2 spectral");
    type("colour-by part");
    type("fit");
    const auto parts = window_->document()->state().partition;
    QVERIFY(parts);
    const ColourLegend& legend = view()->legend();
    QVERIFY(legend.visible());
    QVERIFY(legend.categorical());
    QCOMPARE(legend.shownEntries(), std::size_t(4));
    const std::vector<std::array<double, 3>> palette = categoricalPalette(parts->paletteSize);
    const QImage image = view()->grabImage();
    const QRectF box = legendInImage();
    for (std::uint32_t p = 0; p < 4; ++p) {
      QCOMPARE(legend.entries()[p].label, QString::number(p));
      const std::array<double, 3> colour = palette[parts->colourOfPart[p]];
      QCOMPARE(legend.entries()[p].colour, colour);
      // The swatch is drawn: the part's colour inside the legend's box.
      int drawn = 0;
      for (int y = int(box.top()); y < int(box.bottom()); ++y)
        for (int x = int(box.left()); x < int(box.right()); ++x)
          drawn += near(image.pixelColor(x, y), colour);
      QVERIFY2(drawn >= 40, qPrintable(QString("part %1's swatch: %2 pixels").arg(p).arg(drawn)));
    }
    // No continuous range is written for labels.
    QCOMPARE(view()->colourBarTitle(), QString("Part"));
    QVERIFY(legend.rampLabels().empty());

    // More parts than rows: the list ends with how many there are.
    type("partition 6 coordinate");
    type("colour-by part");
    QCOMPARE(legend.entries().size(), std::size_t(64));
    QVERIFY(legend.shownEntries() < std::size_t(64));
    QVERIFY(legend.shownEntries() > 0);
  }

  // After a fit the legend covers no cell: the mesh ends left of it, and a flow field's ramp is drawn.
  void aFitLeavesTheLegendFree() {
    type("open " + test::quotedSource("examples/case4/channel.grid"));
    type("open-solution " + test::quotedSource("examples/case4/channel.soln"));
    type("colour-by density");
    type("fit");
    QVERIFY(view()->legend().visible());
    QVERIFY(!view()->legend().categorical());
    QCOMPARE(view()->legend().rampLabels().size(), std::size_t(5));
    view()->grabImage();  // a frame at the window's size lays the legend out
    const QRectF legend = legendInImage(), mesh = meshInImage();
    QVERIFY2(
        mesh.right() < legend.left(),
        qPrintable(QString("mesh ends at x %1, legend starts at %2").arg(mesh.right()).arg(legend.left())));
    // The fit still uses the room there is: the mesh spans most of what the legend leaves.
    QVERIFY2(mesh.width() > 0.8 * legend.left(), qPrintable(QString("mesh %1..%2, legend at %3, image %4")
                                                                .arg(mesh.left())
                                                                .arg(mesh.right())
                                                                .arg(legend.left())
                                                                .arg(view()->width())));
  }

  // The longest measure title and numbers with exponents stay inside a narrow view and a screenshot.
  void longTitlesAndNumbersAreNotCut() {
    type("open " + test::quotedSource("examples/case4/channel.grid"));
    type("open-solution " + test::quotedSource("examples/case4/channel.soln"));
    AdaptSettings adapt = window_->operationSettings()->adapt();
    adapt.measure = 10;  // "Stag Enthalpy Divided Difference", values about 1e-3
    window_->operationSettings()->setAdapt(adapt);
    type("colour-by measure");
    type("fit");
    QVERIFY(view()->colourBarTitle().startsWith("Stag Enthalpy Divided Difference"));
    const QImage image = view()->grabImage();
    image.save(QCoreApplication::applicationDirPath() + "/ColourLegendTest-measure.png");
    QCOMPARE(pixelsOnTheEdges(image), 0);
    const QRectF legend = legendInImage();
    QVERIFY(legend.left() >= 0 && legend.right() <= image.width() && legend.top() >= 0 &&
            legend.bottom() <= image.height());
    QVERIFY(meshInImage().right() < legend.left());

    // A batch screenshot of the same view.
    const std::string dir = test::scratchDirectory("longTitlesAndNumbersAreNotCut");
    const QString shot = QString::fromStdString(dir + "/shot.png");
    type("screenshot \"" + shot + "\"");
    const QImage saved(shot);
    QVERIFY(!saved.isNull());
    QCOMPARE(pixelsOnTheEdges(saved), 0);
  }
};

int main(int argc, char** argv) { return harley::test::runStudioTest<ColourLegendTest>(argc, argv); }
#include "ColourLegendTest.moc"
