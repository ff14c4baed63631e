// The studio's partitioning (manual Case 5) on a real window under Xvfb: the Partition panel runs every
// method and its table and totals are what the test counts itself from the parts; neighbouring parts are
// coloured apart; part boundaries and the communication graph; the Fiedler view of a chosen bisection with
// its contour lines dashed below the median; undo restores the previous parts and a mesh change drops them;
// Cancel keeps the document; the exports; the batch mode's screenshot. Every mesh is made here by the engine.
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPUnstructuredGridReader.h>

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QtTest>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "BatchRun.h"
#include "MainWindow.h"
#include "io/GridFile.h"
#include "model/EngineJob.h"
#include "model/PartitionState.h"
#include "panels/DisplayPanel.h"
#include "panels/LogPanel.h"
#include "panels/PartitionPanel.h"
#include "render/MeshView.h"
#include "render/PartitionOverlay.h"
#include "support/SameMesh.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

// The rectangle [0,2] x [0,1] with `interior` random points, triangulated by the engine, as a grid file.
std::string makeGrid(const std::string& dir, std::size_t interior = 200) {
  const std::string path = dir + "/square.grid";
  writeGridFile(path, test::rectangleGrid(interior, 31));
  return path;
}

// What the test knows of a partition, counted from the mesh and the part of every cell slot alone.
struct Counted {
  std::uint32_t parts = 0;
  std::size_t cut = 0;  // edges between cells of two parts
  std::vector<std::uint32_t> cells, interfaceVertices;
  std::set<std::pair<std::uint32_t, std::uint32_t>> adjacent;  // parts sharing a vertex, a < b
  std::size_t boundaryEdges = 0;
};

Counted count(const Mesh& mesh, const std::vector<std::uint32_t>& partOfSlot, std::uint32_t parts) {
  Counted c;
  c.parts = parts;
  c.cells.assign(parts, 0);
  c.interfaceVertices.assign(parts, 0);
  std::vector<std::set<std::uint32_t>> partsAt(mesh.vertexCount());
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    const std::uint32_t p = partOfSlot[t];
    ++c.cells[p];
    const Triangle& T = mesh.triangle(t);
    for (const VertexId v : T.v) partsAt[v].insert(p);
    for (const TriangleId u : T.n)
      if (u != kNoId && u > t && mesh.isCell(u) && partOfSlot[u] != p) ++c.cut;
  }
  c.boundaryEdges = c.cut;
  for (const std::set<std::uint32_t>& at : partsAt) {
    if (at.size() > 1)
      for (const std::uint32_t p : at) ++c.interfaceVertices[p];
    for (const std::uint32_t a : at)
      for (const std::uint32_t b : at)
        if (a < b) c.adjacent.insert({a, b});
  }
  return c;
}

// Colours that cover at least `share` of the image's pixels.
int dominantColours(const QImage& image, double share) {
  std::map<QRgb, std::size_t> n;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) ++n[image.pixel(x, y)];
  int k = 0;
  for (const auto& [colour, pixels] : n) k += double(pixels) >= share * image.width() * image.height();
  return k;
}

}  // namespace

class PartitionStudioTest : public QObject, test::StudioWindowFixture {
  Q_OBJECT

 private:
  PartitionPanel* panel() { return window_->partitionPanel(); }
  template <class T>
  T* widget(const char* name) {
    T* w = panel()->findChild<T*>(name);
    if (!w) qFatal("no widget %s in the Partition panel", name);
    return w;
  }
  // Sets the panel's controls as a user would and presses Partition.
  void partitionByPanel(int dimension, PartitionMethod method, bool refineCut = false) {
    auto* dim = widget<QSpinBox>("partitionDimension");
    dim->setFocus();
    dim->selectAll();
    QTest::keyClicks(dim, QString::number(dimension));
    QCOMPARE(dim->value(), dimension);
    auto* type = widget<QComboBox>("partitionType");
    type->setCurrentIndex(type->findData(int(method)));
    auto* refine = widget<QCheckBox>("refineCut");
    if (refine->isChecked() != refineCut) QTest::mouseClick(refine, Qt::LeftButton);
    QTest::mouseClick(widget<QPushButton>("partitionRun"), Qt::LeftButton);
    window_->job()->waitForOutcome();
    QTest::qWait(20);
    QVERIFY(window_->document()->state().partition != nullptr);
  }
  QString total(const char* name) { return widget<QLabel>(name)->text(); }

 private slots:
  void init() { QVERIFY(openWindow()); }
  void cleanup() { closeWindow(); }

  void thePanelRunsEveryMethodAndItsTotalsAreTheParts() {
    QCOMPARE(window_->openFile(QString::fromStdString(makeGrid(dir_))), QString());
    const Mesh mesh = window_->document()->domain().mesh;
    for (const PartitionMethod method : {PartitionMethod::CoordinateBisection, PartitionMethod::CuthillMcKee,
                                         PartitionMethod::Spectral, PartitionMethod::Metis}) {
      for (const bool refine : {false, true}) {
        if (method == PartitionMethod::Metis && refine) continue;
        partitionByPanel(3, method, refine);
        const DocumentView m = window_->document()->view();
        QVERIFY(test::sameMesh(*m.mesh, mesh));  // partitioning changes no cells
        const PartitionState& s = *m.partition;
        QCOMPARE(s.request.method, method);
        QCOMPARE(s.result.partCount, 8u);
        // Every cell in exactly one part, as the test counts it from the slots.
        for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
          QVERIFY(mesh.isCell(t) ? s.partOfSlot[t] < 8u : s.partOfSlot[t] == kNoId);
        const Counted c = count(mesh, s.partOfSlot, 8);
        QCOMPARE(total("partitionCut"), QString::number(c.cut));
        const std::uint32_t largest = *std::max_element(c.cells.begin(), c.cells.end());
        const double imbalance = double(largest) / (double(mesh.cellCount()) / 8.0);
        QCOMPARE(total("partitionImbalance"), QString::number(imbalance, 'f', 4));
        QVERIFY(imbalance < 1.2);
        std::vector<std::uint32_t> degree(8, 0);
        for (const auto& [a, b] : c.adjacent) ++degree[a], ++degree[b];
        const std::uint32_t maxDegree = *std::max_element(degree.begin(), degree.end());
        QCOMPARE(total("partitionMaxDegree"), QString::number(maxDegree));
        const int colours = total("partitionColours").toInt();
        QVERIFY(colours >= int(maxDegree) && colours <= int(maxDegree) + 1);
        // The cost with the panel's alpha and beta: per cycle alpha + beta x its longest message.
        double cost = 0;
        for (std::uint32_t k = 0; k < s.communication.cycleCount; ++k) {
          std::uint32_t longest = 0;
          for (const Exchange& e : s.communication.exchanges)
            if (e.cycle == k) longest = std::max(longest, e.sharedVertices);
          cost += panel()->alpha() + panel()->beta() * longest;
        }
        QCOMPARE(total("partitionCost"), QString::number(cost, 'g', 6));
        // The table: a row per part.
        auto* table = widget<QTableWidget>("partitionTable");
        QCOMPARE(table->rowCount(), 8);
        for (int p = 0; p < 8; ++p) {
          QCOMPARE(table->item(p, 1)->text(), QString::number(c.cells[p]));
          QCOMPARE(table->item(p, 2)->text(), QString::number(c.interfaceVertices[p]));
          QStringList neighbours;
          for (const auto& [a, b] : c.adjacent)
            if (a == std::uint32_t(p) || b == std::uint32_t(p))
              neighbours << QString::number(a == std::uint32_t(p) ? b : a);
          QCOMPARE(table->item(p, 3)->text(), neighbours.join(' '));
          QCOMPARE(table->item(p, 4)->text().split(' ', Qt::SkipEmptyParts).size(), neighbours.size());
        }
      }
    }
    // Balanced by edges: a cell weighs 2 per boundary edge and 1 per interior edge (each edge shared by the
    // cells beside it, in half edges); the imbalance is the heaviest part's weight over the average.
    auto* balance = widget<QComboBox>("partitionBalance");
    balance->setCurrentIndex(balance->findData(int(PartitionBalance::Edges)));
    partitionByPanel(2, PartitionMethod::CoordinateBisection);
    {
      const PartitionState& s = *window_->document()->state().partition;
      QCOMPARE(s.request.balance, PartitionBalance::Edges);
      std::vector<double> weight(4, 0.0);
      double all = 0;
      for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
        if (!mesh.isCell(t)) continue;
        double w = 0;
        for (const TriangleId u : mesh.triangle(t).n) w += u != kNoId && mesh.isCell(u) ? 1 : 2;
        weight[s.partOfSlot[t]] += w;
        all += w;
      }
      const double imbalance = *std::max_element(weight.begin(), weight.end()) / (all / 4);
      QCOMPARE(total("partitionImbalance"), QString::number(imbalance, 'f', 4));
    }

    // An impossible request is refused with the reason, and the document keeps its parts.
    const auto before = window_->document()->state().partition;
    PartitionRequest tooMany;
    tooMany.dimension = 12;
    QVERIFY(!window_->startPartition(tooMany));
    QCOMPARE(window_->document()->state().partition, before);
    QVERIFY2(window_->logPanel()->text().contains(" into 4096 parts (dimension of coloring 12): choose a "
                                                  "smaller dimension."),
             qPrintable(window_->logPanel()->text()));
    // A dimension out of range says its range, and no smaller dimension is asked for.
    PartitionRequest negative;
    negative.dimension = -1;
    QVERIFY(!window_->startPartition(negative));
    QCOMPARE(window_->document()->state().partition, before);
    const QString log = window_->logPanel()->text();
    const QString said = "the dimension of coloring is a whole number from 0 to 12, not -1";
    QVERIFY2(log.contains(said), qPrintable(log));
    QVERIFY2(!log.contains(said + ": choose"), qPrintable(log));
  }

  void neighbouringPartsNeverShareAColour() {
    QCOMPARE(window_->openFile(QString::fromStdString(makeGrid(dir_, 400))), QString());
    partitionByPanel(4, PartitionMethod::CoordinateBisection);
    QTest::mouseClick(widget<QPushButton>("showParts"), Qt::LeftButton);
    MeshView* view = window_->view();
    QCOMPARE(view->colourArrayName(), QString("part"));
    const DocumentView m = window_->document()->view();
    const Counted c = count(*m.mesh, m.partition->partOfSlot, 16);
    QVERIFY(c.adjacent.size() > 16);
    const MeshField& field = *view->field();
    QVERIFY(field.categorical);
    QCOMPARE(field.categoryColours.size(), std::size_t(16));
    for (const auto& [a, b] : c.adjacent)
      QVERIFY2(field.categoryColours[a] != field.categoryColours[b],
               qPrintable(QString("parts %1 and %2 alike").arg(a).arg(b)));
    QTest::qWait(50);
    const QImage image = view->grabImage();
    QVERIFY(dominantColours(image, 0.01) >= 4);

    // Part boundaries: every edge between two parts, switched off and on by its check box.
    PartitionOverlay* overlay = window_->partitionOverlay();
    QCOMPARE(overlay->boundarySegmentCount(), (long long)c.boundaryEdges);
    QTest::mouseClick(widget<QCheckBox>("partBoundaries"), Qt::LeftButton);
    QCOMPARE(overlay->boundarySegmentCount(), 0LL);
    // The communication graph: a line per pair of parts sharing a vertex; a part's lines in distinct colours.
    QCOMPARE(overlay->communicationEdgeCount(), 0LL);
    QTest::mouseClick(widget<QCheckBox>("communicationGraph"), Qt::LeftButton);
    QCOMPARE(overlay->communicationEdgeCount(), (long long)c.adjacent.size());
    const std::vector<Exchange>& exchanges = m.partition->communication.exchanges;
    const auto& colours = overlay->communicationColours();
    QCOMPARE(colours.size(), exchanges.size());
    for (std::size_t i = 0; i < exchanges.size(); ++i) {
      QVERIFY(c.adjacent.count({exchanges[i].a, exchanges[i].b}) == 1);
      for (std::size_t j = i + 1; j < exchanges.size(); ++j) {
        const bool sharePart = exchanges[i].a == exchanges[j].a || exchanges[i].a == exchanges[j].b ||
                               exchanges[i].b == exchanges[j].a || exchanges[i].b == exchanges[j].b;
        if (sharePart) QVERIFY(colours[i] != colours[j]);
      }
    }
    // Each exchange's line is drawn in its cycle's colour: pixels of that colour the picture before lacked.
    const QImage drawn = view->grabImage();
    const auto near = [](const QImage& picture, const std::array<double, 3>& rgb) {
      std::size_t n = 0;
      for (int y = 0; y < picture.height(); ++y)
        for (int x = 0; x < picture.width(); ++x) {
          const QColor p = picture.pixelColor(x, y);
          if (std::abs(p.red() - int(rgb[0] * 255)) <= 8 && std::abs(p.green() - int(rgb[1] * 255)) <= 8 &&
              std::abs(p.blue() - int(rgb[2] * 255)) <= 8)
            ++n;
        }
      return n;
    };
    for (const std::array<double, 3>& rgb : colours) {
      const std::size_t before = near(image, rgb), after = near(drawn, rgb);
      QVERIFY2(after >= before + 20, qPrintable(QString("colour %1 %2 %3: %4 pixels before, %5 after")
                                                    .arg(rgb[0])
                                                    .arg(rgb[1])
                                                    .arg(rgb[2])
                                                    .arg(before)
                                                    .arg(after)));
    }
  }

  void theFiedlerViewShowsTheChosenBisection() {
    QCOMPARE(window_->openFile(QString::fromStdString(makeGrid(dir_))), QString());
    partitionByPanel(2, PartitionMethod::Spectral);
    const DocumentView m = window_->document()->view();
    auto* chooser = widget<QComboBox>("fiedlerBisection");
    QCOMPARE(chooser->count(), 3);  // bisections 0, 1 and 2
    for (const int node : {1, 0}) {
      chooser->setCurrentIndex(chooser->findData(node));
      QTest::mouseClick(widget<QPushButton>("showFiedler"), Qt::LeftButton);
      MeshView* view = window_->view();
      QCOMPARE(view->colourArrayName(), QString("fiedler"));
      const MeshField& field = *view->field();
      QCOMPARE(field.location, MeshField::Location::Point);
      // The vertex values: the mean of the bisection's cell entries round each vertex, counted here.
      const BisectionRecord& b = m.partition->result.bisections[std::size_t(node)];
      std::vector<TriangleId> slotOfCell;
      for (TriangleId t = 0; t < m.mesh->triangleSlotCount(); ++t)
        if (m.mesh->isCell(t)) slotOfCell.push_back(t);
      std::vector<double> sum(m.mesh->vertexCount(), 0.0);
      std::vector<int> n(m.mesh->vertexCount(), 0);
      for (std::size_t k = 0; k < b.fiedlerCells.size(); ++k)
        for (const VertexId v : m.mesh->triangle(slotOfCell[b.fiedlerCells[k]]).v) {
          sum[v] += b.fiedlerVector[k];
          ++n[v];
        }
      int defined = 0;
      for (std::size_t v = 0; v < sum.size(); ++v) {
        if (n[v] == 0) {
          QVERIFY(std::isnan(field.values[v]));
        } else {
          QVERIFY(std::abs(field.values[v] - sum[v] / n[v]) <= 1e-12);
          ++defined;
        }
      }
      QVERIFY(defined > (node == 0 ? 150 : 50));
      QVERIFY(field.dashBelow && *field.dashBelow == b.fiedlerSplit);
      // Contour lines: solid at and above the median split, dashed below it.
      auto* contours = window_->displayPanel()->findChild<QCheckBox*>("contours");
      QVERIFY(contours->isEnabled());
      if (!contours->isChecked()) QTest::mouseClick(contours, Qt::LeftButton);
      QVERIFY(view->contoursOn());
      QVERIFY(!view->solidContourLevels().empty());
      QVERIFY(!view->dashedContourLevels().empty());
      for (const double level : view->solidContourLevels()) QVERIFY(level >= b.fiedlerSplit);
      for (const double level : view->dashedContourLevels()) QVERIFY(level < b.fiedlerSplit);
      QVERIFY(view->dashedContourLineCount() > 0);
      QVERIFY(view->contourLineCount() > view->dashedContourLineCount());
      QVERIFY(view->contourDashCount() > 0);
    }
    // A method without Fiedler vectors offers none.
    partitionByPanel(2, PartitionMethod::CoordinateBisection);
    QCOMPARE(chooser->count(), 0);
    QVERIFY(!widget<QPushButton>("showFiedler")->isEnabled());
    // The Fiedler choice has nothing to show now: the Display panel says Uniform, not a Fiedler vector that
    // is gone, so the new partition is shown by its parts, as after any partitioning of a uniform view.
    QCOMPARE(window_->displayPanel()->colourBy().kind, ColourBy::Kind::Part);
    QCOMPARE(window_->view()->colourArrayName(), QString("part"));
  }

  void undoRestoresThePreviousPartsAndAMeshChangeDropsThem() {
    QCOMPARE(window_->openFile(QString::fromStdString(makeGrid(dir_))), QString());
    const Mesh mesh = window_->document()->domain().mesh;
    partitionByPanel(1, PartitionMethod::CoordinateBisection);
    const auto two = window_->document()->state().partition;
    partitionByPanel(3, PartitionMethod::CuthillMcKee);
    const auto eight = window_->document()->state().partition;
    QVERIFY(two != eight);
    QUndoStack* undo = window_->document()->undoStack();
    undo->undo();
    QCOMPARE(window_->document()->state().partition, two);
    QVERIFY(test::sameMesh(window_->document()->domain().mesh, mesh));
    QCOMPARE(widget<QTableWidget>("partitionTable")->rowCount(), 2);
    QCOMPARE(total("partitionCut"), QString::number(two->result.cut));
    undo->undo();
    QVERIFY(!window_->document()->state().partition);
    QCOMPARE(widget<QTableWidget>("partitionTable")->rowCount(), 0);
    undo->redo();
    undo->redo();
    QCOMPARE(window_->document()->state().partition, eight);
    // Any mesh change drops the parts; undoing it brings them back with the mesh.
    QVERIFY(window_->startSmoothing());
    window_->job()->waitForOutcome();
    QVERIFY(!test::sameMesh(window_->document()->domain().mesh, mesh));
    QVERIFY(!window_->document()->state().partition);
    QCOMPARE(window_->partitionOverlay()->boundarySegmentCount(), 0LL);
    QCOMPARE(window_->exportPartFile(QString::fromStdString(dir_ + "/none.part")).isEmpty(), false);
    undo->undo();
    QCOMPARE(window_->document()->state().partition, eight);
  }

  void cancelKeepsTheDocument() {
    QCOMPARE(window_->openFile(QString::fromStdString(makeGrid(dir_, 8000))), QString());
    partitionByPanel(1, PartitionMethod::CoordinateBisection);
    const auto before = window_->document()->state().partition;
    const int steps = window_->document()->undoStack()->count();
    bool cancelled = false, finished = false;
    connect(window_->job(), &EngineJob::cancelled, [&] { cancelled = true; });
    connect(window_->job(), &EngineJob::finished, [&] { finished = true; });
    // Spectral into 4096 parts of some 16000 cells: thousands of eigen-solves, the first on the whole mesh,
    // so the job is still at its start when Cancel is pressed right after it began.
    auto* type = widget<QComboBox>("partitionType");
    type->setCurrentIndex(type->findData(int(PartitionMethod::Spectral)));
    widget<QSpinBox>("partitionDimension")->setValue(12);
    QTest::mouseClick(widget<QPushButton>("partitionRun"), Qt::LeftButton);
    QVERIFY(window_->job()->isRunning());
    auto* cancel = widget<QPushButton>("partitionCancel");
    QVERIFY(cancel->isEnabled());
    QVERIFY(!widget<QPushButton>("partitionRun")->isEnabled());
    QTest::mouseClick(cancel, Qt::LeftButton);
    window_->job()->waitForOutcome();
    QVERIFY(cancelled);
    QVERIFY(!finished);
    QCOMPARE(window_->document()->state().partition, before);
    QCOMPARE(window_->document()->undoStack()->count(), steps);
    QVERIFY(widget<QPushButton>("partitionRun")->isEnabled());
    QVERIFY(!cancel->isEnabled());
  }

  void exportsWriteThePartsTheScheduleAndThePvtu() {
    QCOMPARE(window_->openFile(QString::fromStdString(makeGrid(dir_))), QString());
    partitionByPanel(2, PartitionMethod::Spectral, true);
    const PartitionState& s = *window_->document()->state().partition;
    const QString base = QString::fromStdString(dir_ + "/square");
    QCOMPARE(window_->exportPartFile(base + ".part.4"), QString());
    QCOMPARE(window_->exportSchedule(base + ".comm.4"), QString());
    QCOMPARE(window_->exportPartitionedVtu(base + ".vtu"), QString());
    QCOMPARE(window_->exportPvtu(base + ".pvtu"), QString());
    std::ifstream parts((base + ".part.4").toStdString());
    std::vector<std::uint32_t> read;
    for (std::uint32_t p; parts >> p;) read.push_back(p);
    QCOMPARE(read, s.result.part);
    std::ifstream schedule((base + ".comm.4").toStdString());
    std::size_t lines = 0;
    for (std::string line; std::getline(schedule, line);) lines += !line.empty();
    QCOMPARE(lines, s.communication.exchanges.size());
    vtkNew<vtkXMLPUnstructuredGridReader> reader;
    reader->SetFileName((base + ".pvtu").toStdString().c_str());
    reader->Update();
    QCOMPARE(reader->GetOutput()->GetNumberOfCells(),
             vtkIdType(window_->document()->domain().mesh.cellCount()));
    QVERIFY(!window_->exportPvtu(QString::fromStdString(dir_ + "/no/such/dir/x.pvtu")).isEmpty());
  }

  void batchModePartitionsAndTakesTheScreenshot() {
    const std::string grid = makeGrid(dir_);
    const std::string shot = dir_ + "/parts.png", fiedler = dir_ + "/fiedler.png";
    const std::string out = test::shellOutput(
        "'" HARLEY_STUDIO_EXE "' --open-grid '" + grid +
        "' --partition 3 --partition-type spectral --refine-cut --colour-by part --export-part '" + dir_ +
        "/b.part' --export-pvtu '" + dir_ + "/b.pvtu' --screenshot '" + shot + "' --quit; echo exit=$?");
    QVERIFY2(out.find("exit=0") != std::string::npos, out.c_str());
    const QImage image(QString::fromStdString(shot));
    QVERIFY(!image.isNull());
    QVERIFY2(dominantColours(image, 0.01) >= 5, qPrintable(QString::number(dominantColours(image, 0.01))));
    QVERIFY(std::filesystem::exists(dir_ + "/b.part"));
    QVERIFY(std::filesystem::exists(dir_ + "/b_7.vtu"));
    const std::string out2 =
        test::shellOutput("'" HARLEY_STUDIO_EXE "' --open-grid '" + grid +
                          "' --partition 2 --partition-type 3 --colour-by fiedler --contours 8 "
                          "--screenshot '" +
                          fiedler + "' --quit; echo exit=$?");
    QVERIFY2(out2.find("exit=0") != std::string::npos, out2.c_str());
    QVERIFY(test::distinctColours(QImage(QString::fromStdString(fiedler))) > 30);  // a smooth ramp

    // Flags that cannot work are refused with the reason, before anything runs.
    const auto refused = [this](const QStringList& arguments) {
      BatchRequest request;
      const QString structure = parseBatchRequest(arguments, request);
      return !(structure.isEmpty() ? checkBatchLines(*window_->commands(), request) : structure).isEmpty();
    };
    QVERIFY(refused({"harley-studio", "--partition", "13"}));
    QVERIFY(refused({"harley-studio", "--partition", "2", "--partition-type", "sideways"}));
    QVERIFY(refused({"harley-studio", "--partition-type", "metis"}));
    BatchRequest good;
    QCOMPARE(parseBatchRequest({"harley-studio", "--partition", "4", "--partition-type", "metis"}, good),
             QString());
    QCOMPARE(good.lines.size(), std::size_t(1));
    QCOMPARE(good.lines[0].text, QString("partition 4 metis"));
    BatchRequest plain;  // the flags' default method is coordinate bisection, not the panel's choice
    QCOMPARE(parseBatchRequest({"harley-studio", "--partition", "2"}, plain), QString());
    QCOMPARE(plain.lines.at(0).text, QString("partition 2 coordinate"));
    // A Fiedler vector needs a spectral partition: the command says so, and the batch exits 1.
    const std::string noFiedler =
        test::shellOutput("'" HARLEY_STUDIO_EXE "' --open-grid '" + grid +
                          "' --partition 2 --colour-by fiedler --quit 2>&1; echo exit=$?");
    QVERIFY2(noFiedler.find("exit=1") != std::string::npos &&
                 noFiedler.find("partition DIM spectral") != std::string::npos,
             noFiedler.c_str());
    // More parts than cells: the batch fails and says so.
    const std::string bad = test::shellOutput("'" HARLEY_STUDIO_EXE "' --open-grid '" + grid +
                                              "' --partition 12 --quit; echo exit=$?");
    QVERIFY2(bad.find("exit=1") != std::string::npos && bad.find("parts") != std::string::npos, bad.c_str());
  }
};

int main(int argc, char** argv) { return test::runStudioTest<PartitionStudioTest>(argc, argv); }

#include "PartitionStudioTest.moc"
