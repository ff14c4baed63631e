// The point / curve input file, formats.md section 1: every layout, every malformed case, exact round trips.
#include <gtest/gtest.h>

#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "geometry/CoordinateRange.h"
#include "io/PointFile.h"
#include "support/InputErrors.h"
#include "support/TestData.h"
#include "util/Errors.h"

// The replacement operators below pair malloc with free correctly; GCC only sees them inlined into
// std::allocator and mistakes the pairing.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

// The largest single allocation made while `gTrackAllocations` is set: proves a huge header count is refused
// before anything is reserved for it.
namespace {
std::atomic<bool> gTrackAllocations{false};
std::atomic<std::size_t> gLargestAllocation{0};
}  // namespace

void* operator new(std::size_t size) {
  if (gTrackAllocations.load(std::memory_order_relaxed)) {
    std::size_t seen = gLargestAllocation.load(std::memory_order_relaxed);
    while (size > seen && !gLargestAllocation.compare_exchange_weak(seen, size)) {
    }
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace harley {
namespace {

using test::expectInputError;

/// parsePointText on `text` must fail at `line` of "case.dat" with every one of `words`.
void expectMalformed(const std::string& text, std::size_t line, const std::vector<std::string>& words) {
  SCOPED_TRACE("text:\n" + text);
  expectInputError([&] { parsePointText(text, "case.dat"); }, "case.dat", line, words);
}

bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

void expectSamePoints(const std::vector<Point2>& actual, const std::vector<Point2>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) {
    EXPECT_TRUE(sameBits(actual[i].x, expected[i].x)) << i << ": " << actual[i].x << " vs " << expected[i].x;
    EXPECT_TRUE(sameBits(actual[i].y, expected[i].y)) << i << ": " << actual[i].y << " vs " << expected[i].y;
  }
}

TEST(PointFile, CaseOnePointCloudLayout) {
  const std::string text =
      "0                     ! No boundary curves\n"
      "4                     ! Number of points to be triangulated\n"
      "0.0 0.0               ! Coordinate pairs (not contiguous)\n"
      "1.0, 0.0\n"
      "1.0D0\t1.0D0\n"
      "0 1\n";
  const PointInput input = parsePointText(text, "case1.input");
  EXPECT_EQ(input.fileName, "case1.input");
  EXPECT_TRUE(input.curves.empty());
  expectSamePoints(input.interior, {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_EQ(input.interiorLines, (std::vector<std::size_t>{3, 4, 5, 6}));
  EXPECT_EQ(input.droppedClosingPoints, 0u);
}

TEST(PointFile, PointCloudSelfCounted) {
  const PointInput input = parsePointText("0\n0 ! self-count\n1 2\n3 4 5 6\n! done\n", "f");
  expectSamePoints(input.interior, {{1, 2}, {3, 4}, {5, 6}});
  EXPECT_EQ(input.interiorLines, (std::vector<std::size_t>{3, 4, 4}));
}

TEST(PointFile, CurvesAndCountedInteriorPoints) {
  const std::string text =
      "2          ! an inner square, then the outer boundary\n"
      "4\n"
      "1 1\n1 2\n2 2\n2 1\n"
      "3\n"
      "0 0\n"
      "3 0\n"
      "0 3\n"
      "2          ! NUMINT\n"
      "0.5 0.5\n"
      "2.5,\n"
      "0.25\n"
      "! trailing comments are fine\n";
  const PointInput input = parsePointText(text, "f");
  ASSERT_EQ(input.curves.size(), 2u);
  expectSamePoints(input.curves[0].points, {{1, 1}, {1, 2}, {2, 2}, {2, 1}});
  EXPECT_EQ(input.curves[0].lines, (std::vector<std::size_t>{3, 4, 5, 6}));
  expectSamePoints(input.curves[1].points, {{0, 0}, {3, 0}, {0, 3}});
  EXPECT_EQ(input.curves[1].lines, (std::vector<std::size_t>{8, 9, 10}));
  expectSamePoints(input.interior, {{0.5, 0.5}, {2.5, 0.25}});
  EXPECT_EQ(input.interiorLines, (std::vector<std::size_t>{12, 13}));
}

TEST(PointFile, InteriorPointsSelfCountedWithNumintZero) {
  const PointInput input = parsePointText("1\n3\n0 0 4 0 0 4\n0\n1 1\n0.5 0.5\n2 1\n", "f");
  ASSERT_EQ(input.curves.size(), 1u);
  expectSamePoints(input.interior, {{1, 1}, {0.5, 0.5}, {2, 1}});
  EXPECT_EQ(input.interiorLines, (std::vector<std::size_t>{5, 6, 7}));
}

TEST(PointFile, NumintAbsentMeansNoInteriorPoints) {
  const PointInput input = parsePointText("1\n3\n0 0\n4 0\n0 4\n! no NUMINT\n", "f");
  ASSERT_EQ(input.curves.size(), 1u);
  EXPECT_TRUE(input.interior.empty());
  EXPECT_TRUE(input.interiorLines.empty());
}

TEST(PointFile, RepeatedClosingPointIsDroppedAndCounted) {
  const PointInput input = parsePointText("2\n5\n1 1\n1 2\n2 2\n2 1\n1 1\n4\n0 0\n3 0\n3 3\n0 3\n", "f");
  ASSERT_EQ(input.curves.size(), 2u);
  expectSamePoints(input.curves[0].points, {{1, 1}, {1, 2}, {2, 2}, {2, 1}});
  EXPECT_EQ(input.curves[0].lines, (std::vector<std::size_t>{3, 4, 5, 6}));
  EXPECT_EQ(input.curves[1].points.size(), 4u);
  EXPECT_EQ(input.droppedClosingPoints, 1u);
}

TEST(PointFile, EveryMalformedCaseNamesFileLineAndProblem) {
  expectMalformed("", 1, {"expected the number of curves, found end of file"});
  expectMalformed("! only a comment\n", 1, {"expected the number of curves, found end of file"});
  expectMalformed("abc\n", 1, {"expected the number of curves, found \"abc\""});
  expectMalformed("-1\n", 1, {"the number of curves", "cannot be negative"});
  expectMalformed("1.5\n", 1, {"the number of curves", "not an integer"});
  expectMalformed("2\n3\n0 0\n1 0\n0 1\nabc\n", 6,
                  {"expected the number of points of curve 2, found \"abc\""});
  expectMalformed("1\n0\n0 0 1 0 0 1\n", 2, {"curve 1 has 0 points"});
  expectMalformed("1\n0\n", 1, {"header claims 1 curves but the file holds at most 0"});
  expectMalformed("1\n-3\n0 0\n", 2, {"the number of points of curve 1", "cannot be negative"});
  expectMalformed("1\n3\n0 0\n1 0\n0\n", 5,
                  {"expected the y coordinate of point 3 (of 3) of curve 1, found end of file"});
  expectMalformed("1\n3\n0 0\n1 0\n", 2, {"curve 1 claims 3 points but the file holds at most 2"});
  expectMalformed("1\n3\n0.0 0.0\n1.0 0.0\n", 4,
                  {"expected the x coordinate of point 3 (of 3) of curve 1, found end of file"});
  expectMalformed("1\n3\n0 0\nnan 0\n0 1\n", 4, {"x coordinate of point 2 (of 3) of curve 1", "NaN"});
  expectMalformed("1\n3\n0 0\n1 -inf\n0 1\n", 4, {"y coordinate of point 2 (of 3) of curve 1", "infinite"});
  expectMalformed("1\n3\n0 0\n1 1e999\n0 1\n", 4, {"y coordinate of point 2", "out of range"});
  expectMalformed("1\n3\n0 0\n1 zero\n0 1\n", 4,
                  {"expected the y coordinate of point 2 (of 3) of curve 1, found \"zero\""});
  expectMalformed("0\n", 1, {"no points"});
  expectMalformed("0\n! nothing\n\n", 1, {"no points"});
  expectMalformed("0\n0\n", 2, {"no points", "empty"});
  expectMalformed("0\n-2\n1 2\n", 2, {"the number of points of the point cloud", "cannot be negative"});
  expectMalformed("0\nx\n1 2\n", 2, {"expected the number of points of the point cloud, found \"x\""});
  expectMalformed("0\n0\n1 2\n3\n", 4,
                  {"expected the y coordinate of point 2, found end of file", "odd number of coordinates"});
  expectMalformed("0\n2\n1 2\n3\n", 4, {"expected the y coordinate of point 2 (of 2), found end of file"});
  expectMalformed("0\n2\n1 2\n3 4\n5 6\n", 5,
                  {"unexpected data after the 2 points of the point cloud", "\"5\""});
  expectMalformed("1\n3\n0 0 4 0 0 4\n2\n1 1\n2 1\n3 1\n", 7,
                  {"unexpected data after the 2 interior points"});
  expectMalformed("1\n3\n0 0 4 0 0 4\nabc\n", 4,
                  {"expected the number of interior points (NUMINT), found \"abc\""});
  expectMalformed("1\n3\n0 0 4 0 0 4\n-1\n", 4, {"NUMINT", "cannot be negative"});
  expectMalformed("1\n3\n0 0 4 0 0 4\n0\n1 1\n2\n", 6,
                  {"y coordinate of interior point 2", "odd number of coordinates"});
  expectMalformed("1\n3\n0 0 4 0 0 4\n0\n1 1\n2 y\n", 6,
                  {"expected the y coordinate of interior point 2, found \"y\""});
  expectMalformed("1\n3\n0 0 4 0 0 4\n3\n1 1\n2 1\n", 4,
                  {"NUMINT claims 3 points but the file holds at most 2"});
  expectMalformed("1\n3\n0 0 4 0 0 4\n3\n1.0 1.0\n2.0 1.0\n", 6,
                  {"expected the x coordinate of interior point 3 (of 3), found end of file"});
}

TEST(PointFile, CountsTheFileCannotHoldAreRefusedBeforeAllocating) {
  struct Case {
    std::string text;
    std::size_t line;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"0\n1000000000000\n1 2\n", 2, "header claims 1000000000000 points but the file holds at most 1"},
      {"1000000000000\n3\n0 0\n", 1, "header claims 1000000000000 curves but the file holds at most"},
      {"2\n1000000000000\n0 0 1 0 0 1\n", 2,
       "curve 1 claims 1000000000000 points but the file holds at most 3"},
      {"1\n3\n0 0 1 0 0 1\n1000000000000\n0.5 0.5\n", 4,
       "NUMINT claims 1000000000000 points but the file holds at most"},
      {"0\n4\n1 2 3 4 5\n", 2, "header claims 4 points but the file holds at most 3"},
  };
  for (const Case& c : cases) {
    const auto start = std::chrono::steady_clock::now();
    gLargestAllocation = 0;
    gTrackAllocations = true;
    try {
      parsePointText(c.text, "tiny.dat");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const InputError& error) {
      gTrackAllocations = false;
      EXPECT_EQ(error.line(), c.line) << error.what();
      EXPECT_NE(std::string(error.what()).find(c.message), std::string::npos) << error.what();
    } catch (const std::bad_alloc&) {
      gTrackAllocations = false;
      ADD_FAILURE() << "std::bad_alloc for " << c.text;
    }
    gTrackAllocations = false;
    EXPECT_LT(gLargestAllocation.load(), 4096u) << c.text;
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(100));
  }
}

TEST(PointFile, ExactCountFillsTheFileExactly) {
  // The tightest file for its count: the bound must not refuse it.
  const PointInput input = parsePointText("0\n3\n1 2 3 4 5 6", "f");
  EXPECT_EQ(input.interior.size(), 3u);
}

TEST(PointFile, ReadPointFileNamesTheFile) {
  const std::string dir = test::scratchDirectory("PointFileRead");
  const std::string path = dir + "/in.dat";
  test::writeFile(path, "1\n3\n0 0\n1 0\n0 one\n");
  expectInputError([&] { readPointFile(path); }, path, 5,
                   {"y coordinate of point 3 (of 3) of curve 1", "\"one\""});
  try {
    readPointFile(dir + "/missing.dat");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), 0u);
    EXPECT_EQ(std::string(error.what()).rfind(dir + "/missing.dat: cannot read", 0), 0u) << error.what();
  }
}

// Awkward doubles within the coordinates the readers take (geometry/CoordinateRange.h; the readers refuse
// the rest, see CoordinateRangeTest): the range's ends and their neighbours, -0, decimals without an exact
// binary form, integers past 2^53.
std::vector<double> awkwardDoubles() {
  return {0.0,
          -0.0,
          kSmallestCoordinate,
          -kSmallestCoordinate,
          std::nextafter(kSmallestCoordinate, 1.0),
          kLargestCoordinate,
          -kLargestCoordinate,
          std::nextafter(kLargestCoordinate, 0.0),
          0.1,
          1.0 / 3.0,
          std::numeric_limits<double>::epsilon(),
          123456789012345678.0,
          9007199254740993.0};
}

std::vector<Point2> randomPoints(std::size_t n, std::mt19937_64& random) {
  std::vector<Point2> points;
  const std::vector<double> awkward = awkwardDoubles();
  const auto next = [&] {
    while (true) {
      // Every bit pattern of a decidable coordinate: any sign and mantissa, any exponent in the range.
      const double value = std::bit_cast<double>(random());
      if (std::isfinite(value) && isDecidableCoordinate(value)) return value;
    }
  };
  for (std::size_t i = 0; i < n; ++i) {
    const double x = i < awkward.size() ? awkward[i] : next();
    points.push_back({x, next()});
  }
  return points;
}

TEST(PointFile, WriteThenReadGivesBitIdenticalDoublesAndWriteAgainIdenticalBytes) {
  // Negative zero survives: the writer prints "-0" and the reader gives -0.0 back.
  std::mt19937_64 random(20240611);
  PointInput input;
  for (std::size_t n : {5, 40}) {
    InputCurve curve;
    curve.points = randomPoints(n, random);
    input.curves.push_back(curve);
  }
  input.interior = randomPoints(500, random);
  const std::string dir = test::scratchDirectory("PointFileRoundTrip");
  const std::string first = dir + "/first.dat";
  const std::string second = dir + "/second.dat";
  writePointFile(first, input);
  const PointInput back = readPointFile(first);
  ASSERT_EQ(back.curves.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) expectSamePoints(back.curves[k].points, input.curves[k].points);
  expectSamePoints(back.interior, input.interior);
  EXPECT_TRUE(std::signbit(back.curves[0].points[1].x));
  EXPECT_EQ(back.droppedClosingPoints, 0u);
  writePointFile(second, back);
  EXPECT_EQ(test::readFile(second), test::readFile(first));
}

TEST(PointFile, PointCloudAndCurvesOnlyRoundTrip) {
  const std::string dir = test::scratchDirectory("PointFileCloudRoundTrip");
  std::mt19937_64 random(7);
  PointInput cloud;
  cloud.interior = randomPoints(100, random);
  writePointFile(dir + "/cloud.dat", cloud);
  const std::string text = test::readFile(dir + "/cloud.dat");
  EXPECT_EQ(text.rfind("0\n100\n", 0), 0u);
  const PointInput cloudBack = readPointFile(dir + "/cloud.dat");
  EXPECT_TRUE(cloudBack.curves.empty());
  expectSamePoints(cloudBack.interior, cloud.interior);

  PointInput curvesOnly;
  curvesOnly.curves.push_back({{{0, 0}, {1, 0}, {0.5, 0.1}}, {}});
  writePointFile(dir + "/curves.dat", curvesOnly);
  EXPECT_EQ(test::readFile(dir + "/curves.dat"), "1\n3\n0 0\n1 0\n0.5 0.10000000000000001\n");
  const PointInput curvesBack = readPointFile(dir + "/curves.dat");
  ASSERT_EQ(curvesBack.curves.size(), 1u);
  expectSamePoints(curvesBack.curves[0].points, curvesOnly.curves[0].points);
  EXPECT_EQ(curvesBack.curves[0].lines, (std::vector<std::size_t>{3, 4, 5}));
  EXPECT_TRUE(curvesBack.interior.empty());
}

TEST(PointFile, WritingIntoAMissingDirectoryThrowsOutputError) {
  const std::string path = test::scratchDirectory("PointFileWriteMissing") + "/no/such/dir/out.dat";
  try {
    writePointFile(path, PointInput{});
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
}

TEST(PointFile, TruncatedAndCorruptedFilesNeverCrash) {
  const std::string valid = "2\n4\n1 1\n1 2\n2 2\n2 1\n4 ! outer\n0 0\n3 0\n3 3\n0 3\n2\n0.5 0.5\n2.5 0.5\n";
  ASSERT_NO_THROW(parsePointText(valid, "f"));
  std::size_t failures = 0;
  for (std::size_t length = 0; length < valid.size(); ++length) {
    for (const char* tail : {"", "x", "-", "1e999", "99999999999999999999", ",", "!"}) {
      const std::string text = valid.substr(0, length) + tail;
      try {
        parsePointText(text, "f");
      } catch (const InputError& error) {
        ++failures;
        EXPECT_GE(error.line(), 1u) << error.what();
      }
    }
  }
  EXPECT_GT(failures, 0u);
}

}  // namespace
}  // namespace harley
