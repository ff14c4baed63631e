// The `harley` program as a user runs it: the manual's flags and screen output, exit codes, and what is (and
// is not) left on disk, checked through the files it writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>

#include "io/GridFile.h"
#include "io/PointFile.h"
#include "support/Generators.h"
#include "support/RunProgram.h"
#include "support/TestData.h"

namespace harley {
namespace {

namespace fs = std::filesystem;

using Outcome = test::ProgramOutcome;

// Runs harley with `args` in directory `dir`, standard input from /dev/null.
Outcome harley(const std::string& dir, const std::string& args) {
  return test::runProgram(dir, HARLEY_EXE, args);
}

std::string example() { return test::sourcePath("examples/case1.input"); }

std::size_t hullSize(const Grid& g) { return g.curveStart.back(); }

TEST(HarleyCli, Case1PrintsWhatTheManualShowsAndWritesAValidGrid) {
  const std::string dir = test::scratchDirectory("cli_case1");
  const Outcome r = harley(dir, "-i '" + example() + "' -o case1.grid");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("You have chosen a Max-Min triangulation"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Reading curve 1 Number of points 500"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Number of unreachable cells was: 0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Grid write complete"), std::string::npos) << r.out;

  // The counts printed are those of the file, and obey the Euler relation for a convex hull of h points.
  const Grid g = readGridFile(dir + "/case1.grid");
  const std::size_t n = g.points.size(), h = hullSize(g);
  EXPECT_EQ(n, 500u);
  EXPECT_EQ(g.cellCount, 2 * n - h - 2);
  EXPECT_EQ(g.edgeVertices.size(), 3 * n - h - 3);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("Number of cells (\\d+)")));
  EXPECT_EQ(std::stoul(m[1]), g.cellCount);
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("Number of edges (\\d+)")));
  EXPECT_EQ(std::stoul(m[1]), g.edgeVertices.size());
  // The grid holds exactly the input's points.
  const PointInput input = readPointFile(example());
  auto sorted = [](std::vector<Point2> p) {
    std::sort(p.begin(), p.end(),
              [](const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    return p;
  };
  EXPECT_EQ(sorted(g.points), sorted(input.interior));
}

TEST(HarleyCli, UpperCaseFlagsMinMaxAndTheOgSynonym) {
  const std::string dir = test::scratchDirectory("cli_flags");
  Outcome r = harley(dir, "-I '" + example() + "' -OG upper.grid -MINMAX");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("You have chosen a Min-Max triangulation"), std::string::npos) << r.out;
  EXPECT_NO_THROW(readGridFile(dir + "/upper.grid"));
  r = harley(dir, "-i '" + example() + "' -og lower.grid -minmax --order file");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  // MinMax and MaxMin triangulate the same hull: the same counts, other edges.
  const Grid a = readGridFile(dir + "/lower.grid");
  r = harley(dir, "-i '" + example() + "' -O maxmin.grid");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const Grid b = readGridFile(dir + "/maxmin.grid");
  EXPECT_EQ(a.cellCount, b.cellCount);
  EXPECT_NE(a.edgeVertices, b.edgeVertices);
}

TEST(HarleyCli, WritesGridDatByDefault) {
  const std::string dir = test::scratchDirectory("cli_default");
  const Outcome r = harley(dir, "-i '" + example() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir + "/grid.dat"));
}

TEST(HarleyCli, HelpVersionAndUsage) {
  const std::string dir = test::scratchDirectory("cli_help");
  Outcome r = harley(dir, "--help");
  EXPECT_EQ(r.exitCode, 0);
  for (const char* flag :
       {"-i [-I]", "-o [-O, -og]", "-ig [-IG]", "-is [-IS]", "-os [-OS]", "-minmax [-MINMAX]",
        "-p [-partition]", "-a [-adapt]", "-r ival [-refine ival]", "Density Divided Difference"})
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
  r = harley(dir, "-h");
  EXPECT_EQ(r.exitCode, 0);
  r = harley(dir, "--version");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.out.find("harley"), std::string::npos);
  r = harley(dir, "");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.out.find("harley usage"), std::string::npos);
}

TEST(HarleyCli, ThePartitionFlagInEveryFormRunsCase5) {
  // (Case 5 itself is tested in HarleyPartitionCliTest.)
  const std::string dir = test::scratchDirectory("cli_partition_flags");
  const std::string in = " -i '" + example() + "' -o out.grid --partition-dim 1 --partition-type 1";
  for (const std::string flags : {"-p", "-partition", "-P"}) {
    fs::remove(dir + "/out.grid.part.2");
    const Outcome r = harley(dir, flags + in);
    EXPECT_EQ(r.exitCode, 0) << flags << ": " << r.out;
    EXPECT_NE(r.out.find("number of partitions = 2"), std::string::npos) << flags << ": " << r.out;
    EXPECT_TRUE(fs::exists(dir + "/out.grid.part.2")) << flags;
  }
}

TEST(HarleyCli, Case4FlagsOutsideAnAdaptiveRunAreUsageErrors) {
  const std::string dir = test::scratchDirectory("cli_case4_misuse");
  const std::string in = " -i '" + example() + "' -o out.grid";
  for (const std::string flags :
       {"-a", "-adapt", "-A", "-r 3", "-refine 6", "-R 1", "-ig g.grid", "-IG g.grid", "-is q.1", "-IS q.1",
        "-os q.new", "-OS q.new", "--power 0.5", "--max-error 1"}) {
    const Outcome r = harley(dir, flags + in);
    EXPECT_EQ(r.exitCode, 2) << flags << ": " << r.out;
    EXPECT_NE(r.out.find("harley: -"), std::string::npos) << flags << ": " << r.out;
    EXPECT_FALSE(fs::exists(dir + "/out.grid")) << flags;
  }
}

TEST(HarleyCli, Case3AsksTheManualsQuestionsAndStopsAtTheCellLimit) {
  const std::string dir = test::scratchDirectory("cli_case3");
  const std::string in = "-i '" + test::sourcePath("examples/case3.input") + "'";
  // Answers on standard input, as typed at HARLEY's prompts.
  const Outcome asked = test::runProgram(dir, HARLEY_EXE, in + " -o case3.grid", "0, 3001\n/\n/\n");
  const std::string& out = asked.out;
  ASSERT_EQ(asked.exitCode, 0) << out;
  for (const char* line :
       {"Reading curve 1 Number of points 80", "Reading curve 4 Number of points 80",
        "Number of cells so far:", "Maximum cell aspect ratio:", "Enter max AR and max cells:",
        "Just made another pass", "Just made the final pass", "Enter smoothing coefficient [0,1]:",
        "Enter # of smoothing iterations:", "Number of unreachable cells was: 0", "Grid write complete"})
    EXPECT_NE(out.find(line), std::string::npos) << line << " in:\n" << out;
  const Grid g = readGridFile(dir + "/case3.grid");
  EXPECT_GE(g.cellCount, 3000u);
  EXPECT_LE(g.cellCount, 3001u);
  EXPECT_EQ(g.curveCount(), 4u);
  // The same with flags and nothing on standard input: no question waits.
  const Outcome r =
      harley(dir, in + " -o flags.grid --min-angle 25 --max-cells 20000 --smooth 0.5 --smooth-iters 2");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(r.out.find("Enter max AR"), std::string::npos) << r.out;
  EXPECT_NO_THROW(readGridFile(dir + "/flags.grid"));
}

TEST(HarleyCli, Case2InteriorPointsAndNoRefinement) {
  const std::string dir = test::scratchDirectory("cli_case2");
  const Outcome r =
      harley(dir, "-i '" + test::sourcePath("examples/case2.input") + "' -o case2.grid -minmax");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("You have chosen a Min-Max triangulation"), std::string::npos);
  EXPECT_NE(r.out.find("read interior pts, number of pts"), std::string::npos) << r.out;
  const Grid g = readGridFile(dir + "/case2.grid");
  EXPECT_EQ(g.curveCount(), 2u);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("Number of cells so far: (\\d+)")));
  EXPECT_EQ(std::stoul(m[1]), g.cellCount);  // "/" to every question: the mesh as triangulated
}

TEST(HarleyCli, InvalidCurvesAreNamedWithExit1) {
  const std::string dir = test::scratchDirectory("cli_bad_curves");
  test::writeFile(dir + "/eight.input", "1\n4\n0 0\n1 1\n1 0\n0 1\n");
  Outcome r = harley(dir, "-i eight.input -o out.grid");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("eight.input:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("curve 1"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/out.grid"));
  test::writeFile(dir + "/two.input", "1\n2\n0 0\n1 1\n");
  r = harley(dir, "-i two.input -o out.grid");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("at least 3"), std::string::npos) << r.out;
}

TEST(HarleyCli, UsageErrorsExitWith2) {
  const std::string dir = test::scratchDirectory("cli_usage");
  for (const std::string args :
       {"-q", "-i", "-i x -o", "-r", "-r 11 -i x", "-r six -i x", "--order sideways -i x", "-o x",
        "--corner-angle 190 -i x", "--corner-angle -1 -i x", "--corner-angle wide -i x",
        "--curve-boundary 1 -i x", "--curve-boundary 0:straight -i x", "--curve-boundary 1:curly -i x",
        "--curve-boundary x:auto -i x"}) {
    const Outcome r = harley(dir, args);
    EXPECT_EQ(r.exitCode, 2) << args << ": " << r.out;
    EXPECT_NE(r.out.find("harley: "), std::string::npos) << args;
  }
}

TEST(HarleyCli, BadInputGivesFileLineMessageExit1AndLeavesAnExistingOutputAlone) {
  const std::string dir = test::scratchDirectory("cli_bad_input");
  test::writeFile(dir + "/out.grid", "precious\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"0\n3\n0 0\n1 zero\n0 1\n", "bad.input:4:"}, {"0\n4\n0 0\n1 0\n0 1\n", "bad.input:"},
      {"0\n1000000000000\n0 0\n", "bad.input:2:"},  {"0\n5\n0 0\n1 1\n2 2\n3 3\n4 4\n", "straight line"},
      {"0\n3\n1 1\n1 1\n1 1\n", "same point"},      {"", "bad.input"},
  };
  for (const auto& [text, expected] : cases) {
    test::writeFile(dir + "/bad.input", text);
    const Outcome r = harley(dir, "-i bad.input -o out.grid");
    EXPECT_EQ(r.exitCode, 1) << text << r.out;
    EXPECT_NE(r.out.find(expected), std::string::npos) << "expected \"" << expected << "\" in: " << r.out;
    EXPECT_EQ(test::readFile(dir + "/out.grid"), "precious\n");
  }
  const Outcome r = harley(dir, "-i does-not-exist.input -o out.grid");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.out.find("does-not-exist.input"), std::string::npos) << r.out;
}

TEST(HarleyCli, UnwritableOutputIsAnErrorNotACrash) {
  const std::string dir = test::scratchDirectory("cli_unwritable");
  const Outcome r = harley(dir, "-i '" + example() + "' -o no/such/dir/out.grid");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("no/such/dir/out.grid"), std::string::npos) << r.out;
}

TEST(HarleyCli, DuplicatesAreMergedAndReported) {
  const std::string dir = test::scratchDirectory("cli_duplicates");
  test::writeFile(dir + "/dup.input", "0\n0\n0 0\n1 0\n0 1\n1 0\n1 1\n0 0\n");
  const Outcome r = harley(dir, "-i dup.input -o dup.grid");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("Merged 2 duplicate points"), std::string::npos) << r.out;
  EXPECT_EQ(readGridFile(dir + "/dup.grid").points.size(), 4u);
}

}  // namespace
}  // namespace harley

namespace harley {
namespace {

// --curve-boundary and --corner-angle: curve 1 of Case 3 (the slat, a coarse smooth section) takes spline
// points by default and keeps its polygon when asked; a curve number beyond the input's is a usage error.
TEST(HarleyCli, CurveBoundaryChoicesAndTheCornerAngle) {
  const std::string dir = test::scratchDirectory("cli_curve_boundary");
  const std::string input = test::sourcePath("examples/case3.input");
  const std::string refine = " --min-angle 0 --max-cells 20000 --smooth 0 --smooth-iters 0";  // by cell count
  const PointInput in = readPointFile(input);
  const auto slatPointsOffPolygon = [&](const std::string& file) {
    const Grid g = readGridFile(dir + "/" + file);
    const std::vector<Point2>& slat = in.curves[0].points;
    std::size_t off = 0;
    for (std::uint32_t v = g.curveStart[0]; v < g.curveStart[1]; ++v)
      off += test::polygonDistance(g.points[v], slat) > 1e-12;
    return off;
  };
  Outcome r = harley(dir, "-i '" + input + "' -o auto.grid" + refine);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_GT(slatPointsOffPolygon("auto.grid"), 0u);
  r = harley(dir, "-i '" + input + "' -o straight.grid --curve-boundary 1:straight" + refine);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(slatPointsOffPolygon("straight.grid"), 0u);
  // A corner angle of 0 makes every point a corner: the same as straight.
  r = harley(dir, "-i '" + input + "' -o corners.grid --corner-angle 0" + refine);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(slatPointsOffPolygon("corners.grid"), 0u);

  r = harley(dir, "-i '" + input + "' -o never.grid --curve-boundary 5:straight" + refine);
  // A curve the input does not have is a request no run can meet (exit 1, as --attractor's), not a
  // malformed command line (exit 2).
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("--curve-boundary 5: there is no curve 5 (the input has 4 curves)"), std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir + "/never.grid"));
}

}  // namespace
}  // namespace harley
