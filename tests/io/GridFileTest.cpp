// The grid file, formats.md section 2: exact text, round trips, and one mutation per validation rule.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/CoordinateRange.h"
#include "io/GridFile.h"
#include "support/TestData.h"
#include "util/Errors.h"

namespace harley {
namespace {

constexpr std::uint32_t N = kNoId;

// The unit square split along its diagonal 1 -> 3 (file numbering, 1-based):
//
//   4 ------ 3        cell 1 = (1, 2, 3), cell 2 = (1, 3, 4), both counter-clockwise
//   |  2   / |        boundary edges 1..4 run counter-clockwise with the domain on their left (c2 = 0)
//   |    /   |        edge 5 runs 1 -> 3: cell 2 is on its left, cell 1 on its right
//   |  /   1 |
//   1 ------ 2
Grid twoTriangleSquare() {
  Grid grid;
  grid.cellCount = 2;
  grid.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  grid.edgeVertices = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}};
  grid.edgeCells = {{0, N}, {0, N}, {1, N}, {1, N}, {1, 0}};
  grid.boundaryEdges = {0, 1, 2, 3};
  grid.boundaryCurve = {1, 1, 1, 1};
  grid.curveStart = {0, 4};
  return grid;
}

// formats.md section 2 applied by hand to twoTriangleSquare(), one record per line.
const char* const kTwoTriangleSquareText =
    "2 5 4 4\n"  // n_cells n_edges n_b_edges n_points
    "0 0\n"
    "1 0\n"
    "1 1\n"
    "0 1\n"  // points
    "1 0\n"
    "1 0\n"
    "2 0\n"
    "2 0\n"
    "2 1\n"  // e_to_c: c1 (left) c2 (right)
    "1 2\n"
    "2 3\n"
    "3 4\n"
    "4 1\n"
    "1 3\n"  // e_to_v
    "1\n"
    "2\n"
    "3\n"
    "4\n"  // b_e
    "1 0 0\n"
    "1 0 0\n"
    "1 0 0\n"
    "1 0 0\n"  // b_bc idum1 idum2
    "1\n"      // ncurves
    "1\n"
    "5\n";  // ncpts(1), ncpts(2) = boundary vertices + 1

// The same square with an interior vertex 5 and four cells around it: cell k = (k, k+1, 5). Spoke k -> 5
// has cell k-1 on its left and cell k on its right.
Grid squareWithInteriorPoint() {
  Grid grid;
  grid.cellCount = 4;
  grid.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.3, 0.6}};
  grid.edgeVertices = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 4}, {2, 4}, {3, 4}};
  grid.edgeCells = {{0, N}, {1, N}, {2, N}, {3, N}, {3, 0}, {0, 1}, {1, 2}, {2, 3}};
  grid.boundaryEdges = {0, 1, 2, 3};
  grid.boundaryCurve = {1, 1, 1, 1};
  grid.curveStart = {0, 4};
  return grid;
}

// A square hole (curve 1, clockwise in the file) in a larger square (curve 2, counter-clockwise):
//
//   8 ------------- 7      inner: 1 (1,1)  2 (1,2)  3 (2,2)  4 (2,1)
//   |   2 ----- 3   |      outer: 5 (0,0)  6 (3,0)  7 (3,3)  8 (0,3)
//   |   |       |   |      cells: 1 (5,6,4)  2 (5,4,1)  3 (6,7,3)  4 (6,3,4)
//   |   1 ----- 4   |             5 (7,8,2)  6 (7,2,3)  7 (8,5,1)  8 (8,1,2)
//   5 ------------- 6
Grid squareWithHole() {
  Grid grid;
  grid.cellCount = 8;
  grid.points = {{1, 1}, {1, 2}, {2, 2}, {2, 1}, {0, 0}, {3, 0}, {3, 3}, {0, 3}};
  // Boundary edges: inner 1->2, 2->3, 3->4, 4->1; outer 5->6, 6->7, 7->8, 8->5. Then the eight diagonals.
  grid.edgeVertices = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4},
                       {4, 3}, {5, 2}, {6, 1}, {7, 0}, {5, 3}, {6, 2}, {7, 1}, {4, 0}};
  grid.edgeCells = {{7, N}, {5, N}, {3, N}, {1, N}, {0, N}, {2, N}, {4, N}, {6, N},
                    {1, 0}, {3, 2}, {5, 4}, {7, 6}, {0, 3}, {2, 5}, {4, 7}, {6, 1}};
  grid.boundaryEdges = {0, 1, 2, 3, 4, 5, 6, 7};
  grid.boundaryCurve = {1, 1, 1, 1, 2, 2, 2, 2};
  grid.curveStart = {0, 4, 8};
  return grid;
}

bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

void expectSameGrid(const Grid& actual, const Grid& expected) {
  EXPECT_EQ(actual.cellCount, expected.cellCount);
  ASSERT_EQ(actual.points.size(), expected.points.size());
  for (std::size_t i = 0; i < actual.points.size(); ++i) {
    EXPECT_TRUE(sameBits(actual.points[i].x, expected.points[i].x)) << "point " << i;
    EXPECT_TRUE(sameBits(actual.points[i].y, expected.points[i].y)) << "point " << i;
  }
  EXPECT_EQ(actual.edgeVertices, expected.edgeVertices);
  EXPECT_EQ(actual.edgeCells, expected.edgeCells);
  EXPECT_EQ(actual.boundaryEdges, expected.boundaryEdges);
  EXPECT_EQ(actual.boundaryCurve, expected.boundaryCurve);
  EXPECT_EQ(actual.curveStart, expected.curveStart);
  EXPECT_EQ(actual.curveCount(), expected.curveCount());
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string joinLines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

/// `text` with its 1-based line `line` replaced by `replacement`.
std::string withLine(const std::string& text, std::size_t line, const std::string& replacement) {
  std::vector<std::string> lines = splitLines(text);
  lines.at(line - 1) = replacement;
  return joinLines(lines);
}

/// parseGridText(text) must throw InputError for "grid.dat" at `line` (0: a cell, no line) with `words`;
/// readGridFile the same error from a file holding `text`.
void expectInvalid(const std::string& text, std::size_t line, const std::vector<std::string>& words) {
  SCOPED_TRACE("grid text:\n" + text);
  static const std::string path = test::scratchDirectory("GridFileInvalid") + "/grid.dat";
  test::writeFile(path, text);
  try {
    readGridFile(path);
    ADD_FAILURE() << "readGridFile accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_EQ(error.line(), line) << error.what();
  }
  try {
    parseGridText(text, "grid.dat");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_EQ(error.file(), "grid.dat");
    EXPECT_EQ(error.line(), line) << what;
    const std::string prefix = line > 0 ? "grid.dat:" + std::to_string(line) + ": " : "grid.dat: ";
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
    for (const std::string& word : words) EXPECT_NE(what.find(word), std::string::npos) << what;
  }
}

TEST(GridFile, FormatsTheTwoTriangleSquareExactly) {
  EXPECT_EQ(formatGrid(twoTriangleSquare()), kTwoTriangleSquareText);
}

TEST(GridFile, ParsesTheHandWrittenTextIntoTheHandBuiltGrid) {
  expectSameGrid(parseGridText(kTwoTriangleSquareText, "square.grid"), twoTriangleSquare());
}

TEST(GridFile, ParseOfFormatIsTheSameGridAndFormatIsStable) {
  for (const Grid& grid : {twoTriangleSquare(), squareWithInteriorPoint(), squareWithHole()}) {
    const std::string text = formatGrid(grid);
    const Grid back = parseGridText(text, "g");
    expectSameGrid(back, grid);
    EXPECT_EQ(formatGrid(back), text);
  }
}

TEST(GridFile, SeventeenDigitsMakeCoordinatesBitIdentical) {
  Grid grid = squareWithInteriorPoint();
  grid.points[4] = {0.1 + 0.2, 2.0 / 3.0};
  const std::string text = formatGrid(grid);
  EXPECT_NE(text.find("0.30000000000000004 0.66666666666666663\n"), std::string::npos) << text;
  expectSameGrid(parseGridText(text, "g"), grid);
}

TEST(GridFile, ReaderAcceptsCommentsCommasAndRecordsAcrossLines) {
  const std::string text =
      "! a grid written by hand\n"
      "2, 5, 4, 4   ! n_cells, n_edges, n_b_edges, n_points\n"
      "0.0D0 0 1 0\n1.0 1.0E0 0 1\n"
      "1 0 1 0 2 0 2 0 2 1\n"
      "1,2 2,3 3,4 4,1 1,3\n"
      "1 2 3 4\n"
      "1 0 0  1 7 7  1 0 0\n1 0 0\n"
      "1 1 5\n";
  expectSameGrid(parseGridText(text, "g"), twoTriangleSquare());
}

TEST(GridFile, WriteThenReadTheFile) {
  const std::string dir = test::scratchDirectory("GridFileWrite");
  const std::string path = dir + "/hole.grid";
  writeGridFile(path, squareWithHole());
  EXPECT_EQ(test::readFile(path), formatGrid(squareWithHole()));
  expectSameGrid(readGridFile(path), squareWithHole());
  try {
    writeGridFile(dir + "/missing/dir/out.grid", squareWithHole());
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& error) {
    EXPECT_NE(std::string(error.what()).find(dir + "/missing/dir/out.grid"), std::string::npos);
  }
}

TEST(GridFile, ReadGridFileThrowsInputErrorNamingThePath) {
  const std::string dir = test::scratchDirectory("GridFileRead");
  const std::string path = dir + "/bad.grid";
  test::writeFile(path, withLine(kTwoTriangleSquareText, 10, "1 1"));
  try {
    readGridFile(path);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_EQ(error.line(), 10u);
  }
  EXPECT_THROW(readGridFile(dir + "/missing.grid"), InputError);
}

// Line numbers of kTwoTriangleSquareText: 1 header, 2-5 points, 6-10 e_to_c, 11-15 e_to_v, 16-19 b_e,
// 20-23 b_bc, 24 ncurves, 25-26 ncpts.
const std::string kSquare = kTwoTriangleSquareText;

TEST(GridFile, SyntaxAndIdRangesAreReportedAtTheirLine) {
  expectInvalid("", 1, {"expected the number of cells (n_cells), found end of file"});
  expectInvalid(withLine(kSquare, 1, "2 5 4 x"), 1,
                {"expected the number of points (n_points), found \"x\""});
  expectInvalid(withLine(kSquare, 1, "2 -5 4 4"), 1, {"the number of edges (n_edges)", "cannot be negative"});
  expectInvalid(withLine(kSquare, 2, "nan 0"), 2, {"the x coordinate of point 1", "NaN"});
  expectInvalid(withLine(kSquare, 3, "1 inf"), 3, {"the y coordinate of point 2", "infinite"});
  expectInvalid(withLine(kSquare, 4, "1 1e999"), 4, {"the y coordinate of point 3", "out of range"});
  expectInvalid(withLine(kSquare, 6, "x 0"), 6, {"expected the left cell (c1) of edge 1, found \"x\""});
  expectInvalid(withLine(kSquare, 6, "3 0"), 6, {"the left cell (c1) of edge 1 is 3, out of range (0..2"});
  expectInvalid(withLine(kSquare, 7, "1 -1"), 7, {"the right cell (c2) of edge 2 is -1, out of range"});
  expectInvalid(withLine(kSquare, 11, "1 5"), 11,
                {"the second vertex (v2) of edge 1 is 5, out of range (1..4)"});
  expectInvalid(withLine(kSquare, 12, "0 3"), 12,
                {"the first vertex (v1) of edge 2 is 0, out of range (1..4)"});
  expectInvalid(withLine(kSquare, 16, "6"), 16, {"boundary edge 1 (b_e) is 6, out of range (1..5)"});
  expectInvalid(withLine(kSquare, 20, "0 0 0"), 20, {"the curve number (b_bc) of boundary edge 1 is 0"});
  // idum1 and idum2 are not used: any integer is accepted, so a missing one shifts the records after it.
  expectInvalid(withLine(kSquare, 21, "1 0"), 22,
                {"the curve number (b_bc) of boundary edge 3 is 0, out of range"});
  expectInvalid(withLine(kSquare, 21, "1 0 0.5"), 21,
                {"the second unused field (idum2) of boundary edge 2", "not an integer"});
  expectInvalid(withLine(kSquare, 24, "-1"), 24, {"the number of curves (ncurves)", "cannot be negative"});
  expectInvalid(withLine(kSquare, 26, ""), 25, {"expected ncpts(2), found end of file"});
  expectInvalid(kSquare + "7\n", 27, {"unexpected data after ncpts(2), the last record", "\"7\""});
}

TEST(GridFile, CountsTheFileCannotHoldAreRefused) {
  expectInvalid(withLine(kSquare, 1, "2 5 4 1000000000000"), 1,
                {"the number of points (n_points)", "more than the maximum 4294967294"});
  expectInvalid(withLine(kSquare, 1, "2 5 4 1000000"), 1,
                {"header claims 1000000 points but the file holds at most"});
  expectInvalid(withLine(kSquare, 1, "2 1000000 4 4"), 1,
                {"header claims 1000000 edges but the file holds at most"});
  expectInvalid(withLine(kSquare, 1, "2 10 2 4"), 1,
                {"header claims 4 points, 10 edges and 2 boundary edges"});
  expectInvalid(withLine(kSquare, 1, "4 5 4 4"), 1,
                {"header claims 4 cells but 5 edges can bound at most 3"});
  expectInvalid(withLine(kSquare, 1, "2 5 6 4"), 1, {"header claims 6 boundary edges but only 5 edges"});
  expectInvalid(withLine(kSquare, 24, "100000"), 24, {"ncurves = 100000 needs 100001 ncpts entries"});
}

TEST(GridFile, EdgeRecordsAreChecked) {
  expectInvalid(withLine(kSquare, 6, "0 0"), 6, {"edge 1 has no cell on either side"});
  expectInvalid(withLine(kSquare, 10, "1 1"), 10, {"edge 5 has cell 1 on both sides"});
  expectInvalid(withLine(kSquare, 6, "0 1"), 6,
                {"edge 1 has no cell on its left (c1 = 0, c2 = 1)", "domain on its left"});
  expectInvalid(withLine(kSquare, 15, "1 1"), 15, {"edge 5 runs from vertex 1 to itself"});
}

TEST(GridFile, BoundaryEdgeListIsChecked) {
  expectInvalid(withLine(kSquare, 16, "5"), 16,
                {"boundary edge 1 (b_e) is edge 5, which has cells on both sides (c1 = 2, c2 = 1)"});
  expectInvalid(withLine(kSquare, 17, "1"), 17, {"edge 1 is listed twice in b_e (boundary edges 1 and 2)"});
  // Three boundary edges listed: edge 4 (e_to_c on line 9) is missing from b_e.
  std::vector<std::string> lines = splitLines(kSquare);
  lines[0] = "2 5 3 4";
  lines.erase(lines.begin() + 22);  // b_bc of the fourth boundary edge
  lines.erase(lines.begin() + 18);  // b_e(4)
  expectInvalid(joinLines(lines), 9, {"edge 4 has no cell on its right (c2 = 0) but is not listed in b_e"});
}

TEST(GridFile, CurveNumbersAndRangesAreChecked) {
  expectInvalid(withLine(kSquare, 20, "2 0 0"), 20,
                {"the curve number (b_bc) of boundary edge 1 is 2, out of range (1..1)"});
  expectInvalid(withLine(kSquare, 25, "2"), 25, {"ncpts(1) is 2, not 1"});
  expectInvalid(withLine(kSquare, 26, "6"), 26,
                {"ncpts(2) = 6 makes 5 boundary vertices, more than the 4 points"});
  expectInvalid(withLine(kSquare, 26, "1"), 26, {"ncpts(2) = 1 is not greater than ncpts(1) = 1"});
  expectInvalid(withLine(kSquare, 26, "4"), 18,
                {"boundary edge 3 is edge 3 (3 -> 4) on curve 1, whose vertices are 1..3 (ncpts)"});
  const std::string interior = formatGrid(squareWithInteriorPoint());
  // ncpts(2) = 6 would make the interior vertex 5 a boundary vertex of curve 1, which has 4 edges.
  expectInvalid(withLine(interior, 33, "6"), 32, {"curve 1 has 5 vertices (ncpts) but 4 boundary edges"});
}

// Line numbers of formatGrid(squareWithHole()): 1 header, 2-9 points, 10-25 e_to_c, 26-41 e_to_v, 42-49 b_e,
// 50-57 b_bc, 58 ncurves, 59-61 ncpts.
TEST(GridFile, CurvesAreListedCurveByCurveInBoundaryOrder) {
  const std::string hole = formatGrid(squareWithHole());
  ASSERT_EQ(splitLines(hole).size(), 61u);
  expectInvalid(withLine(hole, 60, "1"), 60, {"ncpts(2) = 1 is not greater than ncpts(1) = 1"});
  expectInvalid(withLine(hole, 61, "5"), 61, {"ncpts(3) = 5 is not greater than ncpts(2) = 5"});
  expectInvalid(withLine(hole, 61, "8"), 48,
                {"boundary edge 7 is edge 7 (7 -> 8) on curve 2, whose vertices are 5..7"});
  // Edge 5 (outer, 5 -> 6) said to be on curve 1, whose vertices are 1..4.
  expectInvalid(withLine(hole, 54, "1 0 0"), 46,
                {"boundary edge 5 is edge 5 (5 -> 6) on curve 1, whose vertices are 1..4"});
  // An inner edge after the outer ones.
  std::vector<std::string> lines = splitLines(hole);
  std::swap(lines[49], lines[56]);
  expectInvalid(joinLines(lines), 51,
                {"boundary edge 2 is on curve 1 but follows one on curve 2", "curve by curve"});
  // Two boundary edges swapped within a curve.
  expectInvalid(
      withLine(withLine(kSquare, 16, "2"), 17, "1"), 17,
      {"boundary edge 2 is edge 1 (1 -> 2), which does not start where the boundary edge before it, "
       "edge 2 (2 -> 3), ends",
       "boundary order"});
  // Edge 4 made 4 -> 2: the chain 1 -> 2 -> 3 -> 4 -> 2 does not return to vertex 1.
  expectInvalid(
      withLine(kSquare, 14, "4 2"), 19,
      {"curve 1 does not close: its last boundary edge, edge 4 (4 -> 2), ends at vertex 2 but its first, "
       "edge 1 (1 -> 2), starts at vertex 1"});
  // Edge 3 made 1 -> 4: vertex 1 would start two boundary edges.
  expectInvalid(withLine(kSquare, 13, "1 4"), 18,
                {"vertex 1 starts two boundary edges, edge 1 (1 -> 2) and edge 3 (1 -> 4)"});
}

TEST(GridFile, CellsMustBeClosedPositiveTriangles) {
  // Edge 3 moved from cell 2 to cell 1: cell 1 has edges 1, 2, 3 and 5.
  expectInvalid(withLine(kSquare, 8, "1 0"), 0, {"cell 1 has 4 edges"});
  const std::string interior = formatGrid(squareWithInteriorPoint());
  // Lines 2-6 points, 7-14 e_to_c. Edges 1 and 3 trade cells: cells 1 and 3 keep three edges each.
  expectInvalid(withLine(withLine(interior, 7, "3 0"), 9, "1 0"), 0,
                {"cell 1: its edges 3, 5 and 6 do not form a closed triangle"});
  // The diagonal's sides swapped: cell 1 would be on the left of 1 -> 3.
  expectInvalid(withLine(kSquare, 10, "1 2"), 0,
                {"cell 1 is inverted or has zero area", "edge 5 (1 -> 3) (line 10) has it on its left (c1)",
                 "vertex 2 is not strictly left of 1 -> 3"});
  // The interior vertex moved onto the bottom side: cell 1 = (1, 2, 5) has zero area.
  expectInvalid(withLine(interior, 6, "0.5 0"), 0, {"cell 1 is inverted or has zero area"});
  // Moved below the square: cell 1 is inverted.
  expectInvalid(withLine(interior, 6, "0.5 -0.25"), 0, {"cell 1 is inverted or has zero area"});
}

TEST(GridFile, SliverDecidedExactly) {
  Grid grid = squareWithInteriorPoint();
  grid.points[4] = {0.5, kSmallestCoordinate};  // the thinnest sliver a grid may hold
  expectSameGrid(parseGridText(formatGrid(grid), "g"), grid);
  grid.points[4] = {0.5, -kSmallestCoordinate};
  expectInvalid(formatGrid(grid), 0, {"cell 1 is inverted or has zero area"});
}

TEST(GridFile, AnEdgeListedTwiceIsRefused) {
  // Edge 5 made a copy of edge 1 (1 -> 2): lines 11-15 hold e_to_v.
  expectInvalid(withLine(kSquare, 15, "1 2"), 15,
                {"edge 5 joins vertices 1 and 2, as edge 1 (line 11) does"});
  expectInvalid(withLine(kSquare, 15, "2 1"), 15,
                {"edge 5 joins vertices 1 and 2, as edge 1 (line 11) does"});
}

TEST(GridFile, EmptyGridRoundTrips) {
  const Grid empty = parseGridText("0 0 0 0\n0\n1\n", "g");
  EXPECT_EQ(empty.curveCount(), 0u);
  EXPECT_EQ(formatGrid(empty), "0 0 0 0\n0\n1\n");
  EXPECT_EQ(formatGrid(Grid{}), "0 0 0 0\n0\n1\n");
}

/// The whitespace-separated tokens of `text`.
std::vector<std::string> tokensOf(const std::string& text) {
  std::vector<std::string> tokens;
  std::istringstream in(text);
  for (std::string token; in >> token;) tokens.push_back(token);
  return tokens;
}

/// Token by token, `a` and `b` hold the same values: the same numbers (compared as doubles, bit for bit, so
/// "1e300" and "1.0000000000000001e+300" agree) or else the same text.
bool sameValues(const std::string& a, const std::string& b) {
  const std::vector<std::string> ta = tokensOf(a), tb = tokensOf(b);
  if (ta.size() != tb.size()) return false;
  for (std::size_t i = 0; i < ta.size(); ++i) {
    char* endA = nullptr;
    char* endB = nullptr;
    const double va = std::strtod(ta[i].c_str(), &endA);
    const double vb = std::strtod(tb[i].c_str(), &endB);
    const bool numbers = *endA == '\0' && *endB == '\0';
    if (numbers ? !sameBits(va, vb) : ta[i] != tb[i]) return false;
  }
  return true;
}

TEST(GridFile, TruncatedOrCorruptedFilesThrowInputErrorNeverCrash) {
  const std::string hole = formatGrid(squareWithHole());
  std::size_t rejected = 0;
  for (std::size_t length = 0; length < hole.size(); ++length) {
    try {
      parseGridText(hole.substr(0, length), "g");
    } catch (const InputError&) {
      ++rejected;
    }
  }
  EXPECT_EQ(rejected, hole.size() - 1);  // only the text without its final newline is still complete

  // Every token replaced in turn, lines kept: each corrupted file is either refused with an InputError
  // ("g:LINE: what", LINE within the file, or "g: what" for a cell) or accepted as exactly what it says,
  // i.e. the grid read holds the file's values (written out again, it gives the same numbers) and reads
  // back as itself. The one exception is idum1 and idum2 of a b_bc record (the only records of three
  // tokens here): unused, any integer is accepted and 0 is written. Anything else (another exception, a
  // crash) fails.
  const std::vector<std::string> lines = splitLines(hole);
  std::size_t refused = 0, accepted = 0;
  for (std::size_t line = 0; line < lines.size(); ++line) {
    const std::vector<std::string> tokens = tokensOf(lines[line]);
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      for (const char* replacement : {"0", "1", "-1", "9", "17", "x", "4294967296", "1e300"}) {
        std::vector<std::string> mutatedLines = lines;
        std::string& mutated = mutatedLines[line];
        mutated.clear();
        for (std::size_t k = 0; k < tokens.size(); ++k)
          mutated += (k > 0 ? " " : "") + (k == i ? std::string(replacement) : tokens[k]);
        const std::string text = joinLines(mutatedLines);
        const bool unusedField = tokens.size() == 3 && i > 0;
        SCOPED_TRACE("line " + std::to_string(line + 1) + ", token " + std::to_string(i + 1) + " made \"" +
                     replacement + "\"");
        try {
          const Grid grid = parseGridText(text, "g");
          ++accepted;
          const std::string back = formatGrid(grid);
          const std::string& expected = unusedField ? hole : text;
          EXPECT_TRUE(sameValues(back, expected)) << "read:\n" << text << "written back:\n" << back;
          expectSameGrid(parseGridText(back, "g"), grid);
        } catch (const InputError& error) {
          ++refused;
          const std::string what = error.what();
          EXPECT_EQ(error.file(), "g") << what;
          EXPECT_LE(error.line(), lines.size()) << what;
          const std::string prefix =
              error.line() > 0 ? "g:" + std::to_string(error.line()) + ": " : std::string("g: ");
          EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
          EXPECT_GT(what.size(), prefix.size() + 10) << "no explanation: " << what;
        } catch (const std::exception& error) {
          ADD_FAILURE() << "not an InputError: " << error.what();
        }
      }
    }
  }
  RecordProperty("mutations_refused", static_cast<int>(refused));
  RecordProperty("mutations_accepted", static_cast<int>(accepted));
  // Most corruptions break a rule; some are valid grids (a token replaced by itself, a point moved where
  // its cells stay positive, an unused field).
  EXPECT_GT(refused, 4 * accepted);
  EXPECT_GT(accepted, 0u);
}

}  // namespace
}  // namespace harley
