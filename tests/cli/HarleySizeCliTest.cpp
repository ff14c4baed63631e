// harley's size-field options (issue 19) as a user runs them: the line saying which field was used, a
// refined grid whose edges follow it (fine at the airfoil, coarse far from it), the options in --help, and
// bad values refused with the option (and curve, or point) named, exit 1 and no grid written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "io/GridFile.h"
#include "io/PointFile.h"
#include "support/RunProgram.h"
#include "support/TestData.h"

namespace harley {
namespace {

namespace fs = std::filesystem;

TEST(HarleySizeCli, AnAttractorRefinesToItsSizeAndSaysWhichField) {
  const std::string dir = test::scratchDirectory("cli_size_attractor");
  const test::ProgramOutcome r = test::runHarley(
      dir, test::case3InputFlag() +
               " -o size.grid --attractor curve:2:0.01:0.1:0.5:2 --smooth 0 --smooth-iters 0");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("\nSize field: min 0.01, max 0.5, grading 1.2\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("# of Points, # of cells, Max Size Ratio-"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("Refinement stopped"), std::string::npos) << r.out;
  const Grid g = readGridFile(dir + "/size.grid");
  // The share of edges in the window, over every edge of the grid (smoothing is off: the grid is the
  // refined mesh): at least the issue's 95%.
  const std::smatch share = [&r] {
    std::smatch m;
    std::regex_search(
        r.out, m, std::regex("\nEdges within \\[0\\.7, 1\\.4\\] of their size: ([0-9.]+)% of ([0-9]+)\n"));
    return m;
  }();
  ASSERT_EQ(share.size(), 3u) << r.out;
  EXPECT_GE(std::stod(share[1]), 95.0) << r.out;
  EXPECT_EQ(std::stoul(share[2]), g.edgeVertices.size()) << r.out;
  const PointInput input = readPointFile(test::sourcePath("examples/case3.input"));
  const std::vector<Point2>& airfoil = input.curves[1].points;
  const auto toAirfoil = [&](const Point2& p) {
    double d = INFINITY;
    for (const Point2& q : airfoil) d = std::min(d, std::hypot(p.x - q.x, p.y - q.y));
    return d;
  };
  double nearLongest = 0, farLongest = 0;
  std::size_t near = 0;
  for (const auto& e : g.edgeVertices) {
    const Point2 a = g.points[e[0]], b = g.points[e[1]];
    const Point2 mid{(a.x + b.x) / 2, (a.y + b.y) / 2};
    const double len = std::hypot(b.x - a.x, b.y - a.y), d = toAirfoil(mid);
    if (d < 0.03) {
      ++near;
      nearLongest = std::max(nearLongest, len);
    } else if (d > 4) {
      farLongest = std::max(farLongest, len);
    }
  }
  EXPECT_GT(near, 500u);
  EXPECT_LE(nearLongest, 0.02) << "edges at the main element follow its size 0.01";
  EXPECT_LE(farLongest, 1.4 * 0.5 * 1.001) << "no edge far away longer than 1.4 times 0.5";
  EXPECT_GE(farLongest, 0.35) << "far away the cells are coarse";
}

// Issue 19's gradation in the result, from a grid harley wrote: every cell's size (its longest edge, from
// the grid's points) against its neighbours' across the grid's interior edges.
struct NeighbourPairs {
  std::size_t cells = 0, pairs = 0, within = 0;  // within: pairs whose ratio is at most 1.2 * 1.1
  long double worst = 0;
  double share() const { return double(within) / double(pairs); }
};

NeighbourPairs neighbourPairs(const std::string& path) {
  const Grid g = readGridFile(path);
  std::vector<long double> longest(g.cellCount, 0);
  for (std::size_t e = 0; e < g.edgeVertices.size(); ++e) {
    const Point2 a = g.points[g.edgeVertices[e][0]], b = g.points[g.edgeVertices[e][1]];
    const long double dx = (long double)b.x - a.x, dy = (long double)b.y - a.y;
    const long double len = std::sqrt(dx * dx + dy * dy);
    for (std::uint32_t c : g.edgeCells[e])
      if (c != kNoId) longest[c] = std::max(longest[c], len);
  }
  NeighbourPairs n;
  n.cells = g.cellCount;
  for (const auto& cells : g.edgeCells) {
    if (cells[0] == kNoId || cells[1] == kNoId) continue;
    const long double q =
        std::max(longest[cells[0]], longest[cells[1]]) / std::min(longest[cells[0]], longest[cells[1]]);
    ++n.pairs;
    n.within += q <= 1.2L * 1.1L;
    n.worst = std::max(n.worst, q);
  }
  std::printf("%s: %zu cells, %zu neighbouring pairs, %.2f%% within 1.32, worst %.3f\n", path.c_str(),
              n.cells, n.pairs, 100.0 * n.share(), double(n.worst));
  return n;
}

// The three elements of examples/case3.input with the threshold attractor of the issue: at least 98% of the
// pairs within the grading ratio plus 10%, every pair within 1.5 times the ratio (docs/user-guide.md,
// "Neighbouring cells"); with --size-smoothing 0 the refinement alone, below 95%.
TEST(HarleySizeCli, NeighbouringCellsInTheGridFollowTheGrading) {
  const std::string dir = test::scratchDirectory("cli_size_neighbours");
  std::string attractors;
  for (int k : {1, 2, 3}) attractors += " --attractor curve:" + std::to_string(k) + ":0.01:0.1:0.5:2";
  const std::string run = test::case3InputFlag() + " --grading 1.2 --smooth 0 --smooth-iters 0" + attractors;
  const test::ProgramOutcome r = test::runHarley(dir, run + " -o g.grid");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const NeighbourPairs smoothed = neighbourPairs(dir + "/g.grid");
  EXPECT_GT(smoothed.cells, 20000u);
  EXPECT_GE(smoothed.share(), 0.98);
  EXPECT_LE(smoothed.worst, 1.5L * 1.2L);

  const test::ProgramOutcome off = test::runHarley(dir, run + " -o off.grid --size-smoothing 0");
  ASSERT_EQ(off.exitCode, 0) << off.out;
  const NeighbourPairs alone = neighbourPairs(dir + "/off.grid");
  EXPECT_LT(alone.share(), 0.95) << "--size-smoothing 0 should leave the refinement's own scatter";
  EXPECT_GT(alone.worst, smoothed.worst);
}

TEST(HarleySizeCli, SizeSmoothingRefusesWhatItCannotDo) {
  const std::string dir = test::scratchDirectory("cli_size_smoothing_bad");
  const std::string run = test::case3InputFlag() + " --attractor curve:2:0.01:0.1:0.5:2 ";
  test::ProgramOutcome r = test::runHarley(dir, run + "-o bad.grid --size-smoothing -1");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("--size-smoothing -1: the sweeps are a whole number from 0 (none) to 100"),
            std::string::npos)
      << r.out;
  r = test::runHarley(dir, run + "-o bad.grid --size-smoothing 1.5");
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("--size-smoothing takes a whole number of sweeps"), std::string::npos) << r.out;
  r = test::runHarley(dir, test::case3InputFlag() + " -o bad.grid --size-smoothing 2");
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("--size-smoothing smooths a mesh refined to a size field"), std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir + "/bad.grid"));
}

TEST(HarleySizeCli, GradingAndACellLimitWithAMinimumAngle) {
  const std::string dir = test::scratchDirectory("cli_size_limit");
  test::ProgramOutcome r =
      test::runHarley(dir, test::case3InputFlag() +
                               " -o g.grid --size-max 0.001 --grading 1.5 --min-angle 25 --max-cells 5000 "
                               "--smooth 0 --smooth-iters 0");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("\nSize field: min 0.001, max 0.001, grading 1.5\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Refinement stopped: maximum number of cells reached"), std::string::npos) << r.out;
  EXPECT_LE(readGridFile(dir + "/g.grid").cellCount, 5000u);
}

TEST(HarleySizeCli, CurveSpacingResamplesTheCurveBeforeMeshing) {
  const std::string dir = test::scratchDirectory("cli_curve_spacing");
  const test::ProgramOutcome r =
      test::runHarley(dir, test::case3InputFlag() +
                               " -o cs.grid --curve-spacing 2:0.02 --curve-spacing 4:curvature:3 "
                               "--max-cells 3000 --smooth 0 --smooth-iters 0");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("Curve 2 resampled: 247 -> (\\d+) points\n"))) << r.out;
  const std::size_t points = std::stoul(m[1]);
  // The main element is about 2.04 long: about 100 segments of 0.02.
  EXPECT_GT(points, 90u);
  EXPECT_LT(points, 115u);
  EXPECT_NE(r.out.find("Reading curve 2 Number of points " + std::to_string(points) + "\n"),
            std::string::npos)
      << r.out;
  // The far-field circle turns by 2 pi: about 3 points per radian, 19 points.
  EXPECT_NE(r.out.find("Curve 4 resampled: 80 -> 19 points\n"), std::string::npos) << r.out;
  const Grid g = readGridFile(dir + "/cs.grid");
  EXPECT_GE(g.curveStart[2] - g.curveStart[1], points);

  const test::ProgramOutcome bad =
      test::runHarley(dir, test::case3InputFlag() + " -o bad.grid --curve-spacing 7:0.1");
  EXPECT_EQ(bad.exitCode, 1) << bad.out;
  EXPECT_NE(bad.out.find("harley: --curve-spacing 7:0.1: there is no curve 7 (the input has 4 curves)\n"),
            std::string::npos)
      << bad.out;
  EXPECT_FALSE(fs::exists(dir + "/bad.grid"));
  const test::ProgramOutcome zero =
      test::runHarley(dir, test::case3InputFlag() + " -o bad.grid --curve-spacing 2:0");
  EXPECT_EQ(zero.exitCode, 1) << zero.out;
  EXPECT_NE(zero.out.find("harley: --curve-spacing 2:0: the spacing must be a positive number\n"),
            std::string::npos)
      << zero.out;
  const test::ProgramOutcome malformed =
      test::runHarley(dir, test::case3InputFlag() + " -o bad.grid --curve-spacing 2");
  EXPECT_EQ(malformed.exitCode, 2) << malformed.out;
  EXPECT_FALSE(fs::exists(dir + "/bad.grid"));
}

TEST(HarleySizeCli, ASizeFieldFileGivesTheSameGridAsItsFlags) {
  const std::string dir = test::scratchDirectory("cli_size_file");
  test::writeFile(dir + "/nlr.size",
                  "# written by hand\nharley-size-field 1\nattractor curve:2:0.01:0.1:0.5:2\ngrading 1.5\n");
  const std::string common = test::case3InputFlag() + " --smooth 0 --smooth-iters 0 ";
  // The flags' scalars win over the file's: --grading 1.3 replaces the file's 1.5.
  const test::ProgramOutcome a =
      test::runHarley(dir, common + "-o file.grid --size-field nlr.size --grading 1.3");
  ASSERT_EQ(a.exitCode, 0) << a.out;
  EXPECT_NE(a.out.find("\nSize field: min 0.01, max 0.5, grading 1.3\n"), std::string::npos) << a.out;
  const test::ProgramOutcome b =
      test::runHarley(dir, common + "-o flags.grid --attractor curve:2:0.01:0.1:0.5:2 --grading 1.3");
  ASSERT_EQ(b.exitCode, 0) << b.out;
  EXPECT_EQ(test::readFile(dir + "/file.grid"), test::readFile(dir + "/flags.grid"));

  test::writeFile(dir + "/bad.size", "harley-size-field 1\nsize-max 0.5\nattractor curve:9:0.01:0.1:0.5:2\n");
  const test::ProgramOutcome c = test::runHarley(dir, common + "-o bad.grid --size-field bad.size");
  EXPECT_EQ(c.exitCode, 1) << c.out;
  EXPECT_NE(c.out.find(
                "harley: --attractor curve:9:0.01:0.1:0.5:2: there is no curve 9 (the input has 4 curves)\n"),
            std::string::npos)
      << c.out;
  test::writeFile(dir + "/worse.size", "harley-size-field 1\nsize-max\n");
  const test::ProgramOutcome d = test::runHarley(dir, common + "-o bad.grid --size-field worse.size");
  EXPECT_EQ(d.exitCode, 1) << d.out;
  EXPECT_NE(d.out.find("harley: worse.size:2: size-max needs a value after it\n"), std::string::npos)
      << d.out;
  EXPECT_FALSE(fs::exists(dir + "/bad.grid"));
}

TEST(HarleySizeCli, HelpListsTheOptions) {
  const test::ProgramOutcome r = test::runHarley(test::scratchDirectory("cli_size_help"), "--help");
  ASSERT_EQ(r.exitCode, 0);
  for (const char* flag :
       {"--size-max H", "--size-min H", "--attractor curve:K:HMIN:D1:HMAX:D2", "--size-box X0,Y0,X1,Y1:H:W",
        "--size-disc X,Y,R:H:W", "--curve-spacing K:H", "--size-expr \"EXPR\"", "--grading R"})
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
}

TEST(HarleySizeCli, BadValuesNameTheOptionExitOneAndWriteNothing) {
  const std::string dir = test::scratchDirectory("cli_size_bad");
  const std::pair<const char*, const char*> cases[] = {
      {"--size-max 0", "harley: --size-max: a size must be a positive number, not 0\n"},
      {"--size-min -0.5", "harley: --size-min: a size must be a positive number, not -0.5\n"},
      {"--size-max 1 --grading 0.8",
       "harley: --grading 0.8: the ratio must be at least 1 (1 keeps the size constant)\n"},
      {"--attractor curve:9:0.01:0.1:0.5:2",
       "harley: --attractor curve:9:0.01:0.1:0.5:2: there is no curve 9 (the input has 4 curves)\n"},
      {"--attractor curve:2:-1:0.1:0.5:2",
       "harley: --attractor curve:2:-1:0.1:0.5:2 (HMIN): a size must be a positive number, not -1\n"},
      {"--size-box 0,0,1,1:0:0.5",
       "harley: --size-box 0,0,1,1:0:0.5: a size must be a positive number, not 0\n"},
      {"--size-disc 0.5,0,0.2:-0.1:0.5",
       "harley: --size-disc 0.5,0,0.2:-0.1:0.5: a size must be a positive number, not -0.1\n"},
      {"--size-expr 'x +'", "harley: --size-expr \"x +\": Unexpected end of expression at position 4\n"},
      {"--size-expr 'foo(x)'",
       "harley: --size-expr \"foo(x)\": Unexpected token \"foo\" found at position 0.\n"},
  };
  for (const auto& [args, message] : cases) {
    const test::ProgramOutcome r = test::runHarley(dir, test::case3InputFlag() + " -o bad.grid " + args);
    EXPECT_EQ(r.exitCode, 1) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(dir + "/bad.grid")) << args;
  }
  // A value at a point: the point is named.
  const test::ProgramOutcome r =
      test::runHarley(dir, test::case3InputFlag() + " -o bad.grid --size-expr '0.1 - x'");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("harley: --size-expr \"0.1 - x\": the size is "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" at ("), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/bad.grid"));
}

TEST(HarleySizeCli, MalformedValuesAreUsageErrors) {
  const std::string dir = test::scratchDirectory("cli_size_malformed");
  const std::pair<const char*, const char*> cases[] = {
      {"--attractor curve:2:0.01",
       "harley: --attractor takes curve:K:HMIN:D1:HMAX:D2 or point:X,Y:HMIN:D1:HMAX:D2"},
      {"--size-disc 0.5,0:0.1:0.5", "harley: --size-disc takes X,Y,R:H:W, not \"0.5,0:0.1:0.5\""},
      {"--size-max big", "harley: --size-max takes a size, and \"big\" is not a number"},
      {"--grading 1.2", "harley: --grading grades a size field: give its parts too"},
  };
  for (const auto& [args, message] : cases) {
    const test::ProgramOutcome r = test::runHarley(dir, test::case3InputFlag() + " -o bad.grid " + args);
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(dir + "/bad.grid")) << args;
  }
}

}  // namespace
}  // namespace harley
