// `harley -a` (the manual's Case 4) as a user runs it: the screen output, the questions answered by flags or
// on standard input, the adapted grid and its interpolated solution (read back and checked against the field
// that made the input), the cycles .1 -> .2 -> .3, the encodings kept, and bad input refused with nothing
// written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>

#include "domain/DomainTriangulation.h"
#include "io/GridFile.h"
#include "io/SolutionFile.h"
#include "mesh/GridConversion.h"
#include "refine/Refinement.h"
#include "solution/FlowState.h"
#include "support/RunProgram.h"
#include "support/TestData.h"

namespace harley {
namespace {

namespace fs = std::filesystem;

using Outcome = test::ProgramOutcome;

Outcome harley(const std::string& dir, const std::string& args, const std::string& input = "") {
  return test::runProgram(dir, HARLEY_EXE, args, input);
}

// The channel [0,4] x [0,1] with a square hole, about `cells` cells.
Grid channel(std::size_t cells) {
  const std::vector<Point2> outer{{0, 0}, {4, 0}, {4, 1}, {0, 1}};
  const std::vector<Point2> hole{{2.5, 0.4}, {2.5, 0.6}, {2.7, 0.6}, {2.7, 0.4}};
  Domain d = triangulateDomain({hole, outer}, {false, true}, {}, {});
  RefinementOptions r;
  r.maxCells = cells;
  refineDomain(d, r);
  return gridFromDomain(d.mesh, {d.curves[0].vertices, d.curves[1].vertices});
}

Conserved linear(const Point2& p) {
  return {2.0 + 0.3 * p.x - 0.2 * p.y, 1.0 + 0.1 * p.x, 0.2 * p.y, 10.0 + p.x};
}

Conserved front(const Point2& p) {
  const double s = std::tanh((p.x - 1.0 - 0.5 * p.y) / 0.05);
  return conservedFromPrimitive(1.35 + 0.35 * s, 2.0 - 0.3 * s, 0.1 * s, 1.0 + 0.5 * s, kDefaultGamma);
}

void writeCase(const std::string& dir, const Grid& grid, Conserved (*field)(const Point2&),
               const SolutionEncoding& encoding = {}) {
  writeGridFile(dir + "/case4.grid.1", grid);
  Solution s;
  s.fsmach = 0.85;
  s.alpha = 1.25;
  s.re = 6.5e6;
  s.time = 3.0;
  for (const Point2& p : grid.points) s.values.push_back(field(p));
  writeSolutionFile(dir + "/q.1", s, encoding);
}

std::size_t count(const std::string& out, const char* pattern) {
  std::smatch m;
  if (!std::regex_search(out, m, std::regex(pattern))) return 0;
  return std::stoul(m[1]);
}

TEST(HarleyAdaptCli, Case4PrintsTheManualsLinesAndWritesTheGridAndItsInterpolatedSolution) {
  const std::string dir = test::scratchDirectory("cli_case4");
  const Grid grid = channel(1500);
  writeCase(dir, grid, linear);
  const Outcome r =
      harley(dir,
             "-ig case4.grid.1 -is q.1 -og case4.grid.2 -os q.2 -a -r 6 --power 0.2 --max-cells 4000 "
             "--smooth 0.5 --smooth-iters 2");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  for (const char* line :
       {"Refinement type =    6-> Density Divided Difference", "You have chosen a Max-Min triangulation",
        "Begin grid read", "Number of bc edges = ", "Number of curves = 2", "Grid read complete",
        "Solution read complete", "Freestream Mach Number = 0.8500000",
        "Divided difference refinement measure was chosen",
        "The form of the refinement measure in each cell is:",
        "error measure = max(function divided difference)*(length)^power", "length = sqrt(cell area)",
        "Number of cells so far: ", "Maximum error ", "Just made another pass", "Just made the final pass",
        "Number of unreachable cells was: 0", "Grid write complete", "Solution write complete"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << " in:\n" << r.out;
  EXPECT_EQ(count(r.out, "Number of cells = (\\d+)"), grid.cellCount);
  EXPECT_EQ(count(r.out, "Number of nodes = (\\d+)"), grid.points.size());
  EXPECT_EQ(count(r.out, "Number of edges = (\\d+)"), grid.edgeVertices.size());
  EXPECT_EQ(r.out.find("Enter "), std::string::npos) << "a flag answered every question:\n" << r.out;

  const Grid out = readGridFile(dir + "/case4.grid.2");
  const Solution q = readSolutionFile(dir + "/q.2");
  EXPECT_GE(out.cellCount, 3999u);
  EXPECT_LE(out.cellCount, 4000u);
  EXPECT_EQ(count(r.out, "Number of cells (\\d+)\n"), out.cellCount);
  ASSERT_EQ(q.values.size(), out.points.size());
  // The header is copied; every vertex (the smoothed ones too) carries the linear field at its position.
  EXPECT_EQ(q.fsmach, 0.85);
  EXPECT_EQ(q.alpha, 1.25);
  EXPECT_EQ(q.re, 6.5e6);
  EXPECT_EQ(q.time, 3.0);
  for (std::size_t i = 0; i < out.points.size(); ++i) {
    const Conserved e = linear(out.points[i]);
    ASSERT_NEAR(q.values[i].rho, e.rho, 1e-12) << i;
    ASSERT_NEAR(q.values[i].rhoU, e.rhoU, 1e-12) << i;
    ASSERT_NEAR(q.values[i].rhoV, e.rhoV, 1e-12) << i;
    ASSERT_NEAR(q.values[i].E, e.E, 1e-11) << i;
  }
}

TEST(HarleyAdaptCli, TheQuestionsAreAskedOnStandardInputAndTheCyclesChain) {
  const std::string dir = test::scratchDirectory("cli_case4_cycles");
  writeCase(dir, channel(1200), front);
  // Cycle 1 answered at the prompts: power .05, "0 3000", smoothing .9 and 3 iterations.
  const Outcome one =
      harley(dir, "-ig case4.grid.1 -is q.1 -og case4.grid.2 -os q.2 -a", ".05\n0 3000\n.9\n3\n");
  ASSERT_EQ(one.exitCode, 0) << one.out;
  for (const char* line : {"Enter power[0,1]:", "Enter max error and/or max cells:",
                           "Enter smoothing coefficient [0,1]:", "Enter # of smoothing iterations:"})
    EXPECT_NE(one.out.find(line), std::string::npos) << line << " in:\n" << one.out;
  const Grid g2 = readGridFile(dir + "/case4.grid.2");
  EXPECT_GE(g2.cellCount, 2999u);
  EXPECT_LE(g2.cellCount, 3000u);
  // Cycle 2: the grid output of the first is the grid input of the second; a Sobolev measure, MinMax.
  const Outcome two =
      harley(dir,
             "-ig case4.grid.2 -is q.2 -og case4.grid.3 -os q.3 -a -r 5 -minmax --max-cells 5000 "
             "--smooth 0 --smooth-iters 0");
  ASSERT_EQ(two.exitCode, 0) << two.out;
  EXPECT_NE(two.out.find("Sobolev refinement measure was chosen"), std::string::npos) << two.out;
  EXPECT_NE(two.out.find("You have chosen a Min-Max triangulation"), std::string::npos) << two.out;
  EXPECT_EQ(two.out.find("Enter power"), std::string::npos) << "no power for Sobolev:\n" << two.out;
  EXPECT_EQ(count(two.out, "Number of cells = (\\d+)"), g2.cellCount);
  const Grid g3 = readGridFile(dir + "/case4.grid.3");
  EXPECT_GE(g3.cellCount, 4999u);
  EXPECT_EQ(readSolutionFile(dir + "/q.3").values.size(), g3.points.size());
}

TEST(HarleyAdaptCli, TheOutputKeepsTheInputsEncodingUnlessAskedOtherwise) {
  const std::string dir = test::scratchDirectory("cli_case4_encoding");
  SolutionEncoding sgi;  // what the IRIS wrote: big-endian, here REAL*4
  sgi.realBytes = 4;
  sgi.bigEndian = true;
  writeCase(dir, channel(600), linear, sgi);
  const std::string run = "-ig case4.grid.1 -is q.1 -a --max-cells 1000 --smooth 0 --smooth-iters 0 -og g.2";
  ASSERT_EQ(harley(dir, run + " -os q.2").exitCode, 0);
  EXPECT_EQ(readSolutionFile(dir + "/q.2").encoding, sgi);
  ASSERT_EQ(harley(dir, run + " -os q.2a --solution-format ascii").exitCode, 0);
  EXPECT_EQ(readSolutionFile(dir + "/q.2a").encoding.kind, SolutionEncoding::Kind::Ascii);
  ASSERT_EQ(harley(dir, run + " -os q.2b --solution-format real8-le").exitCode, 0);
  EXPECT_EQ(readSolutionFile(dir + "/q.2b").encoding, SolutionEncoding{});
  // The manual's default output names.
  ASSERT_EQ(harley(dir, "-ig case4.grid.1 -is q.1 -a --max-cells 900 --smooth 0 --smooth-iters 0").exitCode,
            0);
  EXPECT_TRUE(fs::exists(dir + "/grid.dat"));
  EXPECT_TRUE(fs::exists(dir + "/soln.new"));
}

TEST(HarleyAdaptCli, NothingToRefineIsSaid) {
  const std::string dir = test::scratchDirectory("cli_case4_nothing");
  writeCase(dir, channel(500), front);
  const Outcome r =
      harley(dir, "-ig case4.grid.1 -is q.1 -a -r 6 --max-error 10 --smooth 0 --smooth-iters 0");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("Nothing needs refining"), std::string::npos) << r.out;
  EXPECT_EQ(readGridFile(dir + "/grid.dat").cellCount, readGridFile(dir + "/case4.grid.1").cellCount);
}

TEST(HarleyAdaptCli, BadInputIsNamedWithExit1AndNothingIsWritten) {
  const std::string dir = test::scratchDirectory("cli_case4_bad");
  const Grid grid = channel(400);
  writeCase(dir, grid, linear);
  const std::string bytes = test::readFile(dir + "/q.1");
  test::writeFile(dir + "/truncated.q", bytes.substr(0, bytes.size() - 100));
  // A solution of another grid: one point too many.
  Solution extra = readSolutionFile(dir + "/q.1");
  extra.values.push_back(extra.values.back());
  writeSolutionFile(dir + "/extra.q", extra, {});
  Solution negative = readSolutionFile(dir + "/q.1");
  negative.values[7].rho = -1.0;
  writeSolutionFile(dir + "/negative.q", negative, {});
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"truncated.q", "truncated.q: record 3"},
      {"extra.q", "extra.q"},
      {"negative.q", "negative.q"},
      {"missing.q", "missing.q"},
  };
  for (const auto& [file, expected] : cases) {
    const Outcome r =
        harley(dir, "-ig case4.grid.1 -is " + file + " -a --max-cells 900 -og out.grid -os out.q");
    EXPECT_EQ(r.exitCode, 1) << file << ": " << r.out;
    EXPECT_NE(r.out.find("harley: " + expected), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir + "/out.grid")) << file;
    EXPECT_FALSE(fs::exists(dir + "/out.q")) << file;
  }
  EXPECT_NE(harley(dir, "-ig case4.grid.1 -is negative.q -a --max-cells 900").out.find("point 8"),
            std::string::npos);
  const Outcome g = harley(dir, "-ig no.grid -is q.1 -a --max-cells 900 -og out.grid -os out.q");
  EXPECT_EQ(g.exitCode, 1) << g.out;
  EXPECT_NE(g.out.find("no.grid"), std::string::npos) << g.out;
  for (const std::string args : {"-ig case4.grid.1 -a", "-is q.1 -a", "-ig case4.grid.1 -is q.1 -a --power 2",
                                 "-ig case4.grid.1 -is q.1 -a --gamma 0.9"}) {
    const Outcome u = harley(dir, args + " -og out.grid -os out.q");
    EXPECT_EQ(u.exitCode, 2) << args << ": " << u.out;
    EXPECT_FALSE(fs::exists(dir + "/out.grid")) << args;
  }
}

#ifdef HARLEY_CLI_HAS_VTK
TEST(HarleyAdaptCli, AVtuOutputCarriesTheSolutionAsPointDataAndTheMeasureAsCellData) {
  const std::string dir = test::scratchDirectory("cli_case4_vtu");
  writeCase(dir, channel(600), front);
  const Outcome r = harley(dir,
                           "-ig case4.grid.1 -is q.1 -a -r 6 --max-cells 1500 --smooth 0 --smooth-iters 0 "
                           "-og adapted.vtu -og adapted.grid -os q.2");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  // The XML header names the arrays (the data themselves are appended, compressed).
  const std::string vtu = test::readFile(dir + "/adapted.vtu");
  for (const char* name : {"Name=\"rho\"", "Name=\"momentum\"", "Name=\"E\"", "Name=\"p\"", "Name=\"Mach\"",
                           "Name=\"s\"", "Name=\"H\"", "Density Divided Difference", "Name=\"marker\""})
    EXPECT_NE(vtu.find(name), std::string::npos) << name;
  // The cells, then the boundary edges as lines (the same mesh as the grid written beside it).
  const Grid grid = readGridFile(dir + "/adapted.grid");
  EXPECT_EQ(grid.cellCount, count(r.out, "Number of cells (\\d+)\n"));
  EXPECT_NE(vtu.find("NumberOfCells=\"" + std::to_string(grid.cellCount + grid.boundaryEdges.size()) + "\""),
            std::string::npos);
}
#endif

}  // namespace
}  // namespace harley
