// harley-field --l1-error as a user runs it: the integral of |rho - rho_exact| over a grid's cells, checked
// against areas the test computes itself from the shock geometry (not the field's own code), and its
// refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <regex>
#include <string>

#include "support/RunProgram.h"
#include "support/TestData.h"

namespace harley {
namespace {

const std::string kHarley = HARLEY_EXE;
const std::string kField = HARLEY_FIELD_EXE;

// A near-uniform channel grid of spacing h, written as DIR/channel.grid.
void meshChannel(const std::string& dir, double h) {
  const test::ProgramOutcome points = test::runProgram(
      dir, kField, "oblique-shock --domain-points channel.input --fill " + std::to_string(h));
  ASSERT_EQ(points.exitCode, 0) << points.out;
  const test::ProgramOutcome mesh = test::runProgram(
      dir, kHarley, "-i channel.input -o channel.grid --smooth 0 --smooth-iters 0 --max-cells 1");
  ASSERT_EQ(mesh.exitCode, 0) << mesh.out;
}

double printedError(const test::ProgramOutcome& run) {
  std::smatch m;
  const std::regex line("^L1 density error ([-+0-9.eE]+)\n$");
  EXPECT_TRUE(std::regex_match(run.out, m, line)) << run.out;
  return m.size() == 2 ? std::stod(m[1]) : NAN;
}

// The published states: density 1 ahead of the incident shock, 1.69997 behind it, 2.687234 behind the
// reflected one. The incident shock runs from (0, 1) to the wall at x_r = 1.80403; the reflected one rises
// from (x_r, 0) at 23.27905 degrees to the outflow x = 4.
TEST(HarleyFieldError, UniformDensityMeasuresTheAreasBehindTheShocks) {
  const std::string dir = test::scratchDirectory("HarleyFieldError.Areas");
  meshChannel(dir, 0.04);
  // density 1 everywhere (the inflow state), as a linear field with no slope
  const test::ProgramOutcome sample = test::runProgram(
      dir, kField,
      "linear -ig channel.grid -os one.soln --rho 1,0,0 --rhou 2.9,0,0 --rhov 0,0,0 --energy 5.990714,0,0");
  ASSERT_EQ(sample.exitCode, 0) << sample.out;
  const double xr = 1.80403;
  const double yOut = (4 - xr) * std::tan(23.27905 * std::numbers::pi / 180);
  const double area1 = xr / 2, area3 = (4 - xr) * yOut / 2, area2 = 4 - area1 - area3;
  const double expected = area2 * (1.69997 - 1) + area3 * (2.687234 - 1);
  const double measured =
      printedError(test::runProgram(dir, kField, "oblique-shock -ig channel.grid --l1-error one.soln"));
  // A shock misplaced by a row of cells (0.04 wide along 4.4 of shock length, jumps of 0.7 to 1) would
  // cost about 0.15; the quadrature places it to 1/8 of a cell, and the cells cut on either side cancel
  // on the whole, so the two agree much closer than 2e-3.
  EXPECT_NEAR(measured, expected, 2e-3) << "expected " << expected;
}

TEST(HarleyFieldError, ALinearFieldAgainstItselfIsExact) {
  const std::string dir = test::scratchDirectory("HarleyFieldError.Linear");
  const test::ProgramOutcome points =
      test::runProgram(dir, kField, "linear --domain-points square.input --fill 1");
  ASSERT_EQ(points.exitCode, 0) << points.out;
  ASSERT_EQ(test::runProgram(dir, kHarley, "-i square.input -o square.grid --max-cells 1").exitCode, 0);
  ASSERT_EQ(test::runProgram(dir, kField, "linear -ig square.grid -os lin.soln").exitCode, 0);
  // the grid's linear interpolant of a linear density is the density: nothing but rounding
  EXPECT_LT(printedError(test::runProgram(dir, kField, "linear -ig square.grid --l1-error lin.soln")), 1e-11);
  // and a solution that is off by 0.5 everywhere is off by 0.5 times the area of [-10, 10]^2
  ASSERT_EQ(test::runProgram(dir, kField, "linear -ig square.grid -os up.soln --rho 1.5,0.01,0.02").exitCode,
            0);
  EXPECT_NEAR(printedError(test::runProgram(dir, kField, "linear -ig square.grid --l1-error up.soln")),
              0.5 * 400, 1e-9);
}

TEST(HarleyFieldError, RefusesWhatItCannotMeasure) {
  const std::string dir = test::scratchDirectory("HarleyFieldError.Refusals");
  meshChannel(dir, 0.2);
  test::ProgramOutcome run = test::runProgram(dir, kField, "oblique-shock --l1-error x.soln");
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.out.find("--l1-error needs the grid the solution is on: give -ig GRID"), std::string::npos)
      << run.out;
  run = test::runProgram(dir, kField, "oblique-shock -ig channel.grid --l1-error x.soln -os y.soln");
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.out.find("cannot be combined with -os"), std::string::npos) << run.out;
  run = test::runProgram(dir, kField, "oblique-shock -ig channel.grid --l1-error missing.soln");
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.out.find("harley-field: missing.soln"), std::string::npos) << run.out;
  // a restart_flow.csv whose point is not one of the grid's: named with the first grid point unmatched
  test::writeFile(dir + "/far.csv",
                  "\"PointID\",\"x\",\"y\",\"Density\",\"Momentum_x\",\"Momentum_y\",\"Energy\"\n"
                  "0,9,9,1,2.9,0,6\n");
  run = test::runProgram(dir, kField, "oblique-shock -ig channel.grid --l1-error far.csv");
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.out.find("far.csv"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("point 1"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace harley
