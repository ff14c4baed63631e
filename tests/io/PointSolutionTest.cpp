// Another solver's solution put on the grid (io/PointSolution.h) and SU2's restart_flow.csv
// (io/RestartCsv.h): columns by name in either separator, points matched by coordinates in any order and
// within the tolerance, repeated points the same point, the first unmatched grid point named.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "io/PointSolution.h"
#include "io/RestartCsv.h"
#include "support/InputErrors.h"

namespace harley {
namespace {

std::vector<Point2> lattice() {
  std::vector<Point2> points;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 5; ++j) points.push_back({0.25 * i, 0.5 * j - 1});
  return points;
}

Conserved valueAt(const Point2& p) { return {1 + p.x, p.x - p.y, 2 * p.y, 4 + p.x * p.y}; }

TEST(PointSolution, PointsInAnyOrderRepeatedAndSlightlyOffAreTheGridsPoints) {
  const std::vector<Point2> grid = lattice();
  PointSolution file;
  file.fileName = "s.vtk";
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < grid.size(); ++i) order.insert(order.end(), {i, i});
  std::shuffle(order.begin(), order.end(), std::mt19937(7));
  for (std::size_t i : order) {
    // A float's rounding of the coordinate (1.5 units is the grid's extent: 1e-6 of it is the tolerance).
    file.points.push_back({double(float(grid[i].x + 1e-7)), double(float(grid[i].y))});
    file.values.push_back(valueAt(grid[i]));
  }
  const Solution s = matchToGrid(file, grid);
  ASSERT_EQ(s.values.size(), grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) EXPECT_EQ(s.values[i], valueAt(grid[i])) << i;
}

TEST(PointSolution, TheNearestOfTwoCloseFilePointsIsTaken) {
  const std::vector<Point2> grid = {{0, 0}, {1, 0}, {0, 1}, {1e-6, 0}};  // extent 1: tolerance 1e-6
  PointSolution file;
  file.fileName = "s.csv";
  for (const Point2& p : {Point2{1e-6, 0}, Point2{0, 0}, Point2{1, 0}, Point2{0, 1}}) {
    file.points.push_back(p);
    file.values.push_back(valueAt(p));
  }
  const Solution s = matchToGrid(file, grid);
  for (std::size_t i = 0; i < grid.size(); ++i) EXPECT_EQ(s.values[i], valueAt(grid[i])) << i;
}

TEST(PointSolution, TheFirstGridPointWithoutAFilePointIsNamed) {
  const std::vector<Point2> grid = lattice();
  PointSolution file;
  file.fileName = "short.csv";
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (i == 3 || i == 9) continue;
    file.points.push_back(i == 12 ? Point2{grid[i].x + 1e-5, grid[i].y} : grid[i]);  // 12 is too far off
    file.values.push_back(valueAt(grid[i]));
  }
  test::expectInputError([&] { matchToGrid(file, grid); }, "short.csv", 0, {"grid point 4 (0, 0.5)"});
  file.points.insert(file.points.begin(), {grid[3], grid[9]});
  file.values.insert(file.values.begin(), {valueAt(grid[3]), valueAt(grid[9])});
  test::expectInputError([&] { matchToGrid(file, grid); }, "short.csv", 0, {"grid point 13 "});
}

TEST(RestartCsv, ColumnsAreFoundByNameWithCommasOrTabs) {
  const PointSolution a = parseRestartCsv(
      "\"PointID\",\"x\",\"y\",\"Density\",\"Momentum_x\",\"Momentum_y\",\"Energy\",\"Pressure\"\n"
      "0, 0.5, -0.25, 1.2, 0.3, -0.1, 2.75, 1\n"
      "1,\t1 ,2,1.5,  0,0,3,1\n",
      "a.csv");
  ASSERT_EQ(a.points.size(), 2u);
  EXPECT_EQ(a.points[0], (Point2{0.5, -0.25}));
  EXPECT_EQ(a.values[0], (Conserved{1.2, 0.3, -0.1, 2.75}));
  EXPECT_EQ(a.values[1], (Conserved{1.5, 0, 0, 3}));
  const PointSolution b = parseRestartCsv(
      "\"PointID\"\t\"Energy\"\t\"y\"\t\"x\"\t\"Momentum_y\"\t\"Momentum_x\"\t\"Density\"\n7\t4\t3\t2\t1\t0."
      "5\t0.25\n",
      "b.csv");
  EXPECT_EQ(b.points[0], (Point2{2, 3}));
  EXPECT_EQ(b.values[0], (Conserved{0.25, 0.5, 1, 4}));
}

TEST(RestartCsv, BadFilesAreRefusedWithFileAndLine) {
  const std::string head = "\"PointID\",\"x\",\"y\",\"Density\",\"Momentum_x\",\"Momentum_y\",\"Energy\"\n";
  test::expectInputError([] { parseRestartCsv("\"PointID\",\"x\",\"y\",\"Density\"\n0,0,0,1\n", "c.csv"); },
                         "c.csv", 1, {"no column \"Momentum_x\""});
  test::expectInputError([&] { parseRestartCsv(head + "0, 1, 2, 1, 0, 0, 2.5\n1, 1, 2, 1, 0\n", "d.csv"); },
                         "d.csv", 3, {"expected 7 fields, found 5"});
  test::expectInputError([&] { parseRestartCsv(head + "0, 1, 2, nan, 0, 0, 2.5\n", "e.csv"); }, "e.csv", 2,
                         {"Density is not a finite number"});
  test::expectInputError([&] { parseRestartCsv(head + "0, 1, 2, 1, 0, 0, x\n", "f.csv"); }, "f.csv", 2,
                         {"Energy is not a finite number: \"x\""});
  test::expectInputError([&] { parseRestartCsv(head, "g.csv"); }, "g.csv", 1, {"no points"});
  test::expectInputError([] { parseRestartCsv("", "h.csv"); }, "h.csv", 0, {"empty"});
}

TEST(RestartCsv, MangledFilesReadOrAreInputErrors) {
  const std::string good =
      "\"PointID\",\"x\",\"y\",\"Density\",\"Momentum_x\",\"Momentum_y\",\"Energy\"\n"
      "0, 0.5, -0.25, 1.2, 0.3, -0.1, 2.75\n1, 1, 2, 1.5, 0, 0, 3\n2, 3, 4, 1, 1, 1, 9\n";
  const std::string alphabet = "0123456789.-+eE \t\n,\"xyDn";
  std::mt19937 random(18);
  std::size_t read = 0, refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = good.substr(0, random() % (good.size() + 1));
    for (int k = 0, edits = 1 + int(random() % 3); k < edits && !text.empty(); ++k)
      text[random() % text.size()] = alphabet[random() % alphabet.size()];
    try {
      const PointSolution s = parseRestartCsv(text, "m.csv");
      ASSERT_FALSE(s.points.empty());
      ASSERT_EQ(s.values.size(), s.points.size());
      for (const Conserved& u : s.values) ASSERT_TRUE(std::isfinite(u.rho) && std::isfinite(u.E)) << text;
      ++read;
    } catch (const InputError& error) {
      ASSERT_EQ(error.file(), "m.csv");
      ++refused;
    }
  }
  EXPECT_GT(read, 10u);  // both outcomes are exercised (a cut line is mostly an error)
  EXPECT_GT(refused, 100u);
}

}  // namespace
}  // namespace harley
