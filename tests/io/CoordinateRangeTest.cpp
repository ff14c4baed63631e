// Inputs the fuzzers found that the readers took and the engine then got wrong, as regression tests named
// after them: coordinates so large (or so small) that the exact predicates overflow (underflow), and a
// curve closed twice, which did not come back the same after writing.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/CoordinateRange.h"
#include "io/GridFile.h"
#include "io/PointFile.h"
#include "support/InputErrors.h"
#include "support/TestData.h"

namespace harley {
namespace {

// fuzz_pipeline: three points at +-1e300 made a mesh whose isValid() failed (products of differences in
// orient2d overflow to infinity and inf - inf is NaN), and harley wrote it out.
TEST(CoordinateRange, PointFileRefusesCoordinatesThePredicatesCannotDecide) {
  test::expectInputError([] { parsePointText("0\n3\n1e300 1e300\n-1e300 1e300\n0 -1e300\n", "c.input"); },
                         "c.input", 3,
                         {"x coordinate of", "1e300", "between 1e-40 and 1e40", "scale the input"});
  test::expectInputError([] { parsePointText("1\n3\n0 0\n1 0\n0 -1e-300\n", "u.input"); }, "u.input", 5,
                         {"y coordinate of point 3", "1e-300"});
  test::expectInputError([] { parsePointText("1\n3\n0 0\n1e41 0\n0 1\n", "v.input"); }, "v.input", 4,
                         {"x coordinate of point 2", "1e41"});
  // The range's ends and 0 are taken.
  const PointInput in = parsePointText("0\n4\n0 0\n1e40 -1e40\n1e-40 -1e-40\n1 1\n", "ok.input");
  EXPECT_EQ(in.interior.size(), 4u);
  EXPECT_TRUE(isDecidableCoordinate(0.0));
  EXPECT_TRUE(isDecidableCoordinate(-kLargestCoordinate));
  EXPECT_FALSE(isDecidableCoordinate(std::nextafter(kLargestCoordinate, 1e300)));
  EXPECT_FALSE(isDecidableCoordinate(std::nextafter(kSmallestCoordinate, 0.0)));
}

TEST(CoordinateRange, GridFileRefusesCoordinatesThePredicatesCannotDecide) {
  // One cell: 1 cell, 3 edges, 3 boundary edges, 3 points; the second point's x is out of range.
  const std::string text =
      "1 3 3 3\n0 0\n1e200 0\n0 1\n1 0\n1 0\n1 0\n1 2\n2 3\n3 1\n1\n2\n3\n1 0 0\n1 0 0\n1 0 0\n1\n1\n4\n";
  test::expectInputError([&] { parseGridText(text, "g.grid"); }, "g.grid", 3,
                         {"x coordinate of point 2", "1e200", "scale the input"});
}

// fuzz_point_file: a curve whose first point was repeated twice at its end kept one repeat, which the writer
// wrote and the next read dropped: write + read did not give back what was read.
TEST(CoordinateRange, CurveEndingInTwoClosingPointsRoundTripsExactly) {
  const PointInput first = parsePointText("1\n5\n0 0\n1 0\n0 1\n0 0\n0 0\n", "twice.input");
  ASSERT_EQ(first.curves.size(), 1u);
  EXPECT_EQ(first.curves[0].points.size(), 3u);
  EXPECT_EQ(first.droppedClosingPoints, 2u);
  const std::string path = test::scratchDirectory("closing_points") + "/again.input";
  writePointFile(path, first);
  const PointInput again = readPointFile(path);
  ASSERT_EQ(again.curves.size(), 1u);
  EXPECT_EQ(again.curves[0].points, first.curves[0].points);
}

}  // namespace
}  // namespace harley
