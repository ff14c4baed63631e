// harley's boundary-layer options (issue 19) as a user runs them: the first height printed as the issue
// spells it, the per-wall lines, a grid whose cells next to the wall are the layer's (its first points at
// the first height from the wall, measured here from the grid), layers on every element of the three-element
// airfoil, the options in --help, and bad values refused with the option and the curve named, exit 1 and
// no grid written (a layer option without --layers: exit 2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>

#include "io/GridFile.h"
#include "io/PointFile.h"
#include "support/RunProgram.h"
#include "support/TestData.h"

namespace harley {
namespace {

namespace fs = std::filesystem;

double distanceToPolyline(const Point2& p, const std::vector<Point2>& c) {
  double best = INFINITY;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const Point2 &a = c[k], &b = c[(k + 1) % c.size()];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double s = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(p.x - a.x - s * dx, p.y - a.y - s * dy));
  }
  return best;
}

TEST(HarleyLayersCli, YPlusPrintsTheHeightAndEveryElementGrowsALayer) {
  const std::string dir = test::scratchDirectory("cli_layers_case3");
  const test::ProgramOutcome r = test::runHarley(
      dir, test::case3InputFlag() +
               " -o bl.grid --layers 1,2,3 --yplus 1 --reynolds 6e6 --growth 1.2 --max-layers 12 "
               "--min-angle 20 --smooth 0 --smooth-iters 0");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("\nFirst layer height: 4.465e-06\n"), std::string::npos) << r.out;
  for (int k = 1; k <= 3; ++k) {
    const std::regex line("\nBoundary layer on curve " + std::to_string(k) +
                          ": [0-9]+ columns, [0-9]+ to 12 layers, [0-9]+ points\n  fronts stopped: requested "
                          "[0-9]+, outer size [0-9]+, gap [0-9]+, fold [0-9]+, collision [0-9]+, neighbour "
                          "[0-9]+\n");
    EXPECT_TRUE(std::regex_search(r.out, line)) << "curve " << k << "\n" << r.out;
  }
  EXPECT_TRUE(std::regex_search(
      r.out,
      std::regex("\nBoundary layer cells: [0-9]+, first height 4.46[0-9]*e-06 to 4.46[0-9]*e-06, growth "
                 "1.2 to 1.2, largest angle [0-9.]+ \\(99th percentile [0-9.]+\\)\n")))
      << r.out;
  // The grid: points at the first height from each element, and none nearer.
  const Grid g = readGridFile(dir + "/bl.grid");
  const PointInput input = readPointFile(test::sourcePath("examples/case3.input"));
  std::size_t atFirstHeight = 0;
  double nearest = INFINITY;
  for (const Point2& p : g.points) {
    double d = INFINITY;
    for (int k = 0; k < 3; ++k) d = std::min(d, distanceToPolyline(p, input.curves[k].points));
    if (d > 0) nearest = std::min(nearest, d);
    if (std::abs(d - 4.4646e-6) < 0.01 * 4.4646e-6) ++atFirstHeight;
  }
  EXPECT_GT(atFirstHeight, 300u);
  EXPECT_GT(nearest, 0.9 * 4.4646e-6) << "no point nearer the walls than the first layer";
}

TEST(HarleyLayersCli, HelpListsTheOptions) {
  const test::ProgramOutcome r = test::runHarley(test::scratchDirectory("cli_layers_help"), "--help");
  for (const char* flag :
       {"--layers K[,K...]", "--first-height H", "--yplus Y", "--reynolds RE", "--ref-length L", "--growth R",
        "--max-layers N", "--layer-thickness T", "--fan N"})
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
}

TEST(HarleyLayersCli, BadValuesNameTheOptionAndTheCurveExitOneAndWriteNothing) {
  const std::string dir = test::scratchDirectory("cli_layers_bad");
  const std::pair<const char*, const char*> cases[] = {
      {"--layers 2 --first-height 0", "harley: --first-height 0: the height must be positive\n"},
      {"--layers 2 --first-height -1e-5", "harley: --first-height -1e-05: the height must be positive\n"},
      {"--layers 2 --first-height 1e-4 --growth 0.9",
       "harley: --growth 0.9: the growth ratio must be at least 1\n"},
      {"--layers 7 --first-height 1e-4",
       "harley: --layers 7: there is no curve 7 (the input has 4 curves)\n"},
      {"--layers 2 --yplus 1", "harley: --yplus needs the Reynolds number: --reynolds RE\n"},
      {"--layers 2 --yplus 1 --reynolds 6e6 --ref-length -2",
       "harley: --ref-length -2: the reference length must be positive\n"},
      {"--layers 2 --first-height 1e-3 --growth 1.3 --layer-thickness 0.2",
       "harley: --layer-thickness 0.2: the layer cannot fit on curve 2: at its point ("},
      {"--layers 2 --first-height 1e-4 --fan 2.5",
       "harley: --fan 2.5: a whole number from 0 to 10^6 is needed\n"},
      {"--layers 2 --first-height 1e-4 --max-layers 0", "harley: --max-layers 0: grow at least one layer\n"},
  };
  for (const auto& [args, message] : cases) {
    const test::ProgramOutcome r =
        test::runHarley(dir, test::case3InputFlag() + " -o bad.grid --min-angle 20 " + args);
    EXPECT_EQ(r.exitCode, 1) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(dir + "/bad.grid")) << args;
  }
  const test::ProgramOutcome cloud = test::runHarley(dir, "-i '" + test::sourcePath("examples/case1.input") +
                                                              "' -o bad.grid --layers 1 --first-height 1e-3");
  EXPECT_EQ(cloud.exitCode, 1) << cloud.out;
  EXPECT_NE(cloud.out.find("--layers grows boundary layers on a domain's curves, and "), std::string::npos)
      << cloud.out;
  EXPECT_FALSE(fs::exists(dir + "/bad.grid"));
  const test::ProgramOutcome r = test::runHarley(dir, test::case3InputFlag() + " -o bad.grid --growth 1.2");
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("need --layers K[,K...]"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/bad.grid"));
}

}  // namespace
}  // namespace harley
