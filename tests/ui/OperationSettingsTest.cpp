// Each operation's settings live in the window's OperationSettings (issue 17 item 7, issue 16's design),
// proven with real events on real windows under Xvfb (and their JSON on its own): what is typed into a panel
// is the settings, a command's arguments become them and the panel shows them, they come back at the next
// start (QSettings), and after a crash Restore brings them back from the autosave, so "Adapt again" there
// gives exactly the mesh the session that did not crash gets.
#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <array>
#include <functional>
#include <map>
#include <set>

#include "InteractiveSession.h"
#include "MainWindow.h"
#include "model/Autosave.h"
#include "model/EngineJob.h"
#include "model/OperationSettings.h"
#include "panels/AdaptPanel.h"
#include "panels/ConsolePanel.h"
#include "panels/RecoveryPrompt.h"
#include "panels/SmoothingPanel.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

using Corner = std::pair<double, double>;
using Cell = std::array<Corner, 3>;

// The mesh as the user sees it, whatever its numbering: its cells as sets of corners, its vertices and the
// solution at each.
struct MeshPicture {
  std::set<Cell> cells;
  std::set<Corner> vertices;
  std::map<Corner, Conserved> values;
  std::size_t vertexCount = 0;
};

MeshPicture picture(const DocumentView& snapshot) {
  MeshPicture p;
  const Mesh& mesh = *snapshot.mesh;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    Cell cell;
    for (int i = 0; i < 3; ++i) {
      const Point2& q = mesh.point(mesh.triangle(t).v[i]);
      cell[i] = {q.x, q.y};
      p.vertices.insert(cell[i]);
      if (snapshot.solution) p.values[cell[i]] = snapshot.solution->values[mesh.triangle(t).v[i]];
    }
    std::sort(cell.begin(), cell.end());
    p.cells.insert(cell);
  }
  p.vertexCount = mesh.vertexCount();
  return p;
}

// Types `text` into a number box as a user does: a click into it, Ctrl+A, the text, Enter.
void typeInto(QAbstractSpinBox* box, const QString& text) {
  QVERIFY(box);
  QVERIFY(box->isVisible());
  QTest::mouseClick(box, Qt::LeftButton, {}, QPoint(8, box->height() / 2));
  QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(box, text);
  QTest::keyClick(box, Qt::Key_Return);
}

QString decimal(const char* text) { return QString(text).replace('.', QLocale().decimalPoint()); }

void clickButton(QWidget* panel, const char* name) {
  auto* button = panel->findChild<QPushButton*>(name);
  QVERIFY2(button && button->isEnabled(), name);
  QTest::mouseClick(button, Qt::LeftButton);
}

// Clicks the button named `buttonName` of the next question box, once it is up.
void clickInNextModal(const QString& buttonName) {
  auto attempt = std::make_shared<std::function<void()>>();
  *attempt = [buttonName, weak = std::weak_ptr<std::function<void()>>(attempt)] {
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
      auto* button = box->findChild<QAbstractButton*>(buttonName);
      QVERIFY2(button, qPrintable(buttonName));
      QTest::mouseClick(button, Qt::LeftButton);
      return;
    }
    if (auto again = weak.lock()) QTimer::singleShot(20, [again] { (*again)(); });
  };
  QTimer::singleShot(0, [attempt] { (*attempt)(); });
}

}  // namespace

class OperationSettingsTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> newWindow() {
    auto window = std::make_unique<MainWindow>();
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
    return window;
  }

  // The Case 4 channel grid and its solution, the Adapt panel's tab in front.
  void openChannel(MainWindow& window) {
    QCOMPARE(window.openFile(QString::fromStdString(test::sourcePath("examples/case4/channel.grid"))),
             QString());
    QCOMPARE(window.openSolution(QString::fromStdString(test::sourcePath("examples/case4/channel.soln"))),
             QString());
    window.findChild<QDockWidget*>("adaptDock")->raise();
    QTRY_VERIFY(window.adaptPanel()->isVisible());
  }

  void waitForTheJob(MainWindow& window) {
    QVERIFY(window.job()->isRunning());
    window.job()->waitForOutcome();
    QVERIFY(!window.job()->isRunning());
  }

 private slots:
  void init() { QSettings().clear(); }

  void theSettingsTravelAsJson() {
    OperationSettings settings;
    TriangulateSettings t;
    t.criterion = SwapCriterion::MinMax;
    t.order = InsertionOrder::File;
    RefineSettings r;
    r.measure = ShapeMeasure::MinAngle;
    r.target = 25.5;
    r.maxCells = 123456;
    r.straightBoundary = true;
    r.curveBoundary = {CurveBoundary::Straight, CurveBoundary::Smooth, CurveBoundary::Auto};
    r.cornerAngle = 42.0;
    AdaptSettings a;
    a.measure = 9;
    a.power = 0.2;
    a.maxError = 1e-5;
    a.smoothAfter = true;
    a.smoothIterations = 7;
    PartitionSettings p;
    p.dimension = 5;
    p.method = PartitionMethod::Spectral;
    p.balance = PartitionBalance::Edges;
    p.refineCut = true;
    p.beta = 0.5;
    settings.setTriangulate(t);
    settings.setRefine(r);
    settings.setSmooth({0.25, 9});
    settings.setAdapt(a);
    settings.setPartition(p);
    OperationSettings back;
    QSignalSpy changed(&back, &OperationSettings::changed);
    back.setFromJson(settings.toJson());
    QCOMPARE(changed.count(), 5);  // each operation once
    QVERIFY(back.triangulate() == t);
    QVERIFY(back.refine() == r);
    QVERIFY(back.smooth() == (SmoothSettings{0.25, 9}));
    QVERIFY(back.adapt() == a);
    QVERIFY(back.partition() == p);
    back.setFromJson(settings.toJson());
    QCOMPARE(changed.count(), 5);  // the same again changes nothing
    // What is missing is the default; what is out of range, clamped; an unknown word, the default.
    back.setFromJson(QJsonObject{{"adapt", QJsonObject{{"power", 3.0}, {"measure", 0}}},
                                 {"partition", QJsonObject{{"type", "unknown"}, {"dimension", 99}}}});
    QCOMPARE(back.adapt().power, 1.0);
    QCOMPARE(back.adapt().measure, 1);
    QCOMPARE(back.adapt().maxCells, AdaptSettings{}.maxCells);
    QVERIFY(back.partition().method == PartitionMethod::CoordinateBisection);
    QCOMPARE(back.partition().dimension, kMaxPartitionDimension);
    QVERIFY(back.triangulate() == TriangulateSettings{});
  }

  void aPanelEditIsTheSettingsAndACommandsArgumentsBecomeThem() {
    auto window = newWindow();
    QVERIFY(window);
    openChannel(*window);
    AdaptPanel* panel = window->adaptPanel();
    auto* power = panel->findChild<QDoubleSpinBox*>("power");
    typeInto(power, decimal("0.2"));
    QCOMPARE(window->operationSettings()->adapt().power, 0.2);
    auto* smooth = panel->findChild<QCheckBox*>("adaptSmooth");
    QTest::mouseClick(smooth, Qt::LeftButton, {}, QPoint(6, smooth->height() / 2));
    QVERIFY(window->operationSettings()->adapt().smoothAfter);

    // A command's arguments: the settings, and the panel shows them.
    QLineEdit* line = window->consolePanel()->input();
    QTest::mouseClick(line, Qt::LeftButton);
    QTest::keyClicks(line, "adapt 5 power 0.35 max-cells 3000");
    QTest::keyClick(line, Qt::Key_Return);
    waitForTheJob(*window);
    const AdaptSettings& adapt = window->operationSettings()->adapt();
    QCOMPARE(adapt.measure, 5);
    QCOMPARE(adapt.power, 0.35);
    QCOMPARE(adapt.maxCells, std::size_t(3000));
    QVERIFY(adapt.smoothAfter);  // not given: kept
    QCOMPARE(power->value(), 0.35);
    QCOMPARE(panel->findChild<QSpinBox*>("adaptMaxCells")->value(), 3000);
    // Adapt again grows the limit in the settings, and the panel follows.
    clickButton(panel, "adaptAgain");
    waitForTheJob(*window);
    QVERIFY(window->operationSettings()->adapt().maxCells > 3000);
    QCOMPARE(std::size_t(panel->findChild<QSpinBox*>("adaptMaxCells")->value()),
             window->operationSettings()->adapt().maxCells);
  }

  void theSettingsComeBackAtTheNextStart() {
    {
      auto window = std::make_unique<MainWindow>();
      InteractiveSession session(*window);
      window->show();
      QVERIFY(QTest::qWaitForWindowExposed(window.get()));
      window->findChild<QDockWidget*>("smoothingDock")->raise();
      QTRY_VERIFY(window->smoothingPanel()->isVisible());
      typeInto(window->smoothingPanel()->findChild<QDoubleSpinBox*>("smoothCoefficient"), decimal("0.7"));
      typeInto(window->smoothingPanel()->findChild<QSpinBox*>("smoothIterations"), "5");
      QCOMPARE(window->operationSettings()->smooth().coefficient, 0.7);
      QTimer::singleShot(0, qApp, &QApplication::quit);
      QCOMPARE(session.run(), 0);  // a clean end stores them
    }
    auto window = std::make_unique<MainWindow>();
    QCOMPARE(window->operationSettings()->smooth().coefficient, 0.5);  // a window alone has the defaults
    InteractiveSession session(*window);                               // a session, the stored ones
    QCOMPARE(window->operationSettings()->smooth().coefficient, 0.7);
    QCOMPARE(window->operationSettings()->smooth().iterations, 5);
    QCOMPARE(window->smoothingPanel()->findChild<QDoubleSpinBox*>("smoothCoefficient")->value(), 0.7);
    QCOMPARE(window->smoothingPanel()->findChild<QSpinBox*>("smoothIterations")->value(), 5);
  }

  void adaptAgainAfterARestoreIsTheSessionsOwnNextCycle() {
    QTemporaryDir root;
    QVERIFY(root.isValid());
    MeshPicture uncrashed;
    {
      auto window = newWindow();
      QVERIFY(window);
      openChannel(*window);
      AdaptPanel* panel = window->adaptPanel();
      typeInto(panel->findChild<QDoubleSpinBox*>("power"), decimal("0.2"));
      typeInto(panel->findChild<QSpinBox*>("adaptMaxCells"), "8000");
      clickButton(panel, "adapt");
      waitForTheJob(*window);
      // The autosave writes the adapted mesh and the settings it was made with.
      Autosave autosave(window->document(), root.path());
      autosave.keepSettings(window->operationSettings());
      QSignalSpy written(&autosave, &Autosave::written);
      QVERIFY(autosave.saveNow());
      autosave.waitForWrite();
      QCOMPARE(written.count(), 1);
      // Had it not crashed, the session's next cycle would be this one.
      clickButton(panel, "adaptAgain");
      waitForTheJob(*window);
      uncrashed = picture(window->document()->view());
      // Then it goes without endSession, as a crash would: the recovery stays.
    }
    auto window = newWindow();
    QVERIFY(window);
    clickInNextModal("restoreButton");
    QCOMPARE(offerRecovery(*window, root.path()), RecoveryChoice::Restored);
    const AdaptSettings& restored = window->operationSettings()->adapt();
    QCOMPARE(restored.power, 0.2);
    QCOMPARE(restored.maxCells, std::size_t(8000));
    window->findChild<QDockWidget*>("adaptDock")->raise();
    QTRY_VERIFY(window->adaptPanel()->isVisible());
    QCOMPARE(window->adaptPanel()->findChild<QDoubleSpinBox*>("power")->value(), 0.2);
    QCOMPARE(window->adaptPanel()->findChild<QSpinBox*>("adaptMaxCells")->value(), 8000);

    clickButton(window->adaptPanel(), "adaptAgain");
    waitForTheJob(*window);
    const MeshPicture after = picture(window->document()->view());
    qInfo() << "the next cycle:" << after.vertexCount << "vertices," << after.cells.size() << "cells";
    QCOMPARE(after.vertexCount, uncrashed.vertexCount);
    QCOMPARE(after.cells.size(), uncrashed.cells.size());
    QVERIFY(after.vertices == uncrashed.vertices);
    QVERIFY(after.cells == uncrashed.cells);
    QVERIFY(after.values == uncrashed.values);
  }
};

int main(int argc, char** argv) {
  return test::runStudioTest<OperationSettingsTest>(
      argc, argv, [] { QApplication::setApplicationName("HARLEY Studio"); });
}

#include "OperationSettingsTest.moc"
