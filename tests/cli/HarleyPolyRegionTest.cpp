// Triangle's maximum area per region (issue 19): `harley -i FILE.poly` reads the region list (x y attribute
// maximum-area) as Triangle's -a does and refines so that no cell of the region is larger. Checked from the
// grid written: each cell's three corners gathered from its edges, its area by the shoelace formula in long
// double, and whether it is in the region by the test's own point-in-polygon of its centroid (in the outer
// square, not in the hole). A region point in the hole is refused with the file and line, exit 1, no grid.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <vector>

#include "io/GridFile.h"
#include "support/RunProgram.h"
#include "support/TestData.h"

namespace harley {
namespace {

namespace fs = std::filesystem;

// A 4 x 2 rectangle with a square hole [1, 2] x [0.5, 1.5]: eight points, two closed chains of segments
// (the hole's clockwise), the hole's point, and one region with its attribute and maximum area.
std::string polyText(const std::string& region) {
  return "# Triangle's .poly: points, segments, holes, regions\n"
         "8 2 0 1\n"
         "1 0 0 1\n2 4 0 1\n3 4 2 1\n4 0 2 1\n"
         "5 1 0.5 2\n6 1 1.5 2\n7 2 1.5 2\n8 2 0.5 2\n"
         "8 1\n"
         "1 1 2 1\n2 2 3 1\n3 3 4 1\n4 4 1 1\n"
         "5 5 6 2\n6 6 7 2\n7 7 8 2\n8 8 5 2\n"
         "1\n1 1.5 1\n"
         "1\n" +
         region + "\n";
}

bool inRegion(long double x, long double y) {
  const bool inOuter = x > 0 && x < 4 && y > 0 && y < 2;
  const bool inHole = x > 1 && x < 2 && y > 0.5 && y < 1.5;
  return inOuter && !inHole;
}

TEST(HarleyPolyRegion, NoCellOfTheRegionIsLargerThanItsMaximumArea) {
  const std::string dir = test::scratchDirectory("cli_poly_region");
  test::writeFile(dir + "/holed.poly", polyText("1 3 1 7 0.01"));
  const test::ProgramOutcome r =
      test::runProgram(dir, HARLEY_EXE, "-i holed.poly -o holed.grid --smooth 0 --smooth-iters 0");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const Grid g = readGridFile(dir + "/holed.grid");
  std::vector<std::set<std::uint32_t>> corners(g.cellCount);
  for (std::size_t e = 0; e < g.edgeVertices.size(); ++e)
    for (std::uint32_t c : g.edgeCells[e])
      if (c < g.cellCount) corners[c].insert(g.edgeVertices[e].begin(), g.edgeVertices[e].end());
  std::size_t inside = 0;
  long double largest = 0, total = 0;
  for (std::uint32_t c = 0; c < g.cellCount; ++c) {
    ASSERT_EQ(corners[c].size(), 3u) << "cell " << c;
    std::vector<Point2> p;
    for (std::uint32_t v : corners[c]) p.push_back(g.points[v]);
    const long double area = std::fabs(((long double)p[1].x - p[0].x) * ((long double)p[2].y - p[0].y) -
                                       ((long double)p[2].x - p[0].x) * ((long double)p[1].y - p[0].y)) /
                             2;
    total += area;
    const long double cx = ((long double)p[0].x + p[1].x + p[2].x) / 3;
    const long double cy = ((long double)p[0].y + p[1].y + p[2].y) / 3;
    if (!inRegion(cx, cy)) continue;
    ++inside;
    largest = std::max(largest, area);
  }
  EXPECT_NEAR(double(total), 7.0, 1e-9) << "the cells tile the rectangle less its hole";
  EXPECT_EQ(inside, g.cellCount) << "the region is the whole domain";
  EXPECT_LE(largest, 0.01L);
  EXPECT_GE(g.cellCount, 700u) << "7 units of area in cells of at most 0.01";
  EXPECT_GE(largest, 0.002L) << "the cells are not needlessly small";
}

TEST(HarleyPolyRegion, ARegionPointInTheHoleNamesItsLine) {
  const std::string dir = test::scratchDirectory("cli_poly_region_hole");
  test::writeFile(dir + "/holed.poly", polyText("1 1.5 1 7 0.01"));
  const test::ProgramOutcome r = test::runProgram(dir, HARLEY_EXE, "-i holed.poly -o holed.grid");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("holed.poly:23: the region point (1.5, 1) is not inside the domain (it is in a hole "
                       "or outside the outer curve)"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir + "/holed.grid"));
}

// As in Triangle, an area of 0 or less is no constraint: no size field, and harley asks for its targets.
TEST(HarleyPolyRegion, AnAreaOfZeroOrLessIsNoConstraint) {
  const std::string dir = test::scratchDirectory("cli_poly_region_zero");
  for (const char* area : {"0", "-1"}) {
    test::writeFile(dir + "/holed.poly", polyText(std::string("1 3 1 7 ") + area));
    const test::ProgramOutcome r = test::runProgram(dir, HARLEY_EXE, "-i holed.poly -o holed.grid");
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_EQ(r.out.find("Size field:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Enter max AR and max cells:"), std::string::npos) << r.out;
  }
}

}  // namespace
}  // namespace harley
