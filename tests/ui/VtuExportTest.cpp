// The .vtu export read back by VTK's own XML reader: the same points, cells and measures; written
// atomically; and the CLI's .vtu output.
#include <sys/wait.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <QtTest>
#include <filesystem>

#include "quality/CellQuality.h"
#include "support/Generators.h"
#include "support/TestData.h"
#include "triangulate/Triangulation.h"
#include "util/Errors.h"
#include "vtk/MeshToVtk.h"
#include "vtk/VtuWriter.h"

using namespace harley;

class VtuExportTest : public QObject {
  Q_OBJECT

 private:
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
                                "' -o '" + dir + "/case1.vtu' > '" + dir + "/out.txt' 2>&1";
    const int status = std::system(command.c_str());
    QVERIFY(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    const auto grid = read(dir + "/case1.vtu");
    QCOMPARE(grid->GetNumberOfPoints(), vtkIdType(500));
    const std::string out = test::readFile(dir + "/out.txt");
    const auto at = out.find("Number of cells ");
    QVERIFY(at != std::string::npos);
    QCOMPARE(grid->GetNumberOfCells(), vtkIdType(std::stol(out.substr(at + 16))));
  }
};

QTEST_GUILESS_MAIN(VtuExportTest)
#include "VtuExportTest.moc"
