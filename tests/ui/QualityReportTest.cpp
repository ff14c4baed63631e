// The Quality panel's report on a real window under Xvfb (issue 17): the count of cells below the value,
// the worst cells listed (checked against the cells' own measures), "Go to worst cell" and a click on a
// listed cell centring the view and outlining the cell, the worst outlined in the view, the histogram's
// axis on a log scale for aspect ratios, and the CSV export from the panel's button, each through its
// command (go-to-worst, go-to-cell, mark-worst, export-quality).
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "MainWindow.h"
#include "commands/CommandRegistry.h"
#include "model/DisplaySettings.h"
#include "model/QualityReport.h"
#include "panels/HistogramWidget.h"
#include "panels/LogPanel.h"
#include "panels/QualityPanel.h"
#include "render/MeshView.h"
#include "support/FileDialogAnswer.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

class QualityReportTest : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window_;
  std::string dir_;

  QualityPanel* panel() { return window_->qualityPanel(); }
  template <class W>
  W* widget(const char* name) {
    W* w = panel()->findChild<W*>(name);
    if (!w) qFatal("no widget %s", name);
    return w;
  }
  const Mesh& mesh() { return window_->document()->domain().mesh; }
  // The cellSlotsNow of the cells in cell order (the exported grid's numbering).
  std::vector<TriangleId> cellSlots() {
    std::vector<TriangleId> s;
    for (TriangleId t = 0; t < mesh().triangleSlotCount(); ++t)
      if (mesh().isCell(t)) s.push_back(t);
    return s;
  }
  Point2 centroid(TriangleId slot) {
    const Triangle& T = mesh().triangle(slot);
    Point2 c{0, 0};
    for (VertexId v : T.v) c.x += mesh().point(v).x / 3, c.y += mesh().point(v).y / 3;
    return c;
  }
  void verifyCentredOn(TriangleId slot) {
    QCOMPARE(window_->view()->pickedCell(), std::optional<TriangleId>(slot));
    const MeshView::ModelWindow w = window_->view()->modelWindow();
    const Point2 c = centroid(slot);
    QVERIFY2(
        std::abs(w.centre.x - c.x) < 1e-6 * w.halfHeight + 1e-12 &&
            std::abs(w.centre.y - c.y) < 1e-6 * w.halfHeight + 1e-12,
        qPrintable(
            QStringLiteral("centre %1 %2, cell %3 %4").arg(w.centre.x).arg(w.centre.y).arg(c.x).arg(c.y)));
  }

 private slots:
  void initTestCase() { dir_ = test::scratchDirectory("quality-report"); }

  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->setBatchMode(true);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(
        window_->runCommandToEnd("open", {QString::fromStdString(test::sourcePath("examples/case2.input"))}));
    QVERIFY(window_->runCommandToEnd("triangulate", {"maxmin"}));
  }

  void cleanup() { window_.reset(); }

  void countsAndListsTheWorstCells() {
    const std::vector<double> angles = cellMeasure(mesh(), CellMeasure::MinAngle);
    const std::size_t below =
        std::size_t(std::count_if(angles.begin(), angles.end(), [](double a) { return a < 30; }));
    QVERIFY(widget<QLabel>("belowCount")->text().startsWith(QString::number(below) + " cells"));
    // A new value counts again.
    auto* value = widget<QLineEdit>("thresholdValue");
    value->setFocus();
    value->selectAll();
    QTest::keyClicks(value, "20");
    QTest::keyClick(value, Qt::Key_Return);
    const std::size_t below20 =
        std::size_t(std::count_if(angles.begin(), angles.end(), [](double a) { return a < 20; }));
    QVERIFY2(widget<QLabel>("belowCount")->text().startsWith(QString::number(below20) + " cells"),
             qPrintable(widget<QLabel>("belowCount")->text()));
    // The list: the 10 smallest minimum angles, smallest first.
    auto* list = widget<QListWidget>("worstCells");
    QCOMPARE(list->count(), int(QualityPanel::kWorstCells));
    std::vector<double> sorted = angles;
    std::sort(sorted.begin(), sorted.end());
    for (int k = 0; k < list->count(); ++k) {
      const std::size_t cell = list->item(k)->data(Qt::UserRole).toULongLong();
      QCOMPARE(angles[cell - 1], sorted[std::size_t(k)]);
    }
  }

  void goesToTheWorstCellAndToAListedOne() {
    QSignalSpy finished(window_->commands(), &CommandRegistry::commandFinished);
    QTest::mouseClick(widget<QPushButton>("goToWorst"), Qt::LeftButton);
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toString(), QString("go-to-worst"));
    const std::vector<double> angles = cellMeasure(mesh(), CellMeasure::MinAngle);
    const std::size_t worst = std::size_t(std::min_element(angles.begin(), angles.end()) - angles.begin());
    const std::vector<TriangleId> cellSlotsNow = cellSlots();
    verifyCentredOn(cellSlotsNow[worst]);
    // A click on the third listed cell goes there (go-to-cell N).
    auto* list = widget<QListWidget>("worstCells");
    QListWidgetItem* third = list->item(2);
    const std::size_t cell = third->data(Qt::UserRole).toULongLong();
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(third).center());
    QCOMPARE(finished.last().at(0).toString(), QString("go-to-cell %1").arg(cell));
    verifyCentredOn(cellSlotsNow[cell - 1]);
  }

  // The quality commands read the panel's measure and value from the display settings, which the panel
  // writes when the user changes them and shows when they are set: the Aspect ratio chosen and a value
  // typed, go-to-worst goes to the largest aspect ratio; the settings set to minimum angles below 25, the
  // panel shows them and export-quality counts the cells below 25 degrees.
  void theCommandsReadTheDisplaySettings() {
    auto* measure = widget<QComboBox>("histogramMeasure");
    const int target = measure->findData(int(CellMeasure::AspectRatio));
    measure->setFocus();
    while (measure->currentIndex() != target) QTest::keyClick(measure, Qt::Key_Down);
    auto* value = widget<QLineEdit>("thresholdValue");
    value->setFocus();
    value->selectAll();
    QTest::keyClicks(value, "1.8");
    QTest::keyClick(value, Qt::Key_Return);
    const QualityChoice chosen = window_->displaySettings()->quality();
    QCOMPARE(chosen.measure, CellMeasure::AspectRatio);
    QCOMPARE(chosen.below, 1.8);
    QVERIFY(!chosen.thresholdOn);
    const std::vector<double> ratios = cellMeasure(mesh(), CellMeasure::AspectRatio);
    const std::size_t worst = std::size_t(std::max_element(ratios.begin(), ratios.end()) - ratios.begin());
    QVERIFY(window_->runCommandToEnd("go-to-worst"));
    const QString log = window_->logPanel()->text();
    QVERIFY2(log.contains(QString("go-to-worst: Cell %1: %2 ")
                              .arg(worst + 1)
                              .arg(QString::fromUtf8(cellMeasureName(CellMeasure::AspectRatio)))),
             qPrintable(log));
    verifyCentredOn(cellSlots()[worst]);

    window_->displaySettings()->setQuality({CellMeasure::MinAngle, 25.0, true});
    QCOMPARE(panel()->measure(), CellMeasure::MinAngle);
    QCOMPARE(value->text(), QString("25"));
    QVERIFY(widget<QCheckBox>("threshold")->isChecked());
    const std::vector<double> angles = cellMeasure(mesh(), CellMeasure::MinAngle);
    const std::size_t below =
        std::size_t(std::count_if(angles.begin(), angles.end(), [](double a) { return a < 25; }));
    const QString csv = QString::fromStdString(dir_ + "/settings.csv");
    QVERIFY(window_->runCommandToEnd("export-quality", {csv}));
    const QString text = QString::fromStdString(test::readFile(csv.toStdString()));
    QVERIFY2(text.contains(QString("below,,,25,%1,,").arg(below)), qPrintable(text.left(400)));
    QCOMPARE(window_->displaySettings()->quality(), (QualityChoice{CellMeasure::MinAngle, 25.0, true}));
  }

  void outlinesTheWorstInTheView() {
    QCOMPARE(window_->view()->markedCellCount(), std::size_t(0));
    QTest::mouseClick(widget<QCheckBox>("markWorst"), Qt::LeftButton);
    QCOMPARE(window_->view()->markedCellCount(), QualityPanel::kWorstCells);
    // A new mesh keeps the outlines on, for its own worst cells.
    QVERIFY(window_->runCommandToEnd("smooth", {"0.5", "2"}));
    QCOMPARE(window_->view()->markedCellCount(), QualityPanel::kWorstCells);
    QTest::mouseClick(widget<QCheckBox>("markWorst"), Qt::LeftButton);
    QCOMPARE(window_->view()->markedCellCount(), std::size_t(0));
  }

  void histogramHasALogAxisForAspectRatios() {
    const HistogramWidget* h = panel()->histogram();
    QVERIFY(!h->axisTitle().isEmpty());
    QVERIFY(!h->axisTitle().contains("log"));
    auto* measure = widget<QComboBox>("histogramMeasure");
    measure->setFocus();
    QTest::keyClick(measure, Qt::Key_Down);
    QTest::keyClick(measure, Qt::Key_Down);  // aspect ratio
    QCOMPARE(panel()->measure(), CellMeasure::AspectRatio);
    QVERIFY(h->axisTitle().contains("log scale"));
    std::size_t total = 0;
    for (std::size_t c : h->counts()) total += c;
    QCOMPARE(total, mesh().cellCount());
    const MeasureHistogram& bins = panel()->report().histogram;
    QVERIFY(bins.logScale);
    QCOMPARE(bins.edges.front(), 1.0);
    const double ratio = bins.edges[1] / bins.edges[0];
    for (std::size_t k = 1; k + 1 < bins.edges.size(); ++k)
      QVERIFY(std::abs(bins.edges[k + 1] / bins.edges[k] - ratio) < 1e-9 * ratio);
  }

  void exportsTheReportAsCsv() {
    const QString path = QString::fromStdString(dir_ + "/report.csv");
    QFile::remove(path);
    test::answerNextFileDialog(path);
    QTest::mouseClick(widget<QPushButton>("exportQuality"), Qt::LeftButton);
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly | QIODevice::Text));
    const QStringList lines = QString::fromUtf8(file.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.first(), QString("kind,number,lower,upper,count,cell,value"));
    std::size_t binned = 0;
    int bins = 0, worst = 0;
    for (const QString& line : lines.mid(1)) {
      const QStringList f = line.split(',');
      QCOMPARE(f.size(), 7);
      if (f[0] == "bin") ++bins, binned += f[4].toULongLong();
      if (f[0] == "worst") {
        ++worst;
        QCOMPARE(f[5].toULongLong(), panel()->report().worst[std::size_t(worst - 1)].cell);
      }
    }
    QCOMPARE(bins, 10);
    QCOMPARE(binned, mesh().cellCount());
    QCOMPARE(worst, int(QualityPanel::kWorstCells));
    QVERIFY(lines[1].startsWith("below,,,30,"));
  }
};

int main(int argc, char** argv) { return harley::test::runStudioTest<QualityReportTest>(argc, argv); }
#include "QualityReportTest.moc"
