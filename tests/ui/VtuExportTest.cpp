// The .vtu export read back by VTK's own XML reader: the same points, cells and measures; written
// atomically; and the CLI's .vtu output.
#include <sys/wait.h>
#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <QtTest>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "domain/DomainTriangulation.h"
#include "io/GridFile.h"
#include "io/PointFile.h"
#include "quality/CellQuality.h"
#include "support/Generators.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"
#include "triangulate/Triangulation.h"
#include "util/Errors.h"
#include "vtk/MeshToVtk.h"
#include "vtk/VtuWriter.h"

using namespace harley;

class VtuExportTest : public QObject {
  Q_OBJECT

 private:
  // The number of distinct mesh vertices that are corners of cells (counted here, apart from the writer).
  static std::size_t usedVertexCount(const Mesh& mesh) {
    std::set<VertexId> used;
    for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
      if (mesh.isCell(t)) used.insert(mesh.triangle(t).v.begin(), mesh.triangle(t).v.end());
    return used.size();
  }

  // Every point of the grid is a corner of one of its cells.
  static bool everyPointInACell(vtkUnstructuredGrid* grid) {
    std::vector<bool> used(std::size_t(grid->GetNumberOfPoints()), false);
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
      for (vtkIdType i = 0; i < grid->GetCell(c)->GetNumberOfPoints(); ++i)
        used[std::size_t(grid->GetCell(c)->GetPointId(i))] = true;
    return std::all_of(used.begin(), used.end(), [](bool b) { return b; });
  }

  static vtkSmartPointer<vtkUnstructuredGrid> read(const std::string& path) {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    return reader->GetOutput();
  }

 private slots:
  void readBackByVtk() {
    const std::vector<Point2> pts = test::uniformPoints(2000, 31);
    const Mesh mesh = triangulatePointCloud(pts, {}).mesh;
    const std::string dir = test::scratchDirectory("vtu_export");
    const std::string path = dir + "/mesh.vtu";
    vtkio::writeVtu(path, mesh);
    const auto grid = read(path);
    QCOMPARE(grid->GetNumberOfPoints(), vtkIdType(mesh.vertexCount()));
    QCOMPARE(grid->GetNumberOfCells(), vtkIdType(mesh.cellCount()));
    QCOMPARE(grid->GetCellType(0), int(VTK_TRIANGLE));
    for (CellMeasure m :
         {CellMeasure::MinAngle, CellMeasure::MaxAngle, CellMeasure::AspectRatio, CellMeasure::Area}) {
      vtkDataArray* array = grid->GetCellData()->GetArray(vtkio::measureArrayName(m));
      QVERIFY2(array != nullptr, vtkio::measureArrayName(m));
      const std::vector<double> expected = cellMeasure(mesh, m);
      QCOMPARE(array->GetNumberOfTuples(), vtkIdType(expected.size()));
      for (std::size_t k = 0; k < expected.size(); k += 97)
        QCOMPARE(array->GetTuple1(vtkIdType(k)), expected[k]);
    }
    // Coordinates survive exactly (the points are doubles).
    double p[3];
    grid->GetPoint(5, p);
    QCOMPARE(p[0], mesh.point(5).x);
    QCOMPARE(p[1], mesh.point(5).y);
    // No temporary file is left beside it.
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
    QCOMPARE(files, 1);
  }

  // The solution overload (the studio's and the CLI's Case 4 output): the flow variables as point data, the
  // measure as cell data, checked against formulas written here.
  void solutionArraysReadBack() {
    const std::vector<std::vector<Point2>> square = {{{0, 0}, {2, 0}, {2, 1}, {0, 1}}};
    DomainOptions options;
    const Mesh mesh =
        triangulateDomain(square, {true}, test::uniformPoints(300, 41), options).mesh;  // unit-square points
    const double gamma = 1.3;
    std::vector<Conserved> values(mesh.vertexCount());
    for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
      const Point2 p = mesh.point(v);
      values[v] = {1.0 + 0.2 * p.x, 0.3 + 0.1 * p.y, -0.2 + 0.05 * p.x, 3.0 + 0.5 * p.x - 0.25 * p.y};
    }
    // The measure: each slot's centroid x (0 for slots that are not cells), so a read-back cell can be
    // checked against its own corners.
    std::vector<double> measure(mesh.triangleSlotCount(), 0.0);
    for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
      if (mesh.isCell(t)) {
        const Triangle& T = mesh.triangle(t);
        measure[t] = (mesh.point(T.v[0]).x + mesh.point(T.v[1]).x + mesh.point(T.v[2]).x) / 3.0;
      }
    const std::string dir = test::scratchDirectory("vtu_solution");
    const std::string path = dir + "/flow.vtu";
    vtkio::VtuSolution solution{values, gamma, measure, "Density Divided Difference"};
    vtkio::writeVtu(path, mesh, solution);

    const auto grid = read(path);
    // The domain's mesh keeps the 4 corners of its box, which no cell uses: they are not written.
    QCOMPARE(grid->GetNumberOfPoints(), vtkIdType(usedVertexCount(mesh)));
    QCOMPARE(grid->GetNumberOfPoints(), vtkIdType(mesh.vertexCount() - 4));
    QCOMPARE(grid->GetNumberOfCells(), vtkIdType(mesh.cellCount()));
    // Each point's values are its own vertex's (found by its coordinates), however the points are numbered.
    std::map<std::pair<double, double>, VertexId> vertexAt;
    for (VertexId v = 0; v < mesh.vertexCount(); ++v) vertexAt[{mesh.point(v).x, mesh.point(v).y}] = v;
    vtkPointData* pd = grid->GetPointData();
    for (const char* name : {"rho", "momentum", "E", "p", "Mach", "s", "H"})
      QVERIFY2(pd->GetArray(name), name);
    QCOMPARE(pd->GetArray("momentum")->GetNumberOfComponents(), 3);
    for (vtkIdType k = 0; k < grid->GetNumberOfPoints(); ++k) {
      double xyz[3];
      grid->GetPoint(k, xyz);
      const auto at = vertexAt.find({xyz[0], xyz[1]});
      QVERIFY(at != vertexAt.end());
      const Conserved& u = values[at->second];
      const double p = (gamma - 1.0) * (u.E - 0.5 * (u.rhoU * u.rhoU + u.rhoV * u.rhoV) / u.rho);
      const double speed = std::hypot(u.rhoU / u.rho, u.rhoV / u.rho);
      const double tolerance = 1e-12;
      QCOMPARE(pd->GetArray("rho")->GetTuple1(k), u.rho);
      const double* m = pd->GetArray("momentum")->GetTuple3(k);
      QVERIFY(m[0] == u.rhoU && m[1] == u.rhoV && m[2] == 0.0);
      QCOMPARE(pd->GetArray("E")->GetTuple1(k), u.E);
      QVERIFY(std::abs(pd->GetArray("p")->GetTuple1(k) - p) <= tolerance * p);
      const double mach = speed / std::sqrt(gamma * p / u.rho);
      QVERIFY(std::abs(pd->GetArray("Mach")->GetTuple1(k) - mach) <= tolerance * mach);
      const double s = std::log(p / std::pow(u.rho, gamma));
      QVERIFY(std::abs(pd->GetArray("s")->GetTuple1(k) - s) <= tolerance * (1.0 + std::abs(s)));
      const double H = (u.E + p) / u.rho;
      QVERIFY(std::abs(pd->GetArray("H")->GetTuple1(k) - H) <= tolerance * H);
    }
    vtkDataArray* cellMeasure = grid->GetCellData()->GetArray("Density Divided Difference");
    QVERIFY(cellMeasure != nullptr);
    QCOMPARE(cellMeasure->GetNumberOfTuples(), vtkIdType(mesh.cellCount()));
    QVERIFY(grid->GetCellData()->GetArray(vtkio::measureArrayName(CellMeasure::MinAngle)) != nullptr);
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
      double x = 0.0;
      for (int i = 0; i < 3; ++i) {
        double q[3];
        grid->GetPoint(grid->GetCell(c)->GetPointId(i), q);
        x += q[0];
      }
      QVERIFY(std::abs(cellMeasure->GetTuple1(c) - x / 3.0) <= 1e-15 * 2.0);
    }

    // Mismatched sizes are refused before anything is written.
    const std::vector<Conserved> fewer(values.begin(), values.end() - 1);
    QVERIFY_THROWS_EXCEPTION(
        std::invalid_argument,
        vtkio::writeVtu(dir + "/bad.vtu", mesh, vtkio::VtuSolution{fewer, gamma, {}, {}}));
    QVERIFY(!std::filesystem::exists(dir + "/bad.vtu"));
  }

  void unwritableTargetIsAnOutputError() {
    const Mesh mesh = triangulatePointCloud(test::uniformPoints(10, 32), {}).mesh;
    bool threw = false;
    try {
      vtkio::writeVtu("/nonexistent-dir/x.vtu", mesh);
    } catch (const OutputError& e) {
      threw = std::string(e.what()).find("/nonexistent-dir/x.vtu") != std::string::npos;
    }
    QVERIFY(threw);
  }

  void cliWritesVtuWhenTheNameSaysSo() {
    const std::string dir = test::scratchDirectory("vtu_cli");
    const std::string command = "'" HARLEY_EXE "' -i '" + test::sourcePath("examples/case1.input") +
                                "' -o '" + dir + "/case1.vtu' -o '" + dir + "/case1.grid' > '" + dir +
                                "/out.txt' 2>&1";
    const int status = std::system(command.c_str());
    QVERIFY(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    const auto grid = read(dir + "/case1.vtu");
    QCOMPARE(grid->GetNumberOfPoints(), vtkIdType(500));
    const std::string out = test::readFile(dir + "/out.txt");
    const auto at = out.find("Number of cells ");
    QVERIFY(at != std::string::npos);
    // The cells as triangles, then the hull's edges as lines (the grid written beside it has them).
    const test::VtuCells cells = test::vtuCells(grid);
    QCOMPARE(cells.triangles, std::stoll(out.substr(at + 16)));
    QCOMPARE(cells.lines, static_cast<long long>(readGridFile(dir + "/case1.grid").boundaryEdges.size()));
    QCOMPARE(cells.others, 0LL);
  }

  // A curve domain (Case 2) written by the CLI: the bounds are the outer curve's and the points are the
  // grid's, not the mesh's box corners at (+-30, +-30) as well.
  void aCurveDomainsVtuHoldsOnlyTheVerticesOfCells() {
    const std::string dir = test::scratchDirectory("vtu_domain");
    const std::string input = test::sourcePath("examples/case2.input");
    for (const char* name : {"case2.vtu", "case2.grid"}) {
      const std::string command = "cd '" + dir + "' && '" HARLEY_EXE "' -i '" + input + "' -o " + name +
                                  " < /dev/null > out.txt 2>&1";
      const int status = std::system(command.c_str());
      QVERIFY2(WIFEXITED(status) && WEXITSTATUS(status) == 0, test::readFile(dir + "/out.txt").c_str());
    }
    const auto vtu = read(dir + "/case2.vtu");
    const Grid grid = readGridFile(dir + "/case2.grid");
    QCOMPARE(test::vtuCells(vtu).triangles, static_cast<long long>(grid.cellCount));
    QCOMPARE(test::vtuCells(vtu).lines, static_cast<long long>(grid.boundaryEdges.size()));
    QCOMPARE(vtu->GetNumberOfPoints(), vtkIdType(grid.points.size()));
    QVERIFY(everyPointInACell(vtu));
    const PointInput in = readPointFile(input);
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (const auto& curve : in.curves)
      for (const Point2& p : curve.points) {
        lo[0] = std::min(lo[0], p.x), lo[1] = std::min(lo[1], p.y);
        hi[0] = std::max(hi[0], p.x), hi[1] = std::max(hi[1], p.y);
      }
    double b[6];
    vtu->GetBounds(b);
    QCOMPARE(b[0], lo[0]);
    QCOMPARE(b[1], hi[0]);
    QCOMPARE(b[2], lo[1]);
    QCOMPARE(b[3], hi[1]);
  }
};

int main(int argc, char** argv) { return test::runStudioTest<VtuExportTest, QCoreApplication>(argc, argv); }
#include "VtuExportTest.moc"
