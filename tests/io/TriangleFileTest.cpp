// Triangle's .node, .ele and .poly (io/TriangleFile.h): the exact text of a square with a hole, the .poly
// read back as an input (its curves, markers and hole), regions kept, and one bad file per refusal.
#include <gtest/gtest.h>

#include <sstream>

#include "io/TriangleFile.h"
#include "support/InputErrors.h"

namespace harley {
namespace {

SolverMesh squareWithHole() {
  SolverMesh m;
  m.points = {{0, 0}, {3, 0}, {3, 3}, {0, 3}, {1, 1}, {1, 2}, {2, 2}, {2, 1}};
  m.triangles = {{0, 1, 7}, {0, 7, 4}, {1, 2, 6}, {1, 6, 7}, {2, 3, 5}, {2, 5, 6}, {3, 0, 4}, {3, 4, 5}};
  m.boundary = {{4, 5, 0}, {5, 6, 0}, {6, 7, 0}, {7, 4, 0}, {0, 1, 1}, {1, 2, 1}, {2, 3, 1}, {3, 0, 1}};
  m.markers = {{"wall", MarkerKind::Wall, ""}, {"farfield", MarkerKind::Farfield, ""}};
  return m;
}

TEST(TriangleFile, TheThreeFilesAsTriangleReadsThem) {
  const SolverMesh m = squareWithHole();
  EXPECT_EQ(formatTriangleNode(m),
            "8 2 0 1\n1 0 0 2\n2 3 0 2\n3 3 3 2\n4 0 3 2\n5 1 1 1\n6 1 2 1\n7 2 2 1\n8 2 1 1\n");
  EXPECT_EQ(formatTriangleEle(m),
            "8 3 0\n1 1 2 8\n2 1 8 5\n3 2 3 7\n4 2 7 8\n5 3 4 6\n6 3 6 7\n7 4 1 5\n8 4 5 6\n");
  // The hole's point: beside its leftmost-lowest corner (1,1), the ear (1,2)-(1,1)-(2,1) holds no other
  // corner, so its centroid.
  EXPECT_EQ(formatTrianglePoly(m),
            "0 2 0 1\n8 1\n1 5 6 1\n2 6 7 1\n3 7 8 1\n4 8 5 1\n5 1 2 2\n6 2 3 2\n7 3 4 2\n8 4 1 2\n"
            "1\n1 1.3333333333333333 1.3333333333333333\n");
  EXPECT_EQ(triangleBaseName("out/a.node"), "out/a");
  EXPECT_EQ(triangleBaseName("out/a.poly"), "out/a");
}

TEST(TriangleFile, ThePolyReadsBackAsTheCurvesTheirMarkersAndTheHole) {
  const SolverMesh m = squareWithHole();
  const std::string node = formatTriangleNode(m);
  const PolyInput p = parsePolyText(formatTrianglePoly(m), "a.poly", &node, "a.node");
  ASSERT_EQ(p.input.curves.size(), 2u);
  EXPECT_EQ(p.input.curves[0].points, (std::vector<Point2>{{1, 1}, {1, 2}, {2, 2}, {2, 1}}));
  EXPECT_EQ(p.input.curves[1].points, (std::vector<Point2>{{0, 0}, {3, 0}, {3, 3}, {0, 3}}));
  EXPECT_EQ(p.curveMarkers, (std::vector<long long>{1, 2}));
  EXPECT_EQ(p.input.curves[0].lines.front(), 3u);  // the segment's line in the .poly
  ASSERT_EQ(p.holes.size(), 1u);
  EXPECT_TRUE(p.input.interior.empty());
}

TEST(TriangleFile, InlinePointsZeroBasedNumbersInteriorPointsAndRegionsAreRead) {
  // The outer curve first in the file: it is moved last. Point 4 is on no segment: an interior point.
  const std::string text =
      "# a square\n5 2 1 1\n0 0 0 7 1\n1 4 0 7 1\n2 4 4 7 1\n3 0 4 7 1\n4 1 1 7 0\n"
      "4 1\n0 0 1 5\n1 1 2 5\n2 2 3 5\n3 3 0 5\n0\n2\n0 2 2 3.5 0.1\n1 3 3 1 -1\n";
  const PolyInput p = parsePolyText(text, "b.poly");
  ASSERT_EQ(p.input.curves.size(), 1u);
  EXPECT_EQ(p.input.interior, (std::vector<Point2>{{1, 1}}));
  EXPECT_EQ(p.curveMarkers, (std::vector<long long>{5}));
  ASSERT_EQ(p.regions.size(), 2u);
  EXPECT_EQ(p.regions[0].attribute, 3.5);
  EXPECT_EQ(p.regions[0].maxArea, 0.1);
  EXPECT_FALSE(p.regions[1].maxArea.has_value());  // negative: no constraint
  EXPECT_EQ(p.regions[1].line, 16u);
}

void expectBad(const std::string& text, std::size_t line, const std::vector<std::string>& words) {
  test::expectInputError([&] { (void)parsePolyText(text, "bad.poly"); }, "bad.poly", line, words);
}

TEST(TriangleFile, BadFilesAreRefusedWithFileAndLine) {
  const std::string points = "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n";
  expectBad(points + "3 0\n1 1 2\n2 2 3\n3 3 4\n0\n", 7, {"point 1 ends 1 segment", "closed curves"});
  expectBad(points + "4 0\n1 1 2\n2 2 3\n3 3 9\n4 4 1\n0\n", 9, {"point 9", "out of range"});
  expectBad(points + "4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n1\n1 5 5\n", 12, {"hole point", "no inner curve"});
  expectBad("4 2 0 0\n1 0 0\n3 1 0\n", 3, {"consecutive", "expected 2"});
  expectBad("4 2 0 0\n1 0 0\n2 nan 0\n", 3, {"x", "finite"});
  expectBad("9 2 0 0\n1 0 0\n", 1, {"point count 9", "larger"});
  expectBad("3 2 0 0\n1 0 0\n2 1 0\n", 3, {"ends before point 3"});
  // A square inside a square with no hole point: the inner one would be meshed, which HARLEY does not do.
  const std::string two =
      "8 2 0 0\n1 0 0\n2 4 0\n3 4 4\n4 0 4\n5 1 1\n6 1 2\n7 2 2\n8 2 1\n"
      "8 0\n1 5 6\n2 6 7\n3 7 8\n4 8 5\n5 1 2\n6 2 3\n7 3 4\n8 4 1\n0\n";
  expectBad(two, 11, {"curve 1", "no hole point"});
}

}  // namespace
}  // namespace harley
