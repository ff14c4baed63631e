// Solver-ready meshes in the studio (issue 18), on real windows under Xvfb: a marker edited in the Input
// list with real key and mouse events is one undo step, undone and redone bit for bit; the marker command
// refuses a curve that does not exist; airfoil files are imported as harley reads them and bad ones are
// refused with their file and line, the document unchanged; the solver exports of the studio are the files
// `harley -o` writes (byte for byte; CGNS by its contents, as HDF5 stamps each file) and meshio reads them;
// a .su2 opens as a grid whose markers are its curves'; an SU2 restart .csv opens as the solution by
// coordinates or is refused at its first stray point; the autosave's recovery keeps the markers; and the
// batch flags --marker and --import-airfoil repeat.
#include <QAbstractItemView>
#include <QDockWidget>
#include <QHeaderView>
#include <QLineEdit>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <map>
#include <sstream>

#include "BatchRun.h"
#include "MainWindow.h"
#include "commands/CommandRegistry.h"
#include "io/CgnsFile.h"
#include "io/MarkerFile.h"
#include "io/SolutionFile.h"
#include "io/Su2File.h"
#include "model/Autosave.h"
#include "model/EngineJob.h"
#include "panels/InputPanel.h"
#include "render/MarkerColours.h"
#include "render/MeshView.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

std::string shellQuoted(const std::string& path) { return "'" + path + "'"; }

// Everything a domain holds that an undo must give back: the mesh's arrays slot by slot, its curves and
// its markers.
struct DomainImage {
  std::vector<Point2> points;
  std::vector<std::array<VertexId, 6>> triangles;
  std::vector<std::uint8_t> flags;
  std::vector<std::vector<VertexId>> curves;
  std::vector<Marker> markers;
  bool operator==(const DomainImage&) const = default;
};

DomainImage imageOf(const Domain& d) {
  DomainImage image;
  image.points = d.mesh.points();
  for (TriangleId t = 0; t < d.mesh.triangleSlotCount(); ++t) {
    const Triangle& tr = d.mesh.triangle(t);
    image.triangles.push_back({tr.v[0], tr.v[1], tr.v[2], tr.n[0], tr.n[1], tr.n[2]});
    image.flags.push_back(d.mesh.flags(t));
  }
  for (const DomainCurve& c : d.curves) image.curves.push_back(c.vertices);
  image.markers = d.markers;
  return image;
}

}  // namespace

class SolverStudioTest : public QObject, public test::StudioWindowFixture {
  Q_OBJECT

  // Runs one console line to its end: its result.
  CommandResult run(const QString& line) {
    return window_->commands()->runToEnd(window_->commands()->parse(line));
  }
  QString airfoil(const char* name) {
    return QString::fromStdString(test::testDataPath(std::string("nlr7301/") + name));
  }
  QString scratch(const std::string& name) const { return QString::fromStdString(dir_ + "/" + name); }

  // The NLR 7301 main element and flap in a circle of 10 chords, triangulated and refined.
  void meshTheTwoElements() {
    QVERIFY(run("far-field circle:10:48").output.contains("circle:10:48"));
    const CommandResult imported =
        run("import-airfoil " + airfoil("NLR7301-main.dat") + " " + airfoil("NLR7301-flap.dat"));
    QVERIFY2(!imported.failedNow(), qPrintable(imported.message));
    QCOMPARE(window_->document()->input().curves.size(), std::size_t(3));
    QVERIFY(!run("triangulate maxmin").failedNow());
    QVERIFY(!run("refine min-angle 25 max-cells 3000").failedNow());
  }

  QTreeWidgetItem* curveItem(int curve) {
    auto* list = window_->inputPanel()->findChild<QTreeWidget*>("inputContents");
    for (int i = 0; i < list->topLevelItemCount(); ++i)
      if (list->topLevelItem(i)->data(0, Qt::UserRole).toInt() == curve &&
          list->topLevelItem(i)->data(0, Qt::UserRole).isValid())
        return list->topLevelItem(i);
    return nullptr;
  }

 private slots:
  void init() { QVERIFY(openWindow()); }
  void cleanup() { closeWindow(); }

  void importedAirfoilsAreNamedAsHarleyNamesThem() {
    meshTheTwoElements();
    const std::vector<Marker>& m = window_->document()->domain().markers;
    QCOMPARE(m.size(), std::size_t(3));
    QCOMPARE(QString::fromStdString(m[0].name), QString("element_1"));
    QCOMPARE(QString::fromStdString(m[1].name), QString("element_2"));
    QCOMPARE(QString::fromStdString(m[2].name), QString("farfield"));
    QVERIFY(m[0].kind == MarkerKind::Wall && m[2].kind == MarkerKind::Farfield);
    // The Input list shows them in its Marker and Kind columns.
    QTreeWidgetItem* farfield = curveItem(2);
    QVERIFY(farfield);
    QCOMPARE(farfield->text(3), QString("farfield"));
    QCOMPARE(farfield->text(4), QString("farfield"));
  }

  // Double-click the marker of curve 1, type a name, Enter: the marker command's one undo step; undo and
  // redo give the very same domain back.
  void aMarkerEditedInTheListIsOneUndoStepBitForBit() {
    meshTheTwoElements();
    const DomainImage before = imageOf(window_->document()->domain());
    const int steps = window_->document()->undoStack()->count();
    auto* list = window_->inputPanel()->findChild<QTreeWidget*>("inputContents");
    if (auto* dock = window_->findChild<QDockWidget*>("inputDock")) {  // the list on screen
      dock->show();
      dock->raise();
    }
    QTreeWidgetItem* item = curveItem(0);
    QVERIFY(item);
    const QModelIndex markerCell = list->model()->index(list->indexOfTopLevelItem(item), 3);
    list->scrollTo(markerCell);
    QTRY_VERIFY(list->viewport()->isVisible() &&
                list->viewport()->rect().intersects(list->visualRect(markerCell)));
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualRect(markerCell).center());
    QTest::mouseDClick(list->viewport(), Qt::LeftButton, {}, list->visualRect(markerCell).center());
    QLineEdit* editor = nullptr;
    QTRY_VERIFY((editor = list->viewport()->findChild<QLineEdit*>()) != nullptr && editor->isVisible());
    QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(editor, "main_wing");
    QTest::keyClick(editor, Qt::Key_Return);
    QTRY_COMPARE(QString::fromStdString(window_->document()->domain().markers[0].name), QString("main_wing"));
    QCOMPARE(window_->document()->undoStack()->count(), steps + 1);
    QTRY_COMPARE(curveItem(0)->text(3), QString("main_wing"));
    DomainImage after = before;
    after.markers[0].name = "main_wing";
    QVERIFY(imageOf(window_->document()->domain()) == after);

    window_->document()->undoStack()->undo();
    QVERIFY(imageOf(window_->document()->domain()) == before);
    QCOMPARE(curveItem(0)->text(3), QString("element_1"));
    window_->document()->undoStack()->redo();
    QVERIFY(imageOf(window_->document()->domain()) == after);

    // The marker travels with a later refinement and with an edit's undo.
    QVERIFY(!run("refine min-angle 28 max-cells 4000").failedNow());
    QCOMPARE(QString::fromStdString(window_->document()->domain().markers[0].name), QString("main_wing"));
  }

  void theMarkerCommandRefusesWhatIsNotThere() {
    meshTheTwoElements();
    const DomainImage before = imageOf(window_->document()->domain());
    const int steps = window_->document()->undoStack()->count();
    CommandResult r = run("marker 4 wing wall");
    QVERIFY(r.failedNow());
    QCOMPARE(r.message, QString("there is no curve 4 to name wing: the document has 3 curve(s)"));
    r = run("marker 1 \"two words\"");
    QVERIFY(r.failedNow());
    QVERIFY2(r.message.startsWith("curve 1: "), qPrintable(r.message));
    QCOMPARE(window_->document()->undoStack()->count(), steps);
    QVERIFY(imageOf(window_->document()->domain()) == before);
    // Before a mesh, the input's curves are named, and the triangulation takes the names.
    QVERIFY(!run("open --discard " + QString::fromStdString(test::sourcePath("examples/case3.input")))
                 .failedNow());
    QVERIFY(!run("marker 1 hole wall").failedNow());
    QVERIFY(!run("triangulate maxmin").failedNow());
    QCOMPARE(QString::fromStdString(window_->document()->domain().markers[0].name), QString("hole"));
  }

  void badAirfoilFilesAreRefusedWithTheirLine() {
    QVERIFY(!run("far-field circle:10:32").failedNow());
    const QString good = airfoil("NLR7301-main.dat");
    QVERIFY(!run("import-airfoil " + good).failedNow());
    const quint64 revision = window_->document()->revision();
    const QString path = window_->document()->inputPath();

    test::writeFile(dir_ + "/one.dat", "one point\n0.5 0.1\n");
    test::writeFile(dir_ + "/nan.dat", "nan\n1 0\n0.5 0.1\n0 0\nnan -0.1\n1 0\n");
    test::writeFile(dir_ + "/bow.dat", "bow tie\n1 0\n0 1\n0 0\n1 1\n");
    struct Case {
      const char* file;
      const char* message;  // the start of the message after the file name
    };
    for (const Case& c : {Case{"one.dat", ":2: "}, Case{"nan.dat", ":5: "}, Case{"bow.dat", ":"}}) {
      const CommandResult r = run("import-airfoil --discard " + scratch(c.file));
      QVERIFY2(r.failedNow(), c.file);
      QVERIFY2(r.message.startsWith(scratch(c.file) + c.message), qPrintable(r.message));
      QCOMPARE(window_->document()->revision(), revision);
      QCOMPARE(window_->document()->inputPath(), path);
    }
    QVERIFY(run("import-airfoil --discard " + scratch("bow.dat")).message.contains("cross"));
    QVERIFY(run("far-field circle:0:5").message.startsWith("far-field circle:R:N needs R > 0"));
  }

  // The studio's solver exports and `harley -o` on the same request: the same files.
  void solverExportsAreHarleysFiles() {
    const std::string main = test::testDataPath("nlr7301/NLR7301-main.dat");
    const std::string flap = test::testDataPath("nlr7301/NLR7301-flap.dat");
    const std::string cli = test::shellOutput(
        "cd " + shellQuoted(dir_) + " && " + shellQuoted(HARLEY_EXE) + " -i " + shellQuoted(main) + " -i " +
        shellQuoted(flap) +
        " --far-field circle:10:48 --marker 1:main:wall --min-angle 25 --max-cells 3000 --smooth-iters 0 -o "
        "cli.su2 -o cli.msh -o cli.cgns -o clifoam/constant/polyMesh -o cli.mesh -o cli.node < /dev/null; "
        "echo \"exit $?\"");
    QVERIFY2(cli.ends_with("exit 0\n"), cli.c_str());
    const std::string cli22 = test::shellOutput(
        "cd " + shellQuoted(dir_) + " && " + shellQuoted(HARLEY_EXE) + " -i " + shellQuoted(main) + " -i " +
        shellQuoted(flap) +
        " --far-field circle:10:48 --marker 1:main:wall --min-angle 25 --max-cells 3000 --smooth-iters 0 -o "
        "cli22.msh --msh-version 2.2 < /dev/null; echo \"exit $?\"");
    QVERIFY2(cli22.ends_with("exit 0\n"), cli22.c_str());
    test::writeFile(dir_ + "/run.cmd", "far-field circle:10:48\nimport-airfoil " + shellQuoted(main) + " " +
                                           shellQuoted(flap) +
                                           "\nmarker 1 main wall\ntriangulate maxmin\n"
                                           "refine min-angle 25 max-cells 3000\nexport-su2 st.su2\n"
                                           "export-msh st.msh\nexport-msh st22.msh --msh-version 2.2\n"
                                           "export-cgns st.cgns\nexport-foam stfoam\nexport-medit st.mesh\n"
                                           "export-triangle st.node\n");
    const std::string studio =
        test::shellOutput("cd " + shellQuoted(dir_) + " && " + shellQuoted(HARLEY_STUDIO_EXE) +
                          " --commands run.cmd < /dev/null; echo \"exit $?\"");
    QVERIFY2(studio.ends_with("exit 0\n"), studio.c_str());
    const std::vector<std::pair<std::string, std::string>> files = {
        {"cli.su2", "st.su2"},     {"cli.msh", "st.msh"},
        {"cli22.msh", "st22.msh"}, {"cli.mesh", "st.mesh"},
        {"cli.node", "st.node"},   {"cli.ele", "st.ele"},
        {"cli.poly", "st.poly"},   {"cli.poly.markers", "st.poly.markers"}};
    for (const auto& [a, b] : files) {
      const std::string fa = test::readFile(dir_ + "/" + a);
      QVERIFY2(!fa.empty(), a.c_str());
      QVERIFY2(fa == test::readFile(dir_ + "/" + b), (a + " differs from " + b).c_str());
    }
    for (const char* f : {"points", "faces", "owner", "neighbour", "boundary"}) {
      const std::string fa = test::readFile(dir_ + "/clifoam/constant/polyMesh/" + f);
      QVERIFY2(!fa.empty(), f);
      QVERIFY2(fa == test::readFile(dir_ + "/stfoam/constant/polyMesh/" + f), f);
    }
    const CgnsContents a = readCgnsFile(dir_ + "/cli.cgns"), b = readCgnsFile(dir_ + "/st.cgns");
    QVERIFY(!a.mesh.triangles.empty());
    QVERIFY(a.mesh.points == b.mesh.points && a.mesh.triangles == b.mesh.triangles &&
            a.mesh.boundary == b.mesh.boundary && a.mesh.markers == b.mesh.markers);

    // A real program reads the studio's files: meshio's counts and tags are ours.
    const SolverMeshRead ours = readSu2File(dir_ + "/st.su2");
    const std::string meshio = test::shellOutput(
        "cd " + shellQuoted(dir_) +
        " && /usr/bin/python3 -c \"import meshio\nfor f in ('st.su2', 'st.mesh'):\n m = meshio.read(f)\n "
        "print(f, len(m.points), sum(len(c.data) for c in m.cells if c.type == 'triangle'), sum(len(c.data) "
        "for c in m.cells if c.type == 'line'))\" 2>/dev/null");
    std::ostringstream want;
    for (const char* f : {"st.su2", "st.mesh"})
      want << f << " " << ours.mesh.points.size() << " " << ours.mesh.triangles.size() << " "
           << ours.mesh.boundary.size() << "\n";
    QCOMPARE(QString::fromStdString(meshio), QString::fromStdString(want.str()));
    QCOMPARE(QString::fromStdString(ours.mesh.markers[0].name), QString("main"));
  }

  // A mesh made elsewhere opens as a grid, its markers its curves' names.
  void anSu2MeshOpensWithItsMarkers() {
    meshTheTwoElements();
    QVERIFY(!run("marker 2 flap wall").failedNow());
    QVERIFY(!run("export-su2 " + scratch("two.su2")).failedNow());
    const std::vector<Marker> written = window_->document()->domain().markers;
    QVERIFY(!run("open --discard " + scratch("two.su2")).failedNow());
    QVERIFY(window_->document()->hasMesh());
    QVERIFY(window_->document()->state().gridPointCount > 0);
    std::vector<std::string> names;
    for (const Marker& m : window_->document()->domain().markers) names.push_back(m.name);
    std::sort(names.begin(), names.end());
    QVERIFY((names == std::vector<std::string>{"element_1", "farfield", "flap"}));
    QCOMPARE(window_->document()->domain().curves.size(), written.size());
  }

  // SU2's restart_flow.csv, its points in another order, opens as the grid's solution by coordinates; one
  // stray point is refused by its number, the document unchanged.
  void aRestartCsvOpensByCoordinates() {
    const std::string grid = test::sourcePath("examples/case4/channel.grid");
    const Solution soln = readSolutionFile(test::sourcePath("examples/case4/channel.soln"));
    QVERIFY(!run("open " + QString::fromStdString(grid)).failedNow());
    const Mesh& mesh = window_->document()->domain().mesh;
    const std::size_t n = window_->document()->state().gridPointCount;
    QCOMPARE(n, soln.values.size());
    const auto csvOf = [&](std::size_t stray) {
      std::ostringstream csv;
      csv << "\"PointID\",\"x\",\"y\",\"Density\",\"Momentum_x\",\"Momentum_y\",\"Energy\"\n"
          << std::setprecision(17);
      for (std::size_t k = n; k-- > 0;) {  // backwards
        const Point2 p = mesh.point(VertexId(k));
        const Conserved& u = soln.values[k];
        csv << n - 1 - k << ", " << p.x + (k == stray ? 0.5 : 0.0) << ", " << p.y << ", " << u.rho << ", "
            << u.rhoU << ", " << u.rhoV << ", " << u.E << "\n";
      }
      return csv.str();
    };
    test::writeFile(dir_ + "/bad.csv", csvOf(7));
    const int steps = window_->document()->undoStack()->count();
    CommandResult r = run("open-solution " + scratch("bad.csv"));
    QVERIFY(r.failedNow());
    QVERIFY2(r.message.startsWith(scratch("bad.csv")) && r.message.contains(" 8 "), qPrintable(r.message));
    QVERIFY(!window_->document()->state().solution);
    QCOMPARE(window_->document()->undoStack()->count(), steps);
    test::writeFile(dir_ + "/restart_flow.csv", csvOf(n));
    r = run("open-solution " + scratch("restart_flow.csv"));
    QVERIFY2(!r.failedNow(), qPrintable(r.message));
    const SolutionState& s = *window_->document()->state().solution;
    for (std::size_t k = 0; k < n; ++k) {
      QCOMPARE(s.values[k].rho, soln.values[k].rho);
      QCOMPARE(s.values[k].E, soln.values[k].E);
    }
  }

  // With a solution, the CGNS file carries it: read back, each file point has the value of the grid's
  // point at the same coordinates; the Medit export writes its .sol beside the mesh.
  void aSolutionGoesIntoTheFormatsThatCarryIt() {
    QVERIFY(
        !run("open " + QString::fromStdString(test::sourcePath("examples/case4/channel.grid"))).failedNow());
    QVERIFY(!run("open-solution " + QString::fromStdString(test::sourcePath("examples/case4/channel.soln")))
                 .failedNow());
    QVERIFY(!run("export-cgns " + scratch("channel.cgns")).failedNow());
    QVERIFY(!run("export-medit " + scratch("channel.mesh")).failedNow());
    QVERIFY(!test::readFile(dir_ + "/channel.sol").empty());
    const CgnsContents back = readCgnsFile(dir_ + "/channel.cgns");
    QCOMPARE(back.solution.size(), back.mesh.points.size());
    const Mesh& mesh = window_->document()->domain().mesh;
    const SolutionState& s = *window_->document()->state().solution;
    std::map<std::pair<double, double>, VertexId> vertexAt;
    for (std::size_t v = 0; v < window_->document()->state().gridPointCount; ++v)
      vertexAt[{mesh.point(VertexId(v)).x, mesh.point(VertexId(v)).y}] = VertexId(v);
    for (std::size_t i = 0; i < back.mesh.points.size(); ++i) {
      const auto it = vertexAt.find({back.mesh.points[i].x, back.mesh.points[i].y});
      QVERIFY(it != vertexAt.end());
      QCOMPARE(back.solution[i].rho, s.values[it->second].rho);
      QCOMPARE(back.solution[i].E, s.values[it->second].E);
    }
  }

  void theAutosaveKeepsTheMarkers() {
    meshTheTwoElements();
    QVERIFY(!run("marker 3 outer farfield").failedNow());
    QTemporaryDir root;
    Autosave autosave(window_->document(), root.path());
    QSignalSpy written(&autosave, &Autosave::written);
    QVERIFY(autosave.saveNow());
    autosave.waitForWrite();
    QCOMPARE(written.count(), 1);
    RecoveryInfo info;
    info.folder = autosave.folder();
    info.manifest = autosave.manifestPath();
    const RecoveryRead read = Autosave::readRecovery(info);
    QVERIFY2(read.snapshot, qPrintable(read.error));
    QVERIFY(read.snapshot->domain.markers == window_->document()->domain().markers);
    QCOMPARE(QString::fromStdString(read.snapshot->domain.markers[2].name), QString("outer"));
  }

  // show markers on: each boundary curve in its marker's colour, the names in the legend; off: none.
  void theViewColoursTheBoundaryByMarker() {
    QVERIFY(!run("far-field circle:2:64").failedNow());
    QVERIFY(!run("import-airfoil " + airfoil("NLR7301-main.dat") + " " + airfoil("NLR7301-flap.dat"))
                 .failedNow());
    QVERIFY(!run("triangulate maxmin").failedNow());
    QVERIFY(!run("marker 2 flap wall").failedNow());
    const std::array<double, 3> farfield = markerColour(2);
    const auto pixelsOfTheFarField = [&] {
      window_->view()->waitForScene(true);
      const QImage image = window_->view()->grabImage();
      long long n = 0;
      for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
          const QColor c = image.pixelColor(x, y);
          if (std::abs(c.red() - int(std::lround(farfield[0] * 255))) <= 8 &&
              std::abs(c.green() - int(std::lround(farfield[1] * 255))) <= 8 &&
              std::abs(c.blue() - int(std::lround(farfield[2] * 255))) <= 8)
            ++n;
        }
      return n;
    };
    QVERIFY(!run("fit").failedNow());
    QCOMPARE(pixelsOfTheFarField(), 0LL);
    QVERIFY(!window_->view()->legend().visible());
    QVERIFY(!run("show markers on").failedNow());
    QVERIFY2(pixelsOfTheFarField() > 200, "the far field's circle is drawn in its marker's colour");
    const ColourLegend& legend = window_->view()->legend();
    QVERIFY(legend.visible() && legend.categorical());
    QStringList labels;
    for (const ColourLegend::Entry& e : legend.entries()) labels << e.label;
    QCOMPARE(labels, (QStringList{"element_1 (wall)", "flap (wall)", "farfield (farfield)"}));
    QVERIFY(legend.entries()[2].colour == farfield);
    QVERIFY(!run("show markers off").failedNow());
    QCOMPARE(pixelsOfTheFarField(), 0LL);
    QVERIFY(!window_->view()->legend().visible());
  }

  void theBatchFlagsRepeat() {
    BatchRequest request;
    const QString error =
        parseBatchRequest({"harley-studio", "--marker", "1:wing:wall", "--import-airfoil", "a.dat",
                           "--far-field", "circle:10:32", "--import-airfoil", "b.dat", "--marker", "2:flap",
                           "--export-msh", "x.msh", "--msh-version", "2.2"},
                          request);
    QCOMPARE(error, QString());
    QStringList lines;
    for (const ScriptLine& l : request.lines) lines << l.text;
    QCOMPARE(lines, (QStringList{"far-field circle:10:32", "import-airfoil a.dat b.dat", "marker 1 wing wall",
                                 "marker 2 flap", "export-msh x.msh --msh-version 2.2"}));
  }
};

int main(int argc, char** argv) {
  // 96 dpi, as QTEST_MAIN sets it.
  return test::runStudioTest<SolverStudioTest>(argc, argv,
                                               [] { QApplication::setAttribute(Qt::AA_Use96Dpi); });
}
#include "SolverStudioTest.moc"
