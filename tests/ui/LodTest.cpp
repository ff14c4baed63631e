// The mesh view's level of detail while the camera moves (render/InteractionLod.h), on a real window under
// Xvfb with real wheel and mouse events. The thresholds are lowered so a 120000-cell mesh gets one: a wheel
// step and a drag draw the coarse copy (without edges and vertices), the idle timer after the wheel and
// the button's release bring the full mesh back, and the still frame then is the picture drawn without a
// level of detail at the same camera, byte for byte. The copy carries the shown field and is made again
// after the field, the threshold or an edit changed. The clustering is checked on its own: every corner of
// the copy is an input point, no two corners of a triangle share a bin (bins computed here from the
// grid's numbers), the copy covers the mesh but for a strip along its outline (a bound from the
// clustering's largest displacement), and point and cell data travel with the representatives and the
// triangles they come from. Grabbed pictures are saved next to the executable (LodTest-*.png).
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkScalarsToColors.h>

#include <QAction>
#include <QApplication>
#include <QMouseEvent>
#include <QPainter>
#include <QPolygonF>
#include <QWheelEvent>
#include <QtTest>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <set>

#include "MainWindow.h"
#include "model/EngineJob.h"
#include "panels/DisplayPanel.h"
#include "render/ColourLegend.h"
#include "render/InteractionLod.h"
#include "render/MeshView.h"
#include "render/VertexClustering.h"
#include "support/Generators.h"
#include "support/StudioTestMain.h"
#include "tools/EditToolbar.h"

using namespace harley;
using namespace harley::ui;

namespace {

void save(const QImage& image, const QString& name) {
  image.save(QCoreApplication::applicationDirPath() + "/LodTest-" + name + ".png");
}

// The camera's state, to put it back exactly.
struct CameraState {
  double focal[3], position[3], scale;
};

// The bin of a point, computed here from the grid's numbers (the half-open rule of ClusterGrid's comment).
std::pair<long long, long long> binAt(const ClusterGrid& g, double x, double y) {
  const auto index = [&](double v, double origin, int n) {
    long long i = (long long)std::floor((v - origin) / g.size);
    return std::clamp(i, 0LL, (long long)n - 1);
  };
  return {index(x, g.x0, g.nx), index(y, g.y0, g.ny)};
}

// Pixels within 2 of a colour (0..1 components).
long long pixelsOf(const QImage& image, const double rgb[3]) {
  long long n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      n += std::abs(c.red() - rgb[0] * 255) <= 2 && std::abs(c.green() - rgb[1] * 255) <= 2 &&
           std::abs(c.blue() - rgb[2] * 255) <= 2;
    }
  return n;
}

// The edges' and the vertices' colours (MeshView).
constexpr double kEdgeColour[3] = {0.10, 0.12, 0.22};
constexpr double kVertexColour[3] = {0.08, 0.08, 0.10};

double triangleArea(const double a[3], const double b[3], const double c[3]) {
  return 0.5 * std::abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

}  // namespace

class LodTest : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window_;
  static constexpr long long kMinCells = 50'000, kTarget = 20'000;

  MeshView* view() { return window_->view(); }
  Document* doc() { return window_->document(); }
  const Mesh& mesh() { return doc()->domain().mesh; }

  QImage grab(const QString& name) {
    const QImage image = view()->grabImage();
    save(image, name);
    return image;
  }
  // The pixels a render data set's triangles cover in the view (1) and the rest (0), drawn by QPainter
  // from the triangles' corners (render coordinates, through the view's frame to the widget).
  QImage coverage(const QSize& size, vtkPolyData* data) {
    QImage mask(size, QImage::Format_Indexed8);
    mask.setColorTable({qRgb(0, 0, 0), qRgb(255, 255, 255)});
    mask.fill(0);
    QImage canvas(size, QImage::Format_RGB32);
    canvas.fill(Qt::black);
    {
      QPainter painter(&canvas);
      painter.setRenderHint(QPainter::Antialiasing, false);
      painter.setPen(Qt::NoPen);
      painter.setBrush(Qt::white);
      const double dpr = view()->devicePixelRatioF();
      vtkCellArray* polys = data->GetPolys();
      vtkNew<vtkIdList> ids;
      for (polys->InitTraversal(); polys->GetNextCell(ids);) {
        QPolygonF triangle;
        for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
          double p[3];
          data->GetPoint(ids->GetId(k), p);
          triangle << view()->widgetAt(view()->frame().toModel(p[0], p[1])) * dpr;
        }
        painter.drawPolygon(triangle);
      }
    }
    for (int y = 0; y < size.height(); ++y)
      for (int x = 0; x < size.width(); ++x) mask.setPixel(x, y, qRed(canvas.pixel(x, y)) > 127 ? 1 : 0);
    return mask;
  }
  // The pixels away from the triangles' outlines (5 x 5 alike in the mask) where the picture is not what
  // the mask says: the mesh's flat colour where covered, the background elsewhere (the scale bar's pixels
  // aside).
  static long long mismatches(const QImage& picture, const QImage& mask) {
    const auto near = [](const QColor& c, const double rgb[3]) {
      return std::abs(c.red() - rgb[0] * 255) <= 3 && std::abs(c.green() - rgb[1] * 255) <= 3 &&
             std::abs(c.blue() - rgb[2] * 255) <= 3;
    };
    constexpr double kBackground[3] = {0.12, 0.14, 0.18};
    long long wrong = 0;
    for (int y = 0; y < picture.height(); ++y)
      for (int x = 0; x < picture.width(); ++x) {
        if (!uniformAround(mask, x, y)) continue;
        if (x < 160 && y > picture.height() - 60) continue;  // the scale bar and its label, bottom left
        if (!near(picture.pixelColor(x, y), mask.pixelIndex(x, y) ? MeshView::kMeshColour : kBackground))
          ++wrong;
      }
    return wrong;
  }
  // Whether the 5 x 5 pixels round (x, y) are all alike in a mask (the outlines are blended over a pixel,
  // and QPainter and OpenGL may round a corner's position to neighbouring pixels).
  static bool uniformAround(const QImage& mask, int x, int y) {
    const int v = mask.pixelIndex(x, y);
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const int u = x + dx, w = y + dy;
        if (u < 0 || w < 0 || u >= mask.width() || w >= mask.height() || mask.pixelIndex(u, w) != v)
          return false;
      }
    return true;
  }
  CameraState camera() {
    CameraState s;
    vtkCamera* c = view()->renderer()->GetActiveCamera();
    c->GetFocalPoint(s.focal);
    c->GetPosition(s.position);
    s.scale = c->GetParallelScale();
    return s;
  }
  void wheel(int steps) {
    const QPointF at(view()->width() * 0.4, view()->height() * 0.55);
    QWheelEvent event(at, view()->mapToGlobal(at), QPoint(), QPoint(0, 120 * steps), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view(), &event);
  }
  void mouse(QEvent::Type type, const QPoint& at, Qt::MouseButton button, Qt::MouseButtons buttons) {
    QMouseEvent event(type, at, view()->mapToGlobal(at), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(view(), &event);
  }
  void setOptions(EdgeMode edges, bool vertices) {
    DisplayOptions o = window_->displayPanel()->options();
    o.edges = edges;
    o.vertices = vertices;
    window_->displayPanel()->setOptions(o);
  }
  // The values the shown per-cell field takes on the shown cells.
  std::set<double> cellFieldValues() {
    std::set<double> values;
    const Mesh& m = mesh();
    for (TriangleId t = 0; t < m.triangleSlotCount(); ++t)
      if (m.isCell(t)) values.insert(view()->field()->values[t]);
    return values;
  }
  // The LOD's cells carry the field's array, with values the field takes.
  void checkLodField() {
    vtkPolyData* lod = view()->lod().data();
    QVERIFY(lod && view()->field());
    QCOMPARE(view()->field()->location, MeshField::Location::Cell);
    vtkDataArray* array = lod->GetCellData()->GetArray(view()->field()->name.c_str());
    QVERIFY(array);
    QCOMPARE(array->GetNumberOfTuples(), lod->GetNumberOfPolys());
    const std::set<double> values = cellFieldValues();
    std::set<double> seen;
    for (vtkIdType c = 0; c < array->GetNumberOfTuples(); ++c) {
      QVERIFY(values.count(array->GetTuple1(c)) == 1);
      seen.insert(array->GetTuple1(c));
    }
    QVERIFY(seen.size() > 100);  // a field, not one value
    // The copy is coloured as the mesh is.
    vtkPolyDataMapper* m = view()->lod().mapper();
    QVERIFY(m->GetScalarVisibility());
    QCOMPARE(m->GetScalarMode(), VTK_SCALAR_MODE_USE_CELL_FIELD_DATA);
    QCOMPARE(QString::fromUtf8(m->GetArrayName()), view()->colourArrayName());
    QVERIFY(m->GetLookupTable());
    QCOMPARE(m->GetLookupTable()->GetRange()[0], view()->field()->colourMin);
    QCOMPARE(m->GetLookupTable()->GetRange()[1], view()->field()->colourMax);
    QCOMPARE(m->GetScalarRange()[0], view()->field()->colourMin);
    QCOMPARE(m->GetScalarRange()[1], view()->field()->colourMax);
  }

 private slots:
  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->setBatchMode(true);
    window_->resize(1200, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    // 60000 random points in the unit square: about 120000 cells.
    PointInput input;
    input.interior = test::uniformPoints(60'000, 17);
    doc()->replaceInput(std::move(input), "generated");
    QVERIFY(window_->startTriangulation(SwapCriterion::MaxMin));
    window_->job()->waitForOutcome();
    QTRY_VERIFY(doc()->hasMesh());
    view()->waitForScene();  // built on the worker: the mesh is above MeshView::kBackgroundCells
    QVERIFY(view()->shownCellCount() > 100'000);
    view()->lod().setMinCells(kMinCells);
    view()->lod().setTargetCells(kTarget);
    view()->fitToView();
    QTest::qWait(50);
  }
  void cleanup() { window_.reset(); }

  void aWheelStepShowsTheLodUntilTheViewIsIdle() {
    setOptions(EdgeMode::Shown, true);
    QVERIFY(view()->edgesDrawn() && view()->verticesDrawn());
    QVERIFY(!view()->lodShown());
    const CameraState fit = camera();
    const QImage still0 = grab("still-before");
    // The same move without a level of detail: the picture the still frame must be.
    view()->lod().setMinCells(std::numeric_limits<long long>::max());
    wheel(1);
    wheel(-1);
    QVERIFY(!view()->lodShown());
    QTest::qWait(2 * MeshView::kLodIdleMs);
    const QImage reference = grab("still-without-lod");
    const CameraState referenceCamera = camera();
    QCOMPARE(view()->lod().builds(), 0);
    view()->lod().setMinCells(kMinCells);
    view()->fitToView();
    const CameraState refit = camera();
    QVERIFY(std::memcmp(&fit, &refit, sizeof fit) == 0);

    wheel(1);
    QVERIFY(view()->lodShown());
    QCOMPARE(view()->lod().builds(), 1);
    QVERIFY(!view()->verticesDrawn());
    // At most the target; at least what covering the mesh with triangles inside 2 x 2 bins takes (see
    // theClusteringKeepsInputPointsInDistinctBins).
    const long long cells = view()->lod().data()->GetNumberOfPolys();
    const double s = view()->lod().grid().size;
    QVERIFY2(cells <= kTarget, qPrintable(QString::number(cells)));
    QVERIFY2(cells >= (0.9 - 4 * std::sqrt(2.0) * s) / (2 * s * s), qPrintable(QString::number(cells)));
    wheel(-1);
    QVERIFY(view()->lodShown());
    QCOMPARE(view()->lod().builds(), 1);  // kept while nothing changed
    const QImage lod = grab("moving");

    QTRY_VERIFY(!view()->lodShown());  // the idle timer
    QVERIFY(view()->verticesDrawn() && view()->edgesDrawn());
    const CameraState stillCamera = camera();
    QVERIFY(std::memcmp(&stillCamera, &referenceCamera, sizeof stillCamera) == 0);
    const QImage still = grab("still-after-wheel");
    // In motion no vertex and no edge is drawn (not a pixel of their colours); at rest the vertices cover
    // the mesh (and hide most edges: 60000 of them in some 500 x 500 pixels).
    const long long stillVertices = pixelsOf(still, kVertexColour);
    QVERIFY2(stillVertices > still.width() * still.height() / 4, qPrintable(QString::number(stillVertices)));
    QCOMPARE(pixelsOf(lod, kVertexColour), 0LL);
    QCOMPARE(pixelsOf(lod, kEdgeColour), 0LL);
    // The moving picture is the coarse copy's cells in the mesh's flat colour, nothing over them.
    QCOMPARE(mismatches(lod, coverage(lod.size(), view()->lod().data())), 0LL);
    QCOMPARE(still, reference);
    // Back at the first camera: the first picture exactly.
    view()->fitToView();
    QCOMPARE(grab("still-back"), still0);
  }

  // A new mesh above the threshold (here a smoothing's result) is drawn coarse first and in full detail
  // after the idle time; that picture is the one drawn without a level of detail.
  void aNewLargeMeshIsDrawnCoarseFirst() {
    setOptions(EdgeMode::Hidden, false);
    // Coloured by each cell's area: every cell of the copy has the value of the mesh cell it comes from.
    window_->displayPanel()->setColourBy(ColourBy::byQuality(CellMeasure::Area));
    view()->lod().setTargetCells(3000);  // cells of the copy several pixels wide
    QVERIFY(window_->startSmoothing());
    window_->job()->waitForOutcome();
    view()->waitForScene();
    QVERIFY(view()->lodShown());
    const QImage coarse = grab("new-mesh-coarse");
    // The coarse picture is the copy's: at the centre of each copy cell at least 6 pixels across,
    // the colour of that cell's value (the drawn mesh's cells there are a few pixels wide and of other
    // values); away from the outlines, flat colour inside the copy and background outside it.
    vtkPolyData* copy = view()->lod().data();
    vtkDataArray* values = copy->GetCellData()->GetArray(view()->field()->name.c_str());
    QVERIFY(values);
    vtkScalarsToColors* colours = view()->lod().mapper()->GetLookupTable();
    const double dpr = view()->devicePixelRatioF();
    long long sampled = 0, wrong = 0;
    vtkNew<vtkIdList> ids;
    vtkIdType cell = 0;
    for (copy->GetPolys()->InitTraversal(); copy->GetPolys()->GetNextCell(ids); ++cell) {
      QPointF corner[3];
      for (int k = 0; k < 3; ++k) {
        double p[3];
        copy->GetPoint(ids->GetId(k), p);
        corner[k] = view()->widgetAt(view()->frame().toModel(p[0], p[1])) * dpr;
      }
      const auto length = [](const QPointF& a, const QPointF& b) {
        return std::hypot(a.x() - b.x(), a.y() - b.y());
      };
      const double area = 0.5 * std::abs((corner[1].x() - corner[0].x()) * (corner[2].y() - corner[0].y()) -
                                         (corner[1].y() - corner[0].y()) * (corner[2].x() - corner[0].x()));
      const double inradius =
          2 * area /
          (length(corner[0], corner[1]) + length(corner[1], corner[2]) + length(corner[2], corner[0]));
      if (inradius < 3.0) continue;  // the pixel at the incentre is then wholly inside
      // The incentre: the point farthest inside.
      const double a = length(corner[1], corner[2]), b = length(corner[2], corner[0]),
                   c = length(corner[0], corner[1]);
      const QPointF centre = (a * corner[0] + b * corner[1] + c * corner[2]) / (a + b + c);
      const int x = int(centre.x()), y = int(centre.y());
      if (x < 0 || y < 0 || x >= coarse.width() || y >= coarse.height()) continue;
      // Not under the colour legend (the view was fitted before the colouring: its ramp is over the mesh).
      const std::array<double, 4>& legend = view()->legend().box();
      if (x >= legend[0] - 4 && x <= legend[2] + 4 && coarse.height() - y >= legend[1] - 4 &&
          coarse.height() - y <= legend[3] + 4)
        continue;
      double rgb[3];
      colours->GetColor(values->GetTuple1(cell), rgb);
      const QColor drawn = coarse.pixelColor(x, y);
      ++sampled;
      const bool bad = std::abs(drawn.red() - rgb[0] * 255) > 3 ||
                       std::abs(drawn.green() - rgb[1] * 255) > 3 ||
                       std::abs(drawn.blue() - rgb[2] * 255) > 3;
      wrong += bad;
    }
    QVERIFY2(sampled >= 100, qPrintable(QString::number(sampled)));
    QVERIFY2(wrong == 0,
             qPrintable(QString("%1 of %2 copy cells drawn in another colour").arg(wrong).arg(sampled)));
    QTRY_VERIFY(!view()->lodShown());
    const QImage full = grab("new-mesh-full");
    view()->lod().setMinCells(std::numeric_limits<long long>::max());
    view()->showDocument(*doc());
    view()->waitForScene();
    QVERIFY(!view()->lodShown());
    QCOMPARE(grab("new-mesh-without-lod"), full);
  }

  void aDragShowsTheLodUntilTheRelease() {
    setOptions(EdgeMode::Hidden, false);
    const QImage still0 = grab("drag-before");
    const auto drag = [&](bool lodOn) {
      QPoint at(view()->width() / 2, view()->height() / 2);
      mouse(QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
      QVERIFY(!view()->lodShown());  // a press alone is no move
      for (int k = 0; k < 5; ++k) {
        at += QPoint(12, 5);
        mouse(QEvent::MouseMove, at, Qt::NoButton, Qt::LeftButton);
        QCOMPARE(view()->lodShown(), lodOn);
      }
      QTest::qWait(2 * MeshView::kLodIdleMs);  // no idle end while the button is down
      QCOMPARE(view()->lodShown(), lodOn);
      if (lodOn) grab("drag-moving");
      mouse(QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
      QVERIFY(!view()->lodShown());
    };
    view()->lod().setMinCells(std::numeric_limits<long long>::max());
    drag(false);
    const QImage reference = grab("drag-still-without-lod");
    view()->lod().setMinCells(kMinCells);
    view()->fitToView();
    drag(true);
    QCOMPARE(view()->lod().builds(), 1);
    QCOMPARE(grab("drag-still"), reference);
    view()->fitToView();
    QCOMPARE(grab("drag-back"), still0);
  }

  void theLodCarriesTheFieldAndFollowsIt() {
    view()->setColouring(CellMeasure::MinAngle);
    view()->waitForScene();  // whose copy the worker made with the mesh's
    wheel(1);
    QVERIFY(view()->lodShown());
    QCOMPARE(view()->lod().builds(), 1);
    checkLodField();
    QTRY_VERIFY(!view()->lodShown());
    // Another measure: a new copy with the new field.
    view()->setColouring(CellMeasure::MaxAngle);
    view()->waitForScene();
    QCOMPARE(view()->colourArrayName(), QString::fromStdString(view()->field()->name));
    wheel(1);
    QCOMPARE(view()->lod().builds(), 2);
    checkLodField();
    QTRY_VERIFY(!view()->lodShown());
  }

  void theLodFollowsTheThresholdAndEdits() {
    wheel(1);
    QCOMPARE(view()->lod().builds(), 1);
    QTRY_VERIFY(!view()->lodShown());
    view()->setThreshold(CellThreshold{CellMeasure::MinAngle, 45.0});
    view()->waitForScene();
    const long long shown = view()->shownCellCount();
    QVERIFY(shown > kMinCells && shown < (long long)mesh().cellCount());
    wheel(1);
    QVERIFY(view()->lodShown());
    QCOMPARE(view()->lod().builds(), 2);
    QVERIFY(view()->lod().data()->GetNumberOfPolys() < shown);
    QTRY_VERIFY(!view()->lodShown());
    view()->setThreshold(std::nullopt);
    view()->waitForScene();
    wheel(1);
    QCOMPARE(view()->lod().builds(), 3);
    QTRY_VERIFY(!view()->lodShown());
    // An edit applied to the render data by parts (an inserted point) makes a new copy too.
    view()->setFocus();
    QTest::keyClick(view(), Qt::Key_I);
    QCOMPARE(window_->editing()->tool(), EditToolbar::Tool::Insert);
    const std::size_t vertices = mesh().vertexCount();
    const int incremental = view()->incrementalUpdates();
    QTest::mouseClick(view(), Qt::LeftButton, {}, view()->widgetAt({0.5, 0.5}).toPoint());
    QCOMPARE(mesh().vertexCount(), vertices + 1);
    QCOMPARE(view()->incrementalUpdates(), incremental + 1);
    wheel(1);
    QVERIFY(view()->lodShown());
    QCOMPARE(view()->lod().builds(), 4);
    QTRY_VERIFY(!view()->lodShown());
  }

  void belowTheThresholdNothingChanges() {
    view()->lod().setMinCells(view()->shownCellCount());  // "more than": this mesh is not above it
    wheel(1);
    QVERIFY(!view()->lodShown());
    QCOMPARE(view()->lod().builds(), 0);
    QVERIFY(!view()->lod().data());
  }

  void theClusteringKeepsInputPointsInDistinctBins() {
    wheel(1);
    QVERIFY(view()->lodShown());
    vtkPolyData* lod = view()->lod().data();
    const ClusterGrid& grid = view()->lod().grid();
    vtkPolyData* input = view()->meshData();
    // The input points that are corners of cells, and the mesh's area.
    std::set<std::pair<double, double>> corners;
    double area = 0.0;
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    for (vtkIdType c = 0; c < input->GetNumberOfPolys(); ++c) {
      input->GetPolys()->GetCellAtId(c, n, ids);
      double p[3][3];
      for (int k = 0; k < 3; ++k) {
        input->GetPoint(ids[k], p[k]);
        corners.insert({p[k][0], p[k][1]});
      }
      area += triangleArea(p[0], p[1], p[2]);
    }
    double covered = 0.0;
    std::set<std::set<std::pair<long long, long long>>> binTriples;
    for (vtkIdType c = 0; c < lod->GetNumberOfPolys(); ++c) {
      lod->GetPolys()->GetCellAtId(c, n, ids);
      QCOMPARE(n, vtkIdType(3));
      double p[3][3];
      std::set<std::pair<long long, long long>> bins;
      for (int k = 0; k < 3; ++k) {
        lod->GetPoint(ids[k], p[k]);
        QVERIFY(corners.count({p[k][0], p[k][1]}) == 1);
        bins.insert(binAt(grid, p[k][0], p[k][1]));
      }
      QCOMPARE(bins.size(), std::size_t(3));
      QVERIFY(binTriples.insert(bins).second);  // one triangle per three bins
      covered += triangleArea(p[0], p[1], p[2]);
    }
    // Each point moves at most a bin's diagonal, so the copy covers every point of the mesh farther than
    // that from its outline (the mesh is convex inside the unit square: its outline is at most 4 long).
    const double move = std::sqrt(2.0) * grid.size;
    QVERIFY2(covered >= area - 4.0 * move, qPrintable(QString("%1 of %2").arg(covered).arg(area)));
    QVERIFY(grid.size > 0 && grid.size < 0.05);
    QVERIFY(lod->GetNumberOfPolys() <= kTarget);
  }

  void pointAndCellDataTravelWithTheirSources() {
    // The view's mesh data with a point array of a function of the position and a cell array of the cell's
    // own number.
    vtkNew<vtkPolyData> input;
    input->SetPoints(view()->meshData()->GetPoints());
    input->SetPolys(view()->meshData()->GetPolys());
    vtkNew<vtkDoubleArray> f, id;
    f->SetName("f");
    id->SetName("cell");
    for (vtkIdType v = 0; v < input->GetNumberOfPoints(); ++v) {
      double p[3];
      input->GetPoint(v, p);
      f->InsertNextValue(p[0] + 2.0 * p[1] * p[1]);
    }
    for (vtkIdType c = 0; c < input->GetNumberOfPolys(); ++c) id->InsertNextValue(double(c));
    input->GetPointData()->AddArray(f);
    input->GetCellData()->AddArray(id);
    ClusterGrid grid;
    vtkSmartPointer<vtkPolyData> lod = clusterToTarget(input, 5000, &grid);
    QVERIFY(lod->GetNumberOfPolys() > 500 && lod->GetNumberOfPolys() <= 5000);
    vtkDataArray* lf = lod->GetPointData()->GetArray("f");
    vtkDataArray* lc = lod->GetCellData()->GetArray("cell");
    QVERIFY(lf && lc);
    for (vtkIdType v = 0; v < lod->GetNumberOfPoints(); ++v) {
      double p[3];
      lod->GetPoint(v, p);
      QCOMPARE(lf->GetTuple1(v), p[0] + 2.0 * p[1] * p[1]);
    }
    // Each triangle's corners lie in the bins of the corners of the input cell its data came from.
    vtkIdType n = 0, m = 0;
    const vtkIdType *ids = nullptr, *from = nullptr;
    for (vtkIdType c = 0; c < lod->GetNumberOfPolys(); ++c) {
      lod->GetPolys()->GetCellAtId(c, n, ids);
      input->GetPolys()->GetCellAtId(vtkIdType(lc->GetTuple1(c)), m, from);
      std::set<std::pair<long long, long long>> a, b;
      for (int k = 0; k < 3; ++k) {
        double p[3], q[3];
        lod->GetPoint(ids[k], p);
        input->GetPoint(from[k], q);
        a.insert(binAt(grid, p[0], p[1]));
        b.insert(binAt(grid, q[0], q[1]));
      }
      QCOMPARE(a, b);
    }
  }

  void coarseCellsSurviveUnchanged() {
    // A graded mesh: a fan of 8 large triangles round the centre of a square, then a fine copy of the
    // view's mesh shrunk into a corner. The large cells' corners are alone in their bins.
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> polys;
    const double ring[8][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
    const vtkIdType centre = points->InsertNextPoint(1.0, 1.0, 0.0);
    for (const auto& r : ring) points->InsertNextPoint(r[0], r[1], 0.0);
    for (vtkIdType k = 0; k < 8; ++k) {
      const vtkIdType t[3] = {centre, 1 + k, 1 + (k + 1) % 8};
      polys->InsertNextCell(3, t);
    }
    vtkPolyData* fine = view()->meshData();
    const vtkIdType offset = points->GetNumberOfPoints();
    for (vtkIdType v = 0; v < fine->GetNumberOfPoints(); ++v) {
      double p[3];
      fine->GetPoint(v, p);
      points->InsertNextPoint(2.5 + 0.5 * p[0], 2.5 + 0.5 * p[1], 0.0);
    }
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    for (vtkIdType c = 0; c < fine->GetNumberOfPolys(); ++c) {
      fine->GetPolys()->GetCellAtId(c, n, ids);
      const vtkIdType t[3] = {offset + ids[0], offset + ids[1], offset + ids[2]};
      polys->InsertNextCell(3, t);
    }
    vtkNew<vtkPolyData> input;
    input->SetPoints(points);
    input->SetPolys(polys);
    vtkSmartPointer<vtkPolyData> lod = clusterToTarget(input, 5000);
    // The first 8 output triangles are the fan, corner for corner.
    QVERIFY(lod->GetNumberOfPolys() > 8);
    for (vtkIdType c = 0; c < 8; ++c) {
      vtkIdType m = 0;
      const vtkIdType *a = nullptr, *b = nullptr;
      lod->GetPolys()->GetCellAtId(c, n, a);
      input->GetPolys()->GetCellAtId(c, m, b);
      for (int k = 0; k < 3; ++k) {
        double p[3], q[3];
        lod->GetPoint(a[k], p);
        input->GetPoint(b[k], q);
        QCOMPARE(p[0], q[0]);
        QCOMPARE(p[1], q[1]);
      }
    }
  }
};

int main(int argc, char** argv) {
  // 96 dpi, as QTEST_MAIN sets it.
  return test::runStudioTest<LodTest>(argc, argv, [] { QApplication::setAttribute(Qt::AA_Use96Dpi); });
}
#include "LodTest.moc"
