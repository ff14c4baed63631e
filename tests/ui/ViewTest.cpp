// The mesh view's display options on a real window under Xvfb, driven through the Display and Quality
// panels' widgets, the View menu and mouse events: each toggle changes what is drawn (the view's actors
// and the grabbed picture), automatic edges follow the zoom, the quality threshold keeps exactly the cells
// below the value (counted here from the cells' own angles), batch --colour-by sets the control, a mesh
// 1e-13 wide renders visibly, and the selected curve and the picked cell are highlighted. Grabbed pictures
// are saved next to the executable (ViewTest-*.png).
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QStatusBar>
#include <QTreeWidget>
#include <QWheelEvent>
#include <QtTest>
#include <cmath>
#include <random>
#include <sstream>

#include "BatchRun.h"
#include "MainWindow.h"
#include "model/EngineJob.h"
#include "panels/DisplayPanel.h"
#include "panels/HistogramWidget.h"
#include "panels/QualityPanel.h"
#include "render/MeshView.h"
#include "render/ScaleBar.h"
#include "render/VtkRenderWidget.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

// Pixels within `tolerance` of a colour (0..1 components).
long long pixelsNear(const QImage& image, const double rgb[3], int tolerance) {
  long long n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - int(std::lround(rgb[0] * 255))) <= tolerance &&
          std::abs(c.green() - int(std::lround(rgb[1] * 255))) <= tolerance &&
          std::abs(c.blue() - int(std::lround(rgb[2] * 255))) <= tolerance)
        ++n;
    }
  return n;
}

void save(const QImage& image, const QString& name) {
  image.save(QCoreApplication::applicationDirPath() + "/ViewTest-" + name + ".png");
}

// A point cloud of n points in the unit square, as a point file.
std::string cloudFile(const std::string& dir, const std::string& name, int n, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::ostringstream text;
  text.precision(17);
  text << "0\n" << n << "\n";
  for (int k = 0; k < n; ++k) text << u(random) << " " << u(random) << "\n";
  const std::string path = dir + "/" + name;
  test::writeFile(path, text.str());
  return path;
}

// A square of side `side` with an n x n lattice of interior points, slightly jittered.
std::string squareFile(const std::string& dir, const std::string& name, double side, int n) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  std::ostringstream text;
  text.precision(17);
  text << "1\n4\n0 0\n" << side << " 0\n" << side << " " << side << "\n0 " << side << "\n" << n * n << "\n";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      text << side * (i + 0.5 + jitter(random)) / n << " " << side * (j + 0.5 + jitter(random)) / n << "\n";
  const std::string path = dir + "/" + name;
  test::writeFile(path, text.str());
  return path;
}

// The smallest angle of a triangle in degrees, by the law of cosines (not the engine's formula).
double smallestAngle(const Point2& a, const Point2& b, const Point2& c) {
  const double ab = std::hypot(b.x - a.x, b.y - a.y), bc = std::hypot(c.x - b.x, c.y - b.y),
               ca = std::hypot(a.x - c.x, a.y - c.y);
  const auto angle = [](double opposite, double s1, double s2) {
    return std::acos(std::clamp((s1 * s1 + s2 * s2 - opposite * opposite) / (2 * s1 * s2), -1.0, 1.0)) *
           180.0 / M_PI;
  };
  return std::min({angle(bc, ab, ca), angle(ca, ab, bc), angle(ab, bc, ca)});
}

QAction* menuAction(QMainWindow& window, const char* name) {
  return window.menuBar()->findChild<QAction*>(name);
}

}  // namespace

class ViewTest : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window_;
  std::string dir_;

  MeshView* view() { return window_->view(); }
  DisplayPanel* display() { return window_->displayPanel(); }
  template <class W>
  W* widget(QWidget* parent, const char* name) {
    W* w = parent->findChild<W*>(name);
    if (!w) qFatal("no widget %s", name);
    return w;
  }
  void open(const std::string& path) { QCOMPARE(window_->openFile(QString::fromStdString(path)), QString()); }
  void triangulate() {
    QVERIFY(window_->startTriangulation(SwapCriterion::MaxMin));
    window_->job()->waitForOutcome();
    QVERIFY(window_->document()->hasMesh());
    QTest::qWait(50);
  }
  void click(QWidget* w) {
    QVERIFY(w->isVisible());
    QTest::mouseClick(w, Qt::LeftButton, {}, QPoint(8, w->height() / 2));
  }
  QImage grab(const QString& name) {
    const QImage image = view()->grabImage();
    save(image, name);
    return image;
  }

 private slots:
  void init() {
    dir_ = test::scratchDirectory("view_test");
    window_ = std::make_unique<MainWindow>();
    window_->setBatchMode(true);
    window_->resize(1200, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() { window_.reset(); }

  void edgeToggleChangesThePicture() {
    open(squareFile(dir_, "square.input", 1.0, 4));
    triangulate();
    QVERIFY(view()->edgesDrawn());  // few cells, far apart: automatic edges are on
    const double edge[3] = {0.10, 0.12, 0.22};
    const QImage with = grab("edges-on");
    QVERIFY(pixelsNear(with, edge, 3) > 100);
    QAction* showEdges = menuAction(*window_, "showEdges");
    QVERIFY(showEdges && showEdges->isChecked());
    showEdges->trigger();  // the View menu's toggle
    QVERIFY(!view()->edgesDrawn());
    QCOMPARE(widget<QComboBox>(display(), "edges")->currentText(), QString("Hidden"));
    const QImage without = grab("edges-off");
    QCOMPARE(pixelsNear(without, edge, 3), 0LL);
    // More mesh colour without the edges over it.
    QVERIFY(pixelsNear(without, MeshView::kMeshColour, 3) > pixelsNear(with, MeshView::kMeshColour, 3));
  }

  void automaticEdgesFollowTheZoom() {
    open(cloudFile(dir_, "cloud.input", 60000, 3));
    triangulate();
    view()->fitToView();
    QTest::qWait(50);
    // About 120000 cells in a unit square: edges 0.0044 apart, under 2 pixels at fit zoom.
    QVERIFY(!view()->edgesDrawn());
    QVERIFY(view()->displayNote().contains("Edges hidden"));
    QVERIFY(widget<QLabel>(display(), "displayNote")->text().contains("Edges hidden"));
    const QPointF centre(view()->width() / 2.0, view()->height() / 2.0);
    for (int k = 0; k < 14; ++k) {
      QWheelEvent wheel(centre, view()->mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton,
                        Qt::NoModifier, Qt::NoScrollPhase, false);
      QApplication::sendEvent(view(), &wheel);
    }
    QVERIFY(view()->edgesDrawn());  // 1.15^14 = 7 times closer: edges over 10 pixels apart
    QVERIFY(!view()->displayNote().contains("Edges hidden"));
  }

  void vertexCurveNumberAndScaleToggles() {
    open(squareFile(dir_, "square.input", 1.0, 2));
    triangulate();
    QVERIFY(!view()->verticesDrawn());
    QVERIFY(view()->curvesDrawn());
    QCOMPARE(view()->cellNumberCount(), 0);
    QVERIFY(view()->scaleBarDrawn());

    const QImage before = grab("toggles-before");
    click(widget<QCheckBox>(display(), "vertices"));
    QVERIFY(view()->verticesDrawn());
    QVERIFY(grab("toggles-vertices") != before);

    const double orange[3] = {1.0, 0.55, 0.1};
    QVERIFY(pixelsNear(grab("toggles-curves-on"), orange, 3) > 100);
    click(widget<QCheckBox>(display(), "curves"));
    QVERIFY(!view()->curvesDrawn());
    QCOMPARE(pixelsNear(grab("toggles-curves-off"), orange, 3), 0LL);

    click(widget<QCheckBox>(display(), "cellNumbers"));
    QCOMPARE(view()->cellNumberCount(), int(window_->document()->domain().mesh.cellCount()));

    // The scale bar: a round length about 100 pixels long.
    const ScaleBar& bar = view()->scaleBar();
    const double mantissa = bar.length() / std::pow(10.0, std::floor(std::log10(bar.length())));
    QVERIFY(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9);
    const double dpr = view()->devicePixelRatioF();
    QVERIFY(bar.pixels() > 35 * dpr && bar.pixels() <= 100 * dpr + 1e-6);
    const double modelPerPixel = 2 * view()->modelWindow().halfHeight / (view()->height() * dpr);
    QVERIFY(std::abs(bar.pixels() * modelPerPixel - bar.length()) < 1e-6 * bar.length());
    click(widget<QCheckBox>(display(), "scaleBar"));
    QVERIFY(!view()->scaleBarDrawn());
  }

  void cellNumbersOnlyWhenFewAreInView() {
    open(cloudFile(dir_, "cloud.input", 3000, 5));
    triangulate();
    view()->fitToView();
    menuAction(*window_, "showCellNumbers")->trigger();
    QVERIFY(widget<QCheckBox>(display(), "cellNumbers")->isChecked());
    QCOMPARE(view()->cellNumberCount(), 0);
    QVERIFY(view()->displayNote().contains("Cell numbers"));
  }

  void thresholdKeepsExactlyTheCellsBelow() {
    open(cloudFile(dir_, "cloud.input", 400, 11));
    triangulate();
    const Mesh& mesh = window_->document()->domain().mesh;
    long long below = 0;
    for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
      if (!mesh.isCell(t)) continue;
      const Triangle& T = mesh.triangle(t);
      if (smallestAngle(mesh.point(T.v[0]), mesh.point(T.v[1]), mesh.point(T.v[2])) < 25.0) ++below;
    }
    QVERIFY(below > 0 && below < (long long)mesh.cellCount());
    QualityPanel* quality = window_->qualityPanel();
    QLineEdit* value = widget<QLineEdit>(quality, "thresholdValue");
    value->selectAll();
    QTest::keyClicks(value, "25");
    QTest::keyClick(value, Qt::Key_Return);
    QCOMPARE(view()->shownCellCount(), (long long)mesh.cellCount());  // not on yet
    click(widget<QCheckBox>(quality, "threshold"));
    QCOMPARE(view()->shownCellCount(), below);
    const QImage image = grab("threshold");
    QVERIFY(pixelsNear(image, MeshView::kMeshColour, 3) > 0);
    click(widget<QCheckBox>(quality, "threshold"));
    QCOMPARE(view()->shownCellCount(), (long long)mesh.cellCount());
  }

  void histogramFollowsTheMeasure() {
    open(cloudFile(dir_, "cloud.input", 400, 11));
    triangulate();
    const std::size_t cells = window_->document()->domain().mesh.cellCount();
    const HistogramWidget* h = window_->qualityPanel()->histogram();
    const auto total = [h] {
      std::size_t n = 0;
      for (std::size_t c : h->counts()) n += c;
      return n;
    };
    QCOMPARE(total(), cells);
    const std::vector<std::size_t> minAngles = h->counts();
    QComboBox* measure = widget<QComboBox>(window_->qualityPanel(), "histogramMeasure");
    measure->setFocus();
    QTest::keyClick(measure, Qt::Key_Down);  // to "Max angle"
    QCOMPARE(window_->qualityPanel()->measure(), CellMeasure::MaxAngle);
    QCOMPARE(total(), cells);
    QVERIFY(h->counts() != minAngles);
    QVERIFY(window_->qualityPanel()->findChild<HistogramWidget*>());
    // The minimum-angle bins (6 degrees wide from 0) hold the cells counted here from their own angles.
    const Mesh& mesh = window_->document()->domain().mesh;
    std::vector<std::size_t> expected(10, 0);
    for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
      if (!mesh.isCell(t)) continue;
      const Triangle& T = mesh.triangle(t);
      const double a = smallestAngle(mesh.point(T.v[0]), mesh.point(T.v[1]), mesh.point(T.v[2]));
      ++expected[std::min<std::size_t>(9, std::size_t(a / 6.0))];
    }
    QCOMPARE(minAngles, expected);
  }

  void batchColourBySetsTheControl() {
    const std::string path = squareFile(dir_, "square.input", 1.0, 3);
    BatchRequest request;
    QCOMPARE(parseBatchRequest({"harley-studio", "--open", QString::fromStdString(path), "--triangulate",
                                "maxmin", "--colour-by", "aspect-ratio"},
                               request),
             QString());
    QCOMPARE(runBatch(*window_, request), 0);
    QCOMPARE(widget<QComboBox>(display(), "colourBy")->currentText(),
             QString::fromUtf8(cellMeasureName(CellMeasure::AspectRatio)));
    QCOMPARE(display()->colourBy().kind, ColourBy::Kind::Quality);
    QCOMPARE(view()->colourArrayName(), QString("aspect-ratio"));
    QVERIFY(view()->colourBarTitle().startsWith("Aspect ratio"));
  }

  void clippedColourBarSaysSo() {
    // A sliver: aspect ratio far above 10.
    const std::string path = dir_ + "/sliver.input";
    test::writeFile(path, "1\n4\n0 0\n1 0\n1 1\n0 1\n1\n0.5 0.0005\n");
    open(path);
    triangulate();
    window_->displayPanel()->setColourBy(ColourBy::byQuality(CellMeasure::AspectRatio));
    QVERIFY(view()->colourBarTitle().contains(QString::fromUtf8("\u2265 10")));
    window_->displayPanel()->setColourBy(ColourBy::byQuality(CellMeasure::MinAngle));
    QVERIFY(!view()->colourBarTitle().contains(QString::fromUtf8("\u2265")));
  }

  void aTinyMeshRendersVisibly() {
    open(squareFile(dir_, "tiny.input", 1e-13, 5));
    triangulate();
    view()->fitToView();
    const QImage image = grab("tiny");
    const long long mesh = pixelsNear(image, MeshView::kMeshColour, 3);
    QVERIFY2(mesh > image.width() * image.height() / 5, qPrintable(QString::number(mesh)));
    // Picking and the cursor's coordinates are in model units.
    const QPoint middle(view()->width() / 2, view()->height() / 2);
    QTest::mouseMove(view(), middle);
    const Point2 at = view()->worldAt(middle);
    QVERIFY(at.x > 0 && at.x < 1e-13 && at.y > 0 && at.y < 1e-13);
    QTest::mouseClick(view(), Qt::LeftButton, {}, middle);
    QVERIFY(view()->pickedCell());
    auto* cursor = window_->statusBar()->findChild<QLabel*>("cursorCoordinates");
    QVERIFY(cursor && cursor->text().contains("e-14"));
  }

  void gridCurvesAndTheSelectedCurveAreDrawn() {
    // A square with a square hole, triangulated and exported as a grid, then opened as a grid.
    const std::string input = dir_ + "/holed.input";
    test::writeFile(input, "2\n4\n0.4 0.4\n0.6 0.4\n0.6 0.6\n0.4 0.6\n4\n0 0\n1 0\n1 1\n0 1\n");
    open(input);
    triangulate();
    const QString grid = QString::fromStdString(dir_ + "/holed.grid");
    QCOMPARE(window_->exportGrid(grid), QString());
    QCOMPARE(window_->openFile(grid), QString());
    QVERIFY(!window_->document()->hasInput());
    QVERIFY(view()->curvesDrawn());
    const double orange[3] = {1.0, 0.55, 0.1};
    QVERIFY(pixelsNear(grab("grid-curves"), orange, 3) > 100);

    auto* list = window_->findChild<QTreeWidget*>("inputContents");
    QVERIFY(list && list->topLevelItemCount() >= 2);
    QTreeWidgetItem* first = list->topLevelItem(0);
    QVERIFY(first->text(0).startsWith("Curve 1"));
    // On the curve's name (the row runs on past the dock's width, into its Marker and Kind columns).
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                      list->visualRect(list->model()->index(list->indexOfTopLevelItem(first), 0)).center());
    QCOMPARE(view()->highlightedCurve(), 0);
    const double red[3] = {0.95, 0.1, 0.1};
    QVERIFY(pixelsNear(grab("grid-selected-curve"), red, 3) > 50);
  }

  void thePickedCellIsOutlined() {
    open(squareFile(dir_, "square.input", 1.0, 3));
    triangulate();
    const QPoint where(view()->width() / 2 + 17, view()->height() / 2 - 11);
    const Point2 at = view()->worldAt(where);
    QTest::mouseClick(view(), Qt::LeftButton, {}, where);
    QVERIFY(view()->pickedCell());
    // The picked slot holds the point (checked here with the triangle's own edge signs).
    const Mesh& mesh = window_->document()->domain().mesh;
    const Triangle& T = mesh.triangle(*view()->pickedCell());
    for (int i = 0; i < 3; ++i) {
      const Point2 &a = mesh.point(T.v[i]), &b = mesh.point(T.v[(i + 1) % 3]);
      QVERIFY((b.x - a.x) * (at.y - a.y) - (b.y - a.y) * (at.x - a.x) >= 0);
    }
    const double yellow[3] = {1.0, 0.95, 0.0};
    QVERIFY(pixelsNear(grab("picked"), yellow, 3) > 30);
  }

  void boxZoomAndTheCameraStaysAfterAnOperation() {
    open(squareFile(dir_, "square.input", 1.0, 6));
    triangulate();
    view()->fitToView();
    const QPoint a(view()->width() / 2 - 60, view()->height() / 2 - 40), b(a + QPoint(120, 80));
    const Point2 pa = view()->worldAt(a), pb = view()->worldAt(b);
    QTest::mousePress(view(), Qt::LeftButton, Qt::ShiftModifier, a);
    QTest::mouseMove(view(), b);
    QTest::mouseRelease(view(), Qt::LeftButton, Qt::ShiftModifier, b);
    const MeshView::ModelWindow zoomed = view()->modelWindow();
    QVERIFY(std::abs(zoomed.centre.x - 0.5 * (pa.x + pb.x)) < 1e-9);
    QVERIFY(std::abs(zoomed.centre.y - 0.5 * (pa.y + pb.y)) < 1e-9);
    // The box's height or width (at the view's aspect) fills the view.
    const double aspect = double(view()->width()) / view()->height();
    const double expected = std::max(0.5 * std::abs(pa.y - pb.y), 0.5 * std::abs(pa.x - pb.x) / aspect);
    QVERIFY(std::abs(zoomed.halfHeight - expected) < 1e-6 * expected);
    // An operation (smoothing) keeps the camera exactly.
    QVERIFY(window_->startSmoothing());
    window_->job()->waitForOutcome();
    QTest::qWait(50);
    const MeshView::ModelWindow after = view()->modelWindow();
    QCOMPARE(after.centre.x, zoomed.centre.x);
    QCOMPARE(after.centre.y, zoomed.centre.y);
    QCOMPARE(after.halfHeight, zoomed.halfHeight);
  }

  void shortcutsRunTheOperations() {
    open(squareFile(dir_, "square.input", 1.0, 3));
    // Xvfb has no window manager to activate the window, so the key presses themselves are not sent: the
    // actions carry the shortcuts, and the one on Ctrl+T triangulates.
    const auto withShortcut = [this](const QKeySequence& keys) -> QAction* {
      for (QAction* a : window_->findChildren<QAction*>())
        if (a->shortcut() == keys) return a;
      return nullptr;
    };
    for (const char* keys : {"Ctrl+T", "Ctrl+Shift+T", "Ctrl+R", "Ctrl+M"})
      QVERIFY2(withShortcut(QKeySequence(keys)), keys);
    QCOMPARE(withShortcut(QKeySequence(Qt::Key_Escape)), menuAction(*window_, "cancelJob"));
    withShortcut(QKeySequence("Ctrl+T"))->trigger();
    window_->job()->waitForOutcome();
    QTest::qWait(50);
    QVERIFY(window_->document()->hasMesh());
  }
};

int main(int argc, char** argv) { return test::runStudioTest<ViewTest>(argc, argv); }

#include "ViewTest.moc"
