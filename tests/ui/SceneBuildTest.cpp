// The mesh view builds a large mesh's picture off the GUI thread (issue 17 item 5: a 10^6-cell smoothing
// result blocked the window for 1.2 s, its undo for 2 s, a colour change for 1 s). With the view's
// threshold for that (MeshView::backgroundCells) made small for a mesh of some thousand cells, each kind
// of change returns before its picture is built, the previous picture stays meanwhile, and the picture that
// arrives later (sceneReady) is the document's: its data equal a rebuild's, the field the one chosen, the
// camera where the user left it. A newer change supersedes a build under way; a screenshot waits for the
// picture; SceneGate, which stops a build reading the document before it changes, is checked by itself.
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <QSignalSpy>
#include <QUndoStack>
#include <QtTest>
#include <atomic>
#include <cmath>
#include <thread>

#include "MainWindow.h"
#include "io/GridFile.h"
#include "model/EditController.h"
#include "model/EngineJob.h"
#include "model/Fields.h"
#include "render/MeshScene.h"
#include "render/MeshView.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "tools/EditToolbar.h"
#include "vtk/MeshToVtk.h"

using namespace harley;
using namespace harley::ui;

class SceneBuildTest : public QObject, test::StudioWindowFixture {
  Q_OBJECT

  MeshView* view() { return window_->view(); }
  Document* doc() { return window_->document(); }

  // The view's mesh data equal meshToPolyData of the document's mesh (points and cells, in order).
  void checkViewData() {
    vtkPolyData* data = view()->meshData();
    QVERIFY(data);
    vtkSmartPointer<vtkPolyData> rebuilt = vtkio::meshToPolyData(doc()->domain().mesh, false);
    QCOMPARE(data->GetNumberOfPoints(), rebuilt->GetNumberOfPoints());
    for (vtkIdType k = 0; k < data->GetNumberOfPoints(); ++k) {
      double a[3], b[3];
      data->GetPoint(k, a);
      rebuilt->GetPoint(k, b);
      QVERIFY(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]);
    }
    vtkCellArray *x = data->GetPolys(), *y = rebuilt->GetPolys();
    QCOMPARE(x->GetNumberOfCells(), y->GetNumberOfCells());
    for (vtkIdType c = 0; c < x->GetNumberOfCells(); ++c) {
      vtkIdType nx, ny;
      const vtkIdType *px, *py;
      x->GetCellAtId(c, nx, px);
      y->GetCellAtId(c, ny, py);
      QCOMPARE(nx, ny);
      for (vtkIdType k = 0; k < nx; ++k) QCOMPARE(px[k], py[k]);
    }
  }
  // The view shows `choice`'s field of the document: the array coloured by holds its values per cell.
  void checkCellField(const ColourBy& choice) {
    const std::optional<MeshField> expected = evaluateField(doc()->view(), choice);
    QVERIFY(expected && view()->field());
    QCOMPARE(view()->field()->name, expected->name);
    QCOMPARE(view()->colourArrayName(), QString::fromStdString(expected->name));
    vtkDataArray* array = view()->meshData()->GetCellData()->GetArray(expected->name.c_str());
    QVERIFY(array);
    const Mesh& mesh = doc()->domain().mesh;
    vtkIdType k = 0;
    for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
      if (mesh.isCell(t)) QCOMPARE(array->GetTuple1(k++), expected->values[t]);
    QCOMPARE(k, array->GetNumberOfTuples());
  }
  struct Camera {
    double focal[3], position[3], scale;
    bool operator==(const Camera& o) const {
      return std::equal(focal, focal + 3, o.focal) && std::equal(position, position + 3, o.position) &&
             scale == o.scale;
    }
  };
  Camera camera() {
    Camera c;
    vtkCamera* cam = view()->renderer()->GetActiveCamera();
    cam->GetFocalPoint(c.focal);
    cam->GetPosition(c.position);
    c.scale = cam->GetParallelScale();
    return c;
  }
 private slots:
  void init() {
    QVERIFY(openWindow());
    const std::string grid = dir_ + "/rectangle.grid";
    writeGridFile(grid, test::rectangleGrid(8000, 11));  // about 16000 cells: some milliseconds to build
    QCOMPARE(window_->openFile(QString::fromStdString(grid)), QString());
    QVERIFY(!view()->scenePending());  // below the default threshold: at once
    checkViewData();
    view()->setBackgroundCells(100);
  }
  void cleanup() { closeWindow(); }

  // A whole-domain result (a smoothing), its undo and its redo: each returns with the previous picture
  // still shown, and the document's arrives later, with the camera where the user put it.
  void aResultItsUndoAndRedoAreBuiltOffTheGuiThread() {
    const std::size_t cells = doc()->domain().mesh.cellCount();
    QVERIFY(cells > 10000 && cells < MeshView::kBackgroundCells && cells >= view()->backgroundCells());
    view()->zoomToBox({0.3, 0.2}, {0.9, 0.6});
    const Camera zoomed = camera();
    const int builds = view()->backgroundBuilds();
    for (int step = 0; step < 3; ++step) {
      vtkPolyData* before = view()->meshData();
      const vtkMTimeType time = before->GetMTime();
      QSignalSpy ready(view(), &MeshView::sceneReady);
      if (step == 0) {
        QVERIFY(window_->startSmoothing());
        window_->job()->waitForOutcome();  // the result is in the document: the picture is not
      } else if (step == 1) {
        doc()->undoStack()->undo();
      } else {
        doc()->undoStack()->redo();
      }
      QVERIFY(view()->scenePending());
      QCOMPARE(ready.count(), 0);
      QCOMPARE(view()->meshData(), before);  // the previous picture, untouched
      QCOMPARE(before->GetMTime(), time);
      QTRY_VERIFY_WITH_TIMEOUT(ready.count() > 0, 30000);  // the picture arrives
      QVERIFY(!view()->scenePending());
      QCOMPARE(ready.count(), 1);
      QVERIFY(view()->meshData() != before);
      checkViewData();
      QVERIFY(camera() == zoomed);
      QCOMPARE(view()->backgroundBuilds(), builds + step + 1);
    }
  }

  // A colour change is built off the GUI thread too; a newer one supersedes it (one picture arrives, the
  // newer's), and so does a document change over a pending colour.
  void colourChangesAreBuiltOffTheGuiThreadTheNewestWins() {
    const ColourBy minAngle = ColourBy::byQuality(CellMeasure::MinAngle);
    const ColourBy maxAngle = ColourBy::byQuality(CellMeasure::MaxAngle);
    QSignalSpy ready(view(), &MeshView::sceneReady);
    view()->setColourBy(minAngle);
    QVERIFY(view()->scenePending());
    QVERIFY(!view()->field());  // still the uniform picture
    view()->setColourBy(maxAngle);
    QTRY_VERIFY_WITH_TIMEOUT(ready.count() > 0, 30000);  // the picture arrives
    QVERIFY(!view()->scenePending());
    view()->waitForScene();  // anything still queued is delivered now
    QCOMPARE(ready.count(), 1);
    checkCellField(maxAngle);
    checkViewData();
    // Colour, then undo the document at once: the undone mesh's picture arrives, in the new colour.
    QVERIFY(window_->startSmoothing());
    window_->job()->waitForOutcome();
    view()->waitForScene();
    ready.clear();
    view()->setColourBy(minAngle);
    doc()->undoStack()->undo();
    QTRY_VERIFY_WITH_TIMEOUT(ready.count() > 0, 30000);  // the picture arrives
    QVERIFY(!view()->scenePending());
    view()->waitForScene();
    QCOMPARE(ready.count(), 1);
    checkViewData();
    checkCellField(minAngle);
  }

  // A refused edit during a build (the document's aboutToChange, then no change) loses no picture: it
  // arrives with the events alone, with no waitForScene.
  void aRefusedEditDuringABuildLosesNoPicture() {
    QSignalSpy ready(view(), &MeshView::sceneReady);
    const ColourBy area = ColourBy::byQuality(CellMeasure::Area);
    view()->setColourBy(area);
    QVERIFY(view()->scenePending());
    const EditResult refused = window_->editing()->controller()->insertVertex({-5.0, -5.0});
    QVERIFY(!refused.ok());
    QTRY_VERIFY_WITH_TIMEOUT(ready.count() > 0, 30000);  // the picture arrives
    QVERIFY(!view()->scenePending());
    checkCellField(area);
    checkViewData();
  }

  // A screenshot waits for the document's picture (and its full detail), without running the event loop.
  void aScreenshotShowsTheDocumentsPicture() {
    view()->setColourBy(ColourBy::byQuality(CellMeasure::MinAngle));
    QVERIFY(view()->scenePending());
    view()->waitForScene(true);
    QVERIFY(!view()->scenePending());
    QVERIFY(!view()->lodShown());
    checkCellField(ColourBy::byQuality(CellMeasure::MinAngle));
    const QString png = QString::fromStdString(dir_ + "/view.png");
    view()->setColourBy(ColourBy::uniform());
    QVERIFY(view()->scenePending());
    QCOMPARE(window_->exportPng(png), QString());
    QVERIFY(!view()->scenePending());
    QVERIFY(!view()->field());
    QVERIFY(QImage(png).width() > 0);
    // The window's screenshot (batch mode's --window-screenshot) waits too.
    view()->setColourBy(ColourBy::byQuality(CellMeasure::MaxAngle));
    QVERIFY(view()->scenePending());
    window_->runCommand("window-screenshot", {QString::fromStdString(dir_ + "/window.png")});
    QVERIFY(!view()->scenePending());
    QVERIFY(view()->field());
    QVERIFY(QImage(QString::fromStdString(dir_ + "/window.png")).width() > 0);
  }

  // The gate: a build abandoned before it starts never reads; one reading is waited for; one that has read
  // is let be.
  void theGateStopsAReadingBuildBeforeTheDocumentChanges() {
    {
      SceneGate gate;
      QVERIFY(gate.abandon());
      QVERIFY(!gate.enter());
    }
    {
      SceneGate gate;
      QVERIFY(gate.enter());
      std::atomic<bool> left = false;
      std::thread reader([&] {
        while (!gate.abandoned()) std::this_thread::yield();
        left = true;
        gate.leave();
      });
      QVERIFY(gate.abandon());  // returns only after the reader left
      QVERIFY(left.load());
      reader.join();
    }
    {
      SceneGate gate;
      QVERIFY(gate.enter());
      gate.leave();
      QVERIFY(!gate.abandon());
      QVERIFY(!gate.abandoned());
    }
  }
};

int main(int argc, char** argv) { return test::runStudioTest<SceneBuildTest>(argc, argv); }

#include "SceneBuildTest.moc"
