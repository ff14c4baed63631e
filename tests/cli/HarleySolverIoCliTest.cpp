// harley and other solvers' files (issue 18): airfoil elements in a far field meshed and written as an
// OpenFOAM polyMesh that checkMesh passes and as CGNS with the element markers; Case 4 with the solution of
// another solver, SU2's restart_flow.csv or a .vtu/.vtk's point data (written here by VTK's own writers),
// in any point order, giving the same adapted grid and solution as the HARLEY solution file; and the
// refusals, with exit codes, messages and nothing written.
#include <gtest/gtest.h>
#ifdef HARLEY_WITH_VTK
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>
#endif

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <random>
#include <sstream>

#include "io/CgnsFile.h"
#include "io/GridFile.h"
#include "io/SolutionFile.h"
#include "solution/FlowState.h"
#include "support/RunProgram.h"
#include "support/TestData.h"

namespace harley {
namespace {

namespace fs = std::filesystem;

std::string nlr(const char* element) {
  return "'" + test::testDataPath(std::string("nlr7301/NLR7301-") + element + ".dat") + "'";
}

void writeCaseFiles(const std::string& caseDir) {
  fs::create_directories(caseDir + "/system");
  const std::string head =
      "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object ";
  test::writeFile(caseDir + "/system/controlDict",
                  head +
                      "controlDict;\n}\napplication checkMesh;\nstartTime 0;\nendTime 0;\ndeltaT 1;\n"
                      "writeControl timeStep;\nwriteInterval 1;\n");
  test::writeFile(caseDir + "/system/fvSchemes",
                  head +
                      "fvSchemes;\n}\nddtSchemes { default Euler; }\ngradSchemes { default Gauss linear; }\n"
                      "divSchemes { default none; }\nlaplacianSchemes { default Gauss linear corrected; }\n"
                      "interpolationSchemes { default linear; }\nsnGradSchemes { default corrected; }\n");
  test::writeFile(caseDir + "/system/fvSolution", head + "fvSolution;\n}\nsolvers {}\n");
}

TEST(HarleySolverIoCli, TheNlr7301InAFarFieldIsAPolyMeshCheckMeshPasses) {
  const std::string dir = test::scratchDirectory("cli_airfoil_foam");
  const test::ProgramOutcome r =
      test::runHarley(dir, "-i " + nlr("main") + " -i " + nlr("flap") +
                               " --far-field circle:10:64 --min-angle 25 --smooth 0 "
                               "-o case/constant/polyMesh");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("Airfoil element 1 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("NLR7301-flap.dat: Selig, 159 points"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Reading curve 3 Number of points 64"), std::string::npos) << r.out;
  const std::string boundary = test::readFile(dir + "/case/constant/polyMesh/boundary");
  for (const char* patch :
       {"element_1\n    {\n        type            wall;", "element_2\n    {\n        type            wall;",
        "farfield\n    {\n        type            patch;",
        "frontAndBack\n    {\n        type            empty;"})
    EXPECT_NE(boundary.find(patch), std::string::npos) << patch << "\n" << boundary;
  writeCaseFiles(dir + "/case");
  ASSERT_TRUE(fs::exists("/usr/share/openfoam/etc/bashrc"))
      << "OpenFOAM missing: install openfoam (.ci/deps)";
  const test::ProgramOutcome check = test::runProgram(
      dir, "bash", "-c '. /usr/share/openfoam/etc/bashrc 2>/dev/null && checkMesh -case case'");
  EXPECT_EQ(check.exitCode, 0) << check.out;
  EXPECT_NE(check.out.find("Mesh OK."), std::string::npos) << check.out;
  EXPECT_EQ(check.out.find("Failed"), std::string::npos) << check.out;
}

TEST(HarleySolverIoCli, OneAirfoilInARectangleIsACgnsFileWithItsMarkers) {
  const std::string dir = test::scratchDirectory("cli_airfoil_cgns");
  const test::ProgramOutcome r =
      test::runHarley(dir, "-i " + nlr("main") +
                               " --far-field rect:-5,-5,6,5:9 --max-ar 0 --max-cells 0 --smooth 0 -o a.cgns");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const CgnsContents back = readCgnsFile(dir + "/a.cgns");
  ASSERT_EQ(back.mesh.markers.size(), 2u);
  EXPECT_EQ(back.mesh.markers[0].name, "airfoil");
  EXPECT_EQ(back.mesh.markers[0].kind, MarkerKind::Wall);
  EXPECT_EQ(back.mesh.markers[1].name, "farfield");
  EXPECT_EQ(back.mesh.markers[1].kind, MarkerKind::Farfield);
  std::size_t farEdges = 0;
  for (const BoundaryEdge& e : back.mesh.boundary) farEdges += e.marker == 1;
  EXPECT_EQ(farEdges, 32u);  // 4 sides of 9 points
}

TEST(HarleySolverIoCli, HelpListsTheAirfoilSolutionAndSolverMeshFlags) {
  const test::ProgramOutcome r = test::runHarley(test::scratchDirectory("cli_solver_help"), "--help");
  EXPECT_EQ(r.exitCode, 0);
  for (const char* text : {"-i FILE.dat", "--far-field circle:R:N", "--far-field rect:XMIN,YMIN,XMAX,YMAX:N",
                           "-is FILE.csv|.vtu|.vtk", ".cgns CGNS", "constant/polyMesh an OpenFOAM"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
}

TEST(HarleySolverIoCli, AirfoilMisuseAndBadFilesAreRefused) {
  const std::string dir = test::scratchDirectory("cli_airfoil_bad");
  test::ProgramOutcome r = test::runHarley(dir, "-i " + nlr("main") + " -o a.grid");
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("need a far field"), std::string::npos) << r.out;
  r = test::runHarley(dir, "-i '" + test::sourcePath("examples/case1.input") + "' -i " + nlr("main") +
                               " --far-field circle:5:20");
  EXPECT_EQ(r.exitCode, 2) << r.out;
  r = test::runHarley(dir, "-i '" + test::sourcePath("examples/case2.input") + "' --far-field circle:5:20");
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("--far-field goes round airfoil elements"), std::string::npos) << r.out;
  r = test::runHarley(dir, "-i " + nlr("main") + " --far-field circle:5");
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("--far-field takes circle:R:N"), std::string::npos) << r.out;
  test::writeFile(dir + "/one.dat", "ONE POINT\n0.5 0.0\n");
  r = test::runHarley(dir,
                      "-i one.dat --far-field circle:5:20 --max-ar 0 --max-cells 0 --smooth 0 -o out.grid");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("harley: one.dat:2: an airfoil needs at least 3 distinct points"), std::string::npos)
      << r.out;
  test::writeFile(dir + "/cross.dat", "BOW\n1 0.1\n0 -0.1\n0 0.1\n1 -0.1\n");
  r = test::runHarley(dir,
                      "-i cross.dat --far-field circle:5:20 --max-ar 0 --max-cells 0 --smooth 0 -o out.grid");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("harley: cross.dat:"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/out.grid"));
}

// Case 4's channel, and the adapted grid and solution of the HARLEY solution file, to compare against.
struct Reference {
  std::string dir;
  Grid grid;
  Solution solution;
  std::string adaptedGrid;
  Solution adapted;
};

const char* kAdapt = " -a -r 6 --power 0.2 --max-cells 3000 --smooth 0 -og out.grid -os out.soln";

Reference reference(const std::string& name) {
  Reference ref;
  ref.dir = test::scratchDirectory(name);
  fs::copy_file(test::sourcePath("examples/case4/channel.grid"), ref.dir + "/channel.grid");
  fs::copy_file(test::sourcePath("examples/case4/channel.soln"), ref.dir + "/channel.soln");
  ref.grid = readGridFile(ref.dir + "/channel.grid");
  ref.solution = readSolutionFile(ref.dir + "/channel.soln");
  const test::ProgramOutcome r =
      test::runHarley(ref.dir, std::string("-ig channel.grid -is channel.soln") + kAdapt);
  EXPECT_EQ(r.exitCode, 0) << r.out;
  ref.adaptedGrid = test::readFile(ref.dir + "/out.grid");
  ref.adapted = readSolutionFile(ref.dir + "/out.soln");
  return ref;
}

// The grid's points shuffled, each twice (at z = 0 and z = 1, as a one-cell-thick mesh has them).
std::vector<std::size_t> shuffledTwice(std::size_t n) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < n; ++i) order.insert(order.end(), {i, i});
  std::shuffle(order.begin(), order.end(), std::mt19937(18));
  return order;
}

void expectSameAdaptation(const Reference& ref, const std::string& solutionFile, bool exact) {
  const test::ProgramOutcome r = test::runHarley(ref.dir, "-ig channel.grid -is " + solutionFile + kAdapt);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const Solution adapted = readSolutionFile(ref.dir + "/out.soln");
  if (exact) {
    EXPECT_EQ(test::readFile(ref.dir + "/out.grid"), ref.adaptedGrid);
    EXPECT_EQ(adapted.values, ref.adapted.values);
    return;
  }
  ASSERT_EQ(adapted.values.size(), ref.adapted.values.size());
  for (std::size_t i = 0; i < adapted.values.size(); ++i) {
    EXPECT_NEAR(adapted.values[i].rho, ref.adapted.values[i].rho, 1e-12) << i;
    EXPECT_NEAR(adapted.values[i].E, ref.adapted.values[i].E, 1e-11) << i;
  }
}

#ifdef HARLEY_WITH_VTK  // harley reads .vtu and .vtk only when built with VTK
vtkNew<vtkUnstructuredGrid> pointGrid(const Reference& ref, bool conservative, double gamma) {
  vtkNew<vtkUnstructuredGrid> ug;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> a, b, c;
  a->SetName(conservative ? "Density" : "rho");
  b->SetName(conservative ? "Momentum" : "U");
  b->SetNumberOfComponents(3);
  c->SetName(conservative ? "Energy" : "p");
  const std::vector<std::size_t> order = shuffledTwice(ref.grid.points.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Point2 p = ref.grid.points[order[k]];
    const Conserved& u = ref.solution.values[order[k]];
    points->InsertNextPoint(p.x, p.y, k % 2);
    if (conservative) {
      a->InsertNextValue(u.rho);
      b->InsertNextTuple3(u.rhoU, u.rhoV, 0);
      c->InsertNextValue(u.E);
    } else {
      a->InsertNextValue(u.rho);
      b->InsertNextTuple3(u.rhoU / u.rho, u.rhoV / u.rho, 0);
      c->InsertNextValue(pressure(u, gamma));
    }
  }
  ug->SetPoints(points);
  ug->GetPointData()->AddArray(a);
  ug->GetPointData()->AddArray(b);
  ug->GetPointData()->AddArray(c);
  return ug;
}

TEST(HarleySolverIoCli, AVtuOfSu2sConservativeNamesInAnyPointOrderAdaptsAsTheSolutionFile) {
  const Reference ref = reference("cli_is_vtu");
  auto ug = pointGrid(ref, true, 1.4);
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetFileName((ref.dir + "/su2.vtu").c_str());
  w->SetInputData(ug);
  ASSERT_EQ(w->Write(), 1);
  expectSameAdaptation(ref, "su2.vtu", true);
}

TEST(HarleySolverIoCli, ALegacyVtkOfFoamToVtksPrimitiveNamesIsConvertedWithGamma) {
  const Reference ref = reference("cli_is_vtk");
  auto ug = pointGrid(ref, false, 1.4);
  vtkNew<vtkUnstructuredGridWriter> w;
  w->SetFileName((ref.dir + "/foam.vtk").c_str());
  w->SetInputData(ug);
  w->SetFileTypeToBinary();
  ASSERT_EQ(w->Write(), 1);
  expectSameAdaptation(ref, "foam.vtk", false);
}

// OpenFOAM's own foamToVTK on a case whose mesh harley wrote: its .vtu (the default) and its legacy .vtk
// (-legacy), single-precision points twice each (z = 0 and the top) and cell values interpolated to the
// points, read back as the solution on the same mesh's HARLEY grid.
TEST(HarleySolverIoCli, FoamToVtksVtuAndLegacyVtkAreReadOnTheGridOfTheSameMesh) {
  const std::string dir = test::scratchDirectory("cli_foam_to_vtk");
  const std::string input =
      "-i '" + test::sourcePath("examples/case4/channel.input") + "' --max-ar 0 --max-cells 0 --smooth 0 ";
  ASSERT_EQ(test::runHarley(dir, input + "-o channel.grid").exitCode, 0);
  ASSERT_EQ(test::runHarley(dir, input + "-o case/constant/polyMesh").exitCode, 0);
  writeCaseFiles(dir + "/case");
  fs::create_directories(dir + "/case/0");
  const char* fields[3][4] = {{"p", "volScalarField", "[1 -1 -2 0 0 0 0]", "100000"},
                              {"rho", "volScalarField", "[1 -3 0 0 0 0 0]", "1.25"},
                              {"U", "volVectorField", "[0 1 -1 0 0 0 0]", "(100 20 0)"}};
  for (const auto& f : fields)
    test::writeFile(dir + "/case/0/" + f[0],
                    std::string("FoamFile { version 2.0; format ascii; class ") + f[1] + "; object " + f[0] +
                        "; }\ndimensions " + f[2] + ";\ninternalField uniform " + f[3] +
                        ";\nboundaryField { \".*\" { type zeroGradient; } frontAndBack { type empty; } }\n");
  ASSERT_TRUE(fs::exists("/usr/share/openfoam/etc/bashrc"))
      << "OpenFOAM missing: install openfoam (.ci/deps)";
  const test::ProgramOutcome vtk = test::runProgram(dir, "bash",
                                                    "-c '. /usr/share/openfoam/etc/bashrc 2>/dev/null && "
                                                    "foamToVTK -case case && foamToVTK -legacy -case case'");
  ASSERT_EQ(vtk.exitCode, 0) << vtk.out;
  const Conserved expected = conservedFromPrimitive(1.25, 100, 20, 1e5, 1.4);
  for (const char* file : {"case/VTK/case_0/internal.vtu", "case/VTK/case_0.vtk"}) {
    ASSERT_TRUE(fs::exists(dir + "/" + file)) << file << "\n" << vtk.out;
    const test::ProgramOutcome r =
        test::runHarley(dir, std::string("-ig channel.grid -is ") + file +
                                 " -a --max-cells 1 --smooth 0 -og out.grid -os out.soln");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const Solution s = readSolutionFile(dir + "/out.soln");
    ASSERT_EQ(s.values.size(), readGridFile(dir + "/channel.grid").points.size());
    for (const Conserved& u : s.values) {  // foamToVTK writes single precision
      EXPECT_NEAR(u.rho, expected.rho, 1e-6 * expected.rho) << file;
      EXPECT_NEAR(u.rhoU, expected.rhoU, 1e-6 * expected.rhoU) << file;
      EXPECT_NEAR(u.rhoV, expected.rhoV, 1e-6 * expected.rhoV) << file;
      EXPECT_NEAR(u.E, expected.E, 1e-6 * expected.E) << file;
    }
  }
}

#endif

TEST(HarleySolverIoCli, Su2sRestartCsvByColumnNameAdaptsAsTheSolutionFile) {
  const Reference ref = reference("cli_is_csv");
  std::ostringstream csv;
  csv.precision(17);
  csv << "\"PointID\",\"x\",\"y\",\"Density\",\"Momentum_x\",\"Momentum_y\",\"Energy\",\"Pressure\"\n";
  std::vector<std::size_t> order(ref.grid.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = order.size() - 1 - i;  // reversed
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Point2 p = ref.grid.points[order[k]];
    const Conserved& u = ref.solution.values[order[k]];
    // The coordinates with SU2's 15 significant digits (not the grid's doubles), the values exact.
    csv << k << ", " << std::setprecision(15) << p.x << ", " << p.y << std::setprecision(17) << ", " << u.rho
        << ", " << u.rhoU << ", " << u.rhoV << ", " << u.E << ", 1\n";
  }
  test::writeFile(ref.dir + "/restart_flow.csv", csv.str());
  expectSameAdaptation(ref, "restart_flow.csv", true);
}

TEST(HarleySolverIoCli, TheAdaptedSolutionGoesIntoTheCgnsFileAtTheGridsPoints) {
  const Reference ref = reference("cli_cgns_solution");
  const test::ProgramOutcome r = test::runHarley(
      ref.dir,
      "-ig channel.grid -is channel.soln -a -r 6 --power 0.2 --max-cells 3000 --smooth 0 -og out.cgns -os "
      "out.soln");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const CgnsContents back = readCgnsFile(ref.dir + "/out.cgns");
  EXPECT_EQ(back.mesh.points, readGridFile(ref.dir + "/out.grid").points);
  EXPECT_EQ(back.solution, ref.adapted.values);
  EXPECT_EQ(back.solution, readSolutionFile(ref.dir + "/out.soln").values);
}

TEST(HarleySolverIoCli, ASolutionMissingAGridPointOrAColumnIsRefusedAndNothingWritten) {
  const std::string dir = test::scratchDirectory("cli_is_bad");
  fs::copy_file(test::sourcePath("examples/case4/channel.grid"), dir + "/channel.grid");
  const Grid grid = readGridFile(dir + "/channel.grid");
  std::ostringstream csv;
  csv.precision(17);
  csv << "\"PointID\",\"x\",\"y\",\"Density\",\"Momentum_x\",\"Momentum_y\",\"Energy\"\n";
  for (std::size_t i = 1; i < grid.points.size(); ++i)  // grid point 1 is missing
    csv << i << ", " << grid.points[i].x << ", " << grid.points[i].y << ", 1, 0, 0, 2.5\n";
  test::writeFile(dir + "/missing.csv", csv.str());
  test::ProgramOutcome r = test::runHarley(dir, std::string("-ig channel.grid -is missing.csv") + kAdapt);
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("harley: missing.csv: grid point 1 ("), std::string::npos) << r.out;
  test::writeFile(dir + "/columns.csv", "\"PointID\",\"x\",\"y\",\"Density\",\"Energy\"\n0, 0, 0, 1, 2\n");
  r = test::runHarley(dir, std::string("-ig channel.grid -is columns.csv") + kAdapt);
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("harley: columns.csv:1: no column \"Momentum_x\""), std::string::npos) << r.out;
  test::writeFile(dir + "/arrays.vtu", "<VTKFile type=\"UnstructuredGrid\"></VTKFile>\n");
  r = test::runHarley(dir, std::string("-ig channel.grid -is arrays.vtu") + kAdapt);
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("harley: arrays.vtu: "), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/out.grid"));
  EXPECT_FALSE(fs::exists(dir + "/out.soln"));
}

}  // namespace
}  // namespace harley

namespace harley {
namespace {

// A HARLEY point file named .dat is still one (the manual's files are given any name): the same grid as
// from its .input name.
TEST(HarleySolverIoCli, APointFileNamedDatIsStillAPointFile) {
  const std::string dir = test::scratchDirectory("cli_point_dat");
  fs::copy_file(test::sourcePath("examples/case1.input"), dir + "/case1.dat",
                fs::copy_options::overwrite_existing);
  const test::ProgramOutcome a = test::runHarley(dir, "-i case1.dat -o dat.grid");
  ASSERT_EQ(a.exitCode, 0) << a.out;
  const test::ProgramOutcome b =
      test::runHarley(dir, "-i '" + test::sourcePath("examples/case1.input") + "' -o input.grid");
  ASSERT_EQ(b.exitCode, 0) << b.out;
  EXPECT_EQ(test::readFile(dir + "/dat.grid"), test::readFile(dir + "/input.grid"));
}

}  // namespace
}  // namespace harley
