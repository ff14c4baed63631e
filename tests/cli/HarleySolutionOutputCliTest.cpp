// Case 4's adapted solution written back in the form it came in (issue 18): `-os FILE.csv` (SU2's
// restart_flow.csv), `-os FILE.vtu` (point data: rho, U, p after a foamToVTK file; Density, Momentum,
// Energy otherwise) beside the HARLEY solution file, from one run. Each is read back with the project's
// readers and must give the HARLEY file's values at the adapted grid's points, and harley takes each as -is.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "io/GridFile.h"
#include "io/PointSolution.h"
#include "io/RestartCsv.h"
#include "io/SolutionFile.h"
#include "solution/FlowState.h"
#include "support/RunProgram.h"
#include "support/TestData.h"
#ifdef HARLEY_WITH_VTK
#include "vtk/VtkSolutionReader.h"
#endif

namespace harley {
namespace {

// A channel grid of about 400 cells as DIR/g.grid.
void channelGrid(const std::string& dir) {
  std::ostringstream pts;
  pts << "1\n40\n";
  for (int k = 0; k < 16; ++k) pts << 4.0 * k / 16 << " 0\n";
  for (int k = 0; k < 4; ++k) pts << "4 " << k / 4.0 << "\n";
  for (int k = 0; k < 16; ++k) pts << 4.0 - 4.0 * k / 16 << " 1\n";
  for (int k = 0; k < 4; ++k) pts << "0 " << 1.0 - k / 4.0 << "\n";
  pts << "0\n";
  test::writeFile(dir + "/channel.input", pts.str());
  const test::ProgramOutcome mesh =
      test::runHarley(dir, "-i channel.input -o g.grid --max-cells 400 --smooth 0 --smooth-iters 0");
  ASSERT_EQ(mesh.exitCode, 0) << mesh.out;
}

// A smooth shock-like state at a point (a density ramp across x = 2 + y / 2).
Conserved stateAt(double x, double y) {
  const double rho = 1.5 + 0.5 * std::tanh((x - 2 - 0.5 * y) / 0.15), u = 2.9 - 0.2 * y, v = -0.1 * x,
               p = 0.7 + 0.4 * rho;
  return conservedFromPrimitive(rho, u, v, p, 1.4);
}

// The grid's points as foamToVTK would give them: a legacy .vtk of rho, U, p, every point twice (z = 0
// and z = 0.1, the one-cell-thick mesh's two sides).
void writeFoamVtk(const std::string& path, const Grid& grid) {
  std::ostringstream f;
  f.precision(17);
  const std::size_t n = grid.points.size();
  f << "# vtk DataFile Version 2.0\nfoam\nASCII\nDATASET POLYDATA\nPOINTS " << 2 * n << " double\n";
  for (const double z : {0.0, 0.1})
    for (const Point2& p : grid.points) f << p.x << " " << p.y << " " << z << "\n";
  f << "POINT_DATA " << 2 * n << "\nSCALARS rho double 1\nLOOKUP_TABLE default\n";
  for (int side = 0; side < 2; ++side)
    for (const Point2& p : grid.points) f << stateAt(p.x, p.y).rho << "\n";
  f << "VECTORS U double\n";
  for (int side = 0; side < 2; ++side)
    for (const Point2& p : grid.points) {
      const Conserved c = stateAt(p.x, p.y);
      f << c.rhoU / c.rho << " " << c.rhoV / c.rho << " 0\n";
    }
  f << "SCALARS p double 1\nLOOKUP_TABLE default\n";
  for (int side = 0; side < 2; ++side)
    for (const Point2& p : grid.points) f << pressure(stateAt(p.x, p.y), 1.4) << "\n";
  test::writeFile(path, f.str());
}

void expectSameValues(const Solution& got, const Solution& want, double relative, const char* what) {
  ASSERT_EQ(got.values.size(), want.values.size()) << what;
  for (std::size_t k = 0; k < want.values.size(); ++k) {
    const Conserved &a = got.values[k], &b = want.values[k];
    for (const auto& [x, y] : {std::pair{a.rho, b.rho}, {a.rhoU, b.rhoU}, {a.rhoV, b.rhoV}, {a.E, b.E}})
      ASSERT_LE(std::abs(x - y), relative * std::max(1.0, std::abs(y))) << what << ": point " << k + 1;
  }
}

// The channel grid g.grid and a HARLEY solution q.soln of stateAt on it; returns the grid.
Grid channelGridWithSolution(const std::string& dir) {
  channelGrid(dir);
  Grid grid = readGridFile(dir + "/g.grid");
  Solution q;
  for (const Point2& p : grid.points) q.values.push_back(stateAt(p.x, p.y));
  writeSolutionFile(dir + "/q.soln", q, {});
  return grid;
}

// Case 4 on it to 900 cells: g2.grid, the solution as q2.soln and as `secondOutput`.
test::ProgramOutcome adaptChannel(const std::string& dir, const std::string& secondOutput) {
  return test::runHarley(dir,
                         "-ig g.grid -is q.soln -a --power 0.2 --max-cells 900 --smooth 0 --smooth-iters 0 "
                         "-og g2.grid -os q2.soln -os " +
                             secondOutput);
}

TEST(HarleySolutionOutputCli, TheCsvOfAnAdaptedSolutionReadsBackEqual) {
  const std::string dir = test::scratchDirectory("HarleySolutionOutput.Csv");
  const Grid grid = channelGridWithSolution(dir);
  const test::ProgramOutcome run = adaptChannel(dir, "q2.csv");
  ASSERT_EQ(run.exitCode, 0) << run.out;
  const Grid adapted = readGridFile(dir + "/g2.grid");
  ASSERT_GT(adapted.cellCount, grid.cellCount);
  const Solution soln = readSolutionFile(dir + "/q2.soln");
  const PointSolution csv = readRestartCsv(dir + "/q2.csv");
  ASSERT_EQ(csv.points.size(), adapted.points.size());
  for (std::size_t k = 0; k < csv.points.size(); ++k) {  // grid order, the grid's own coordinates
    ASSERT_EQ(csv.points[k].x, adapted.points[k].x) << k;
    ASSERT_EQ(csv.points[k].y, adapted.points[k].y) << k;
  }
  expectSameValues(matchToGrid(csv, adapted.points), soln, 0.0, "q2.csv");  // 17 digits: the same doubles
  // and harley takes it as the next cycle's -is
  EXPECT_EQ(
      test::runHarley(dir,
                      "-ig g2.grid -is q2.csv -a --power 0.2 --max-cells 1200 --smooth 0 --smooth-iters 0 "
                      "-og g3.grid -os q3.soln")
          .exitCode,
      0);
}

#ifdef HARLEY_WITH_VTK
TEST(HarleySolutionOutputCli, TheVtuKeepsTheFormTheSolutionCameIn) {
  const std::string dir = test::scratchDirectory("HarleySolutionOutput.Vtu");
  channelGrid(dir);
  const Grid grid = readGridFile(dir + "/g.grid");
  writeFoamVtk(dir + "/foam.vtk", grid);
  const test::ProgramOutcome run =
      test::runHarley(dir,
                      "-ig g.grid -is foam.vtk --gamma 1.4 -a --power 0.2 --max-cells 900 --smooth 0 "
                      "--smooth-iters 0 -og g2.grid -os q2.soln -os q2.vtu -os q2.csv");
  ASSERT_EQ(run.exitCode, 0) << run.out;
  const Grid adapted = readGridFile(dir + "/g2.grid");
  const Solution soln = readSolutionFile(dir + "/q2.soln");
  const PointSolution vtu = vtkio::readVtkSolution(dir + "/q2.vtu", 1.4);
  EXPECT_EQ(vtu.form, PointForm::Primitive) << "foamToVTK's rho, U, p came in: they go out";
  ASSERT_EQ(vtu.points.size(), adapted.points.size());
  // primitive and back: rounding only
  expectSameValues(matchToGrid(vtu, adapted.points), soln, 1e-13, "q2.vtu");

  // A conservative input (the .csv) gives SU2's names.
  ASSERT_EQ(
      test::runHarley(dir,
                      "-ig g2.grid -is q2.csv -a --power 0.2 --max-cells 1200 --smooth 0 --smooth-iters 0 "
                      "-og g3.grid -os q3.soln -os q3.vtu")
          .exitCode,
      0);
  const PointSolution su2 = vtkio::readVtkSolution(dir + "/q3.vtu", 1.4);
  EXPECT_EQ(su2.form, PointForm::Conservative);
  expectSameValues(matchToGrid(su2, readGridFile(dir + "/g3.grid").points),
                   readSolutionFile(dir + "/q3.soln"), 0.0, "q3.vtu");
}
#endif

TEST(HarleySolutionOutputCli, AnUnwritableSolutionOutputIsRefused) {
  const std::string dir = test::scratchDirectory("HarleySolutionOutput.Refused");
  channelGridWithSolution(dir);
  const test::ProgramOutcome run = adaptChannel(dir, "no/such/folder/q2.csv");
  EXPECT_EQ(run.exitCode, 1) << run.out;
  EXPECT_NE(run.out.find("no/such/folder/q2.csv"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace harley
