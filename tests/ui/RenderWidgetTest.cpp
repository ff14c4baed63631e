// The render bridge (ui/render/VtkRenderWidget) under xvfb-run: it shows a VTK scene, upright, at the
// widget's device-pixel size, survives resizes and a new OpenGL context, and maps widget positions to VTK
// display coordinates. Every grabbed image is saved next to the executable (RenderWidgetTest-*.png) to look
// at.

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <QApplication>
#include <QOpenGLContext>
#include <QPointer>
#include <QSignalSpy>
#include <QVBoxLayout>
#include <QtTest>
#include <cmath>
#include <cstdlib>
#include <memory>

#include "render/VtkRenderWidget.h"
#include "support/StudioTestMain.h"

using harley::ui::VtkRenderWidget;

namespace {

// The scene: world box [0, 4] x [0, 3] seen exactly by a parallel camera in a 4:3 widget, with one orange
// right-angled triangle in its top-left corner (right angle at the top-left), so a flipped or mirrored image,
// or one stuck at the wrong size, shows.
constexpr double kBoxWidth = 4.0;
constexpr double kBoxHeight = 3.0;
constexpr double kTriangle[3][2] = {{0.2, 2.8}, {1.8, 2.8}, {0.2, 1.6}};
constexpr int kOrange[3] = {255, 128, 0};     // (1.0, 0.5, 0.0)
constexpr int kBackground[3] = {31, 36, 46};  // the widget's (0.12, 0.14, 0.18)

void addOrangeTriangle(vtkRenderer* renderer) {
  vtkNew<vtkPoints> points;
  for (const auto& p : kTriangle) {
    points->InsertNextPoint(p[0], p[1], 0.0);
  }
  vtkNew<vtkCellArray> cells;
  const vtkIdType ids[3] = {0, 1, 2};
  cells->InsertNextCell(3, ids);
  vtkNew<vtkPolyData> polyData;
  polyData->SetPoints(points);
  polyData->SetPolys(cells);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(polyData);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  // Unlit, so every covered pixel has exactly the mesh colour.
  actor->GetProperty()->SetColor(1.0, 0.5, 0.0);
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  actor->GetProperty()->SetSpecular(0.0);
  actor->GetProperty()->LightingOff();
  renderer->AddActor(actor);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  double bounds[6] = {0.0, kBoxWidth, 0.0, kBoxHeight, 0.0, 0.0};
  renderer->ResetCamera(bounds);
  // ResetCamera frames the bounding sphere; half the box height makes the 4:3 view exactly the box.
  camera->SetParallelScale(kBoxHeight / 2.0);
}

bool near(QRgb pixel, const int (&rgb)[3], int tolerance) {
  return std::abs(qRed(pixel) - rgb[0]) <= tolerance && std::abs(qGreen(pixel) - rgb[1]) <= tolerance &&
         std::abs(qBlue(pixel) - rgb[2]) <= tolerance;
}

bool isOrange(QRgb pixel) { return near(pixel, kOrange, 12); }
bool isBackground(QRgb pixel) { return near(pixel, kBackground, 6); }

struct Census {
  qint64 total = 0;
  qint64 orange = 0;
  qint64 background = 0;
  qint64 orangeLeft = 0, orangeRight = 0, orangeTop = 0, orangeBottom = 0;
  qint64 translucent = 0;  // alpha < 255: Qt would blend the widget with what lies behind it
  bool uniform = true;
};

Census census(const QImage& grabbed) {
  const QImage image = grabbed.convertToFormat(QImage::Format_ARGB32);
  Census c;
  const QRgb first = image.pixel(0, 0);
  for (int y = 0; y < image.height(); ++y) {
    const auto* row = reinterpret_cast<const QRgb*>(image.constScanLine(y));
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = row[x];
      ++c.total;
      if (qAlpha(p) < 255) {
        ++c.translucent;
      }
      if (p != first) {
        c.uniform = false;
      }
      if (isBackground(p)) {
        ++c.background;
      }
      if (isOrange(p)) {
        ++c.orange;
        (x < image.width() / 2 ? c.orangeLeft : c.orangeRight) += 1;
        (y < image.height() / 2 ? c.orangeTop : c.orangeBottom) += 1;
      }
    }
  }
  return c;
}

// The pixel of the (device-pixel) image under a point of the world box.
QRgb pixelAtWorld(const QImage& image, double wx, double wy) {
  const int x = static_cast<int>(wx / kBoxWidth * image.width());
  const int y = static_cast<int>((kBoxHeight - wy) / kBoxHeight * image.height());
  return image.pixel(x, y);
}

QString savePng(const QImage& image, const QString& name) {
  const QString path = QCoreApplication::applicationDirPath() + "/RenderWidgetTest-" + name + ".png";
  if (!image.save(path)) {
    qWarning("could not save %s", qPrintable(path));
  }
  return path;
}

// Shows the widget's window if needed and waits until a frame has been painted and composed.
bool waitForFrame(VtkRenderWidget& widget, QSignalSpy& swapped) {
  QWidget* top = widget.window();
  if (!top->isVisible()) {
    top->show();
  }
  if (!QTest::qWaitForWindowExposed(top)) {
    return false;
  }
  return swapped.count() > 0 || swapped.wait(5000);
}

}  // namespace

class RenderWidgetTest : public QObject {
  Q_OBJECT

 private slots:
  void rendersMeshColourUpright();
  void externalRenderSchedulesPaint();
  void resizeFollowsDevicePixels();
  void reinitialisesInNewTopLevel();
  void mapsWidgetPositionsToVtkDisplay();
};

void RenderWidgetTest::rendersMeshColourUpright() {
  VtkRenderWidget widget;
  QCOMPARE(widget.focusPolicy(), Qt::StrongFocus);
  widget.resize(400, 300);
  addOrangeTriangle(widget.renderer());
  QSignalSpy swapped(&widget, &QOpenGLWidget::frameSwapped);
  QVERIFY(waitForFrame(widget, swapped));

  const QImage image = widget.grabImage();
  const QString png = savePng(image, "upright");
  QVERIFY2(!image.isNull(), qPrintable(png));
  const double dpr = widget.devicePixelRatioForVtk();
  QCOMPARE(image.size(), QSize(400, 300) * dpr);

  const Census c = census(image);
  QVERIFY2(!c.uniform, qPrintable(png));
  QVERIFY2(c.translucent == 0, qPrintable(QString("%1 pixels with alpha < 255").arg(c.translucent)));
  // The triangle covers 0.96 of the box's 12 square units: 8 % of the pixels; allow for the edges.
  QVERIFY2(c.orange > c.total * 6 / 100,
           qPrintable(QString("%1 orange of %2 in %3").arg(c.orange).arg(c.total).arg(png)));
  QVERIFY2(c.orange < c.total * 10 / 100, qPrintable(png));
  QVERIFY2(c.background > c.total * 80 / 100, qPrintable(png));
  // Placement: left, and top (an image upside down would put it at the bottom).
  QVERIFY2(c.orangeLeft > 0 && c.orangeRight == 0, qPrintable(png));
  QVERIFY2(c.orangeTop > 0 && c.orangeBottom == 0, qPrintable(png));
  // The right angle is at the top-left: a point near it is orange, its mirror images are not.
  QVERIFY2(isOrange(pixelAtWorld(image, 0.4, 2.7)), qPrintable(png));
  QVERIFY2(isBackground(pixelAtWorld(image, 1.6, 1.75)), qPrintable(png));  // left-right mirror of the point
  QVERIFY2(isBackground(pixelAtWorld(image, 0.4, 0.3)), qPrintable(png));   // top-bottom mirror
  QVERIFY2(isBackground(pixelAtWorld(image, 3.6, 0.3)), qPrintable(png));
}

void RenderWidgetTest::externalRenderSchedulesPaint() {
  // Code that calls Render() on the VTK window directly (outside paintGL) must still get its frame on screen.
  VtkRenderWidget widget;
  widget.resize(400, 300);
  addOrangeTriangle(widget.renderer());
  QSignalSpy swapped(&widget, &QOpenGLWidget::frameSwapped);
  QVERIFY(waitForFrame(widget, swapped));
  QTest::qWait(50);  // let any follow-up paints of the first show settle

  swapped.clear();
  widget.renderWindow()->Render();
  QVERIFY(swapped.wait(5000));

  swapped.clear();
  widget.requestRender();
  QVERIFY(swapped.wait(5000));
  const QImage image = widget.grabImage();
  savePng(image, "external");
  QVERIFY(census(image).orange > 0);
}

void RenderWidgetTest::resizeFollowsDevicePixels() {
  VtkRenderWidget widget;
  widget.resize(400, 300);
  addOrangeTriangle(widget.renderer());
  QSignalSpy swapped(&widget, &QOpenGLWidget::frameSwapped);
  QVERIFY(waitForFrame(widget, swapped));

  swapped.clear();
  widget.resize(560, 240);
  QVERIFY(swapped.wait(5000));
  const QImage image = widget.grabImage();
  const QString png = savePng(image, "resized");
  const double dpr = widget.devicePixelRatioForVtk();
  QCOMPARE(image.size(), QSize(560, 240) * dpr);
  const int* vtkSize = widget.renderWindow()->GetSize();
  QCOMPARE(QSize(vtkSize[0], vtkSize[1]), QSize(560, 240) * dpr);

  const Census c = census(image);
  QVERIFY2(!c.uniform, qPrintable(png));
  QVERIFY2(c.orange > c.total / 100, qPrintable(png));
  QVERIFY2(c.background > c.total / 2, qPrintable(png));
  // Wider than 4:3 the box is centred with margins, the triangle still upper left.
  QVERIFY2(c.orangeLeft > 0 && c.orangeRight == 0, qPrintable(png));
  QVERIFY2(c.orangeTop > 0 && c.orangeBottom == 0, qPrintable(png));
}

void RenderWidgetTest::reinitialisesInNewTopLevel() {
  // Moving the widget into another top-level window destroys its OpenGL context and creates a new one, as
  // docking and undocking does: VTK must release the old context's resources and initialise again.
  auto first = std::make_unique<QWidget>();
  auto* layout = new QVBoxLayout(first.get());
  layout->setContentsMargins(0, 0, 0, 0);
  auto* widget = new VtkRenderWidget;
  layout->addWidget(widget);
  first->resize(400, 300);
  addOrangeTriangle(widget->renderer());
  QSignalSpy swapped(widget, &QOpenGLWidget::frameSwapped);
  QVERIFY(waitForFrame(*widget, swapped));
  QVERIFY(census(widget->grabImage()).orange > 0);
  const QPointer<QOpenGLContext> oldContext = widget->context();
  QVERIFY(oldContext);

  QWidget second;
  second.resize(400, 300);
  auto* secondLayout = new QVBoxLayout(&second);
  secondLayout->setContentsMargins(0, 0, 0, 0);
  swapped.clear();
  secondLayout->addWidget(widget);  // reparents
  first.reset();
  QVERIFY(waitForFrame(*widget, swapped));
  QVERIFY2(oldContext.isNull() || oldContext != widget->context(), "the context was expected to be replaced");

  const QImage image = widget->grabImage();
  const QString png = savePng(image, "reparented");
  const Census c = census(image);
  QVERIFY2(!c.uniform, qPrintable(png));
  QVERIFY2(c.orange > c.total * 6 / 100, qPrintable(png));
  QVERIFY2(c.orangeRight == 0 && c.orangeBottom == 0, qPrintable(png));

  // And once more, hidden and shown again in a third window.
  QWidget third;
  third.resize(400, 300);
  swapped.clear();
  widget->setParent(&third);
  widget->resize(400, 300);
  widget->show();
  QVERIFY(waitForFrame(*widget, swapped));
  const QImage again = widget->grabImage();
  savePng(again, "reparented-twice");
  QVERIFY(census(again).orange > census(again).total * 6 / 100);
}

void RenderWidgetTest::mapsWidgetPositionsToVtkDisplay() {
  VtkRenderWidget widget;
  widget.resize(400, 300);
  addOrangeTriangle(widget.renderer());
  QSignalSpy swapped(&widget, &QOpenGLWidget::frameSwapped);
  QVERIFY(waitForFrame(widget, swapped));
  widget.grabImage();

  // Every pixel of the picture against the mapping: widget pixel (x, y), mapped to VTK's display pixel and
  // through VTK to the world at that pixel's centre, is inside the triangle exactly when the picture is
  // orange there. Pixels whose centre is within 0.75 px of an edge are left out (rasterisation decides
  // them), so a mapping a pixel off (a missing "- 1"), flipped, mirrored or scaled shows along the
  // hypotenuse, where centres lie at every distance from the edge.
  const QImage picture = widget.grabImage();
  const double dpr = widget.devicePixelRatioForVtk();
  QCOMPARE(picture.size(), QSize(400, 300) * dpr);
  vtkRenderer* scene = widget.renderer();
  const double worldPerPixel = kBoxWidth / picture.width();
  // Signed distance (world units) of p from the edge a -> b, positive on the triangle's side.
  const auto side = [](const double* a, const double* b, const double* c, double x, double y) {
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    const double d = (ex * (y - a[1]) - ey * (x - a[0])) / std::hypot(ex, ey);
    const double inward = ex * (c[1] - a[1]) - ey * (c[0] - a[0]);
    return inward > 0 ? d : -d;
  };
  long long checked = 0, nearHypotenuse = 0;
  for (int y = 0; y < picture.height(); ++y)
    for (int x = 0; x < picture.width(); ++x) {
      const QPointF d = widget.toVtkDisplay(QPointF(x / dpr, y / dpr));
      scene->SetDisplayPoint(d.x() + 0.5, d.y() + 0.5, 0.0);
      scene->DisplayToWorld();
      double w[4];
      scene->GetWorldPoint(w);
      const double wx = w[0] / w[3], wy = w[1] / w[3];
      double inside = 1e300;
      for (int e = 0; e < 3; ++e)
        inside = std::min(inside, side(kTriangle[e], kTriangle[(e + 1) % 3], kTriangle[(e + 2) % 3], wx, wy));
      if (std::abs(inside) < 0.75 * worldPerPixel) continue;
      const bool orange = isOrange(picture.pixel(x, y));
      QVERIFY2(orange == (inside > 0),
               qPrintable(QString("pixel (%1, %2): world (%3, %4) is %5 the triangle, "
                                  "the picture %6 orange")
                              .arg(x)
                              .arg(y)
                              .arg(wx)
                              .arg(wy)
                              .arg(inside > 0 ? "inside" : "outside")
                              .arg(orange ? "is" : "is not")));
      ++checked;
      const double h = side(kTriangle[1], kTriangle[2], kTriangle[0], wx, wy);
      if (std::abs(h) < 1.0 * worldPerPixel) ++nearHypotenuse;
    }
  QVERIFY(checked > picture.width() * picture.height() * 9 / 10);
  QVERIFY2(nearHypotenuse > 20, qPrintable(QString::number(nearHypotenuse)));

  // The triangle's right-angle corner, world (0.2, 2.8), is at widget (20, 20); VTK agrees to a pixel.
  vtkRenderer* renderer = widget.renderer();
  renderer->SetWorldPoint(kTriangle[0][0], kTriangle[0][1], 0.0, 1.0);
  renderer->WorldToDisplay();
  double display[3];
  renderer->GetDisplayPoint(display);
  const QPointF mapped = widget.toVtkDisplay(QPointF(20, 20));
  QVERIFY2(std::abs(mapped.x() - display[0]) <= 1.5 && std::abs(mapped.y() - display[1]) <= 1.5,
           qPrintable(QString("toVtkDisplay (%1, %2), VTK (%3, %4)")
                          .arg(mapped.x())
                          .arg(mapped.y())
                          .arg(display[0])
                          .arg(display[1])));
}

int main(int argc, char** argv) { return harley::test::runStudioTest<RenderWidgetTest>(argc, argv); }

#include "RenderWidgetTest.moc"
