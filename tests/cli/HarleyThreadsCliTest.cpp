// `harley --threads N` and HARLEY_THREADS (issue 20 item 5): a point cloud large enough for the parallel
// steps gives the same screen output and the same cells (as triples of points) with 1 and 2 threads, the
// same message for a bad line, and a bad thread count is a usage error.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "io/GridFile.h"
#include "io/PointFile.h"
#include "mesh/GridConversion.h"
#include "support/Generators.h"
#include "support/RunProgram.h"
#include "support/TestData.h"

namespace harley {
namespace {

using Corner = std::pair<double, double>;

std::set<std::array<Corner, 3>> cellsAsPoints(const Grid& grid) {
  std::set<std::array<Corner, 3>> cells;
  for (const auto& corners : gridCellCorners(grid)) {
    std::array<Corner, 3> c;
    for (int i = 0; i < 3; ++i) c[i] = {grid.points[corners[i]].x, grid.points[corners[i]].y};
    std::sort(c.begin(), c.end());
    cells.insert(c);
  }
  return cells;
}

// 150000 points: above the triangulation's parallel threshold (10^5) and the reader's (2 MB).
std::string writeCloud(const std::string& dir) {
  PointInput input;
  input.interior = test::uniformPoints(150000, 77);
  writePointFile(dir + "/cloud.pts", input);
  return dir + "/cloud.pts";
}

TEST(HarleyThreadsCli, OneAndTwoThreadsGiveTheSameScreenAndTheSameCells) {
  const std::string dir = test::scratchDirectory("cli_threads_same");
  const std::string cloud = writeCloud(dir);
  const auto one = test::runProgram(dir, HARLEY_EXE, "-i " + cloud + " -o one.grid --threads 1");
  const auto two = test::runProgram(dir, HARLEY_EXE, "-i " + cloud + " -o two.grid --threads 2");
  ASSERT_EQ(one.exitCode, 0) << one.out;
  ASSERT_EQ(two.exitCode, 0) << two.out;
  EXPECT_EQ(two.out, one.out);
  const Grid g1 = readGridFile(dir + "/one.grid"), g2 = readGridFile(dir + "/two.grid");
  EXPECT_EQ(g2.cellCount, g1.cellCount);
  EXPECT_EQ(g2.edgeVertices.size(), g1.edgeVertices.size());
  // The hull, the one curve, is numbered first from its smallest point with either numbering.
  ASSERT_EQ(g2.curveStart, g1.curveStart);
  for (std::uint32_t k = 0; k < g1.curveStart[1]; ++k) EXPECT_EQ(g2.points[k], g1.points[k]);
  EXPECT_TRUE(cellsAsPoints(g2) == cellsAsPoints(g1));

  // HARLEY_THREADS=1 is --threads 1: the very same file.
  setenv("HARLEY_THREADS", "1", 1);
  const auto env = test::runProgram(dir, HARLEY_EXE, "-i " + cloud + " -o env.grid");
  unsetenv("HARLEY_THREADS");
  ASSERT_EQ(env.exitCode, 0) << env.out;
  EXPECT_TRUE(test::readFile(dir + "/env.grid") == test::readFile(dir + "/one.grid"));
}

TEST(HarleyThreadsCli, ABadLineIsNamedAlikeWithTwoThreads) {
  const std::string dir = test::scratchDirectory("cli_threads_bad_line");
  std::string text = test::readFile(writeCloud(dir));
  const std::size_t late = text.find('\n', text.size() - 3000) + 1;
  text.insert(late, "0.25 0.x5\n");
  test::writeFile(dir + "/bad.pts", text);
  const auto one = test::runProgram(dir, HARLEY_EXE, "-i bad.pts -o one.grid --threads 1");
  const auto two = test::runProgram(dir, HARLEY_EXE, "-i bad.pts -o two.grid --threads 2");
  EXPECT_EQ(one.exitCode, 1);
  EXPECT_EQ(two.exitCode, 1);
  EXPECT_EQ(two.out, one.out);
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + late, '\n'));
  EXPECT_NE(one.out.find("bad.pts:" + std::to_string(line) + ": "), std::string::npos) << one.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/two.grid"));
}

TEST(HarleyThreadsCli, ABadThreadCountIsAUsageError) {
  const std::string dir = test::scratchDirectory("cli_threads_usage");
  const auto zero = test::runProgram(dir, HARLEY_EXE, "-i x.pts --threads 0");
  EXPECT_EQ(zero.exitCode, 2);
  EXPECT_NE(zero.out.find("harley: --threads takes a thread count 1..1024, not \"0\""), std::string::npos)
      << zero.out;
  setenv("HARLEY_THREADS", "two", 1);
  const auto env = test::runProgram(dir, HARLEY_EXE, "-i x.pts");
  unsetenv("HARLEY_THREADS");
  EXPECT_EQ(env.exitCode, 2);
  EXPECT_NE(env.out.find("harley: HARLEY_THREADS=two: the thread count must be a positive integer"),
            std::string::npos)
      << env.out;
  const auto help = test::runProgram(dir, HARLEY_EXE, "--help");
  EXPECT_NE(help.out.find("--threads N"), std::string::npos);
}

}  // namespace
}  // namespace harley
