// The solution file, formats.md section 3: the five encodings against bytes put together here by hand (an
// encoder written apart from the product's), bit-identical round trips, every malformed case with its
// message, checkSolution, and the writer's atomicity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "io/SolutionFile.h"
#include "solution/FlowState.h"
#include "solution/SolutionCheck.h"
#include "support/InputErrors.h"
#include "support/TestData.h"
#include "util/Errors.h"

namespace harley {
namespace {

namespace fs = std::filesystem;
using Kind = SolutionEncoding::Kind;

const SolutionEncoding kLe8{Kind::Binary, 8, false};
const SolutionEncoding kBe8{Kind::Binary, 8, true};
const SolutionEncoding kLe4{Kind::Binary, 4, false};
const SolutionEncoding kBe4{Kind::Binary, 4, true};
const SolutionEncoding kAscii{Kind::Ascii, 8, false};
const SolutionEncoding kBinaryEncodings[] = {kLe8, kBe8, kLe4, kBe4};

std::string describe(const SolutionEncoding& e) {
  if (e.kind == Kind::Ascii) return "ASCII";
  return std::string(e.bigEndian ? "big" : "little") + "-endian REAL*" + std::to_string(e.realBytes);
}

// ---- The oracle: Fortran unformatted sequential records, byte by byte. ----------------------------------

class FortranBytes {
 public:
  explicit FortranBytes(bool bigEndian) : bigEndian_(bigEndian) {}

  // An unsigned integer of `size` bytes, most significant first when big-endian.
  void integer(std::uint64_t value, int size) {
    for (int i = 0; i < size; ++i) {
      const int shift = 8 * (bigEndian_ ? size - 1 - i : i);
      bytes_.push_back(static_cast<char>((value >> shift) & 0xFF));
    }
  }
  void int32(std::int32_t value) { integer(static_cast<std::uint32_t>(value), 4); }
  void real8(double value) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, 8);
    integer(bits, 8);
  }
  void real4(float value) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, 4);
    integer(bits, 4);
  }
  void real(double value, int realBytes) {
    if (realBytes == 8) {
      real8(value);
    } else {
      real4(static_cast<float>(value));
    }
  }
  // A record: marker, what `body` adds, marker (the length of the body unless given).
  void record(const std::function<void(FortranBytes&)>& body, std::int64_t lead = -1,
              std::int64_t trail = -1) {
    FortranBytes inner(bigEndian_);
    body(inner);
    const std::uint64_t length = inner.bytes_.size();
    integer(lead < 0 ? length : static_cast<std::uint64_t>(lead), 4);
    bytes_ += inner.bytes_;
    integer(trail < 0 ? length : static_cast<std::uint64_t>(trail), 4);
  }
  void raw(const std::string& bytes) { bytes_ += bytes; }
  const std::string& bytes() const { return bytes_; }

 private:
  bool bigEndian_;
  std::string bytes_;
};

void headerRecord(FortranBytes& f, const Solution& s, int realBytes) {
  f.record([&](FortranBytes& r) {
    for (double value : {s.fsmach, s.alpha, s.re, s.time}) r.real(value, realBytes);
  });
}

void valuesRecord(FortranBytes& f, const Solution& s, int realBytes) {
  f.record([&](FortranBytes& r) {
    for (const Conserved& u : s.values) r.real(u.rho, realBytes);
    for (const Conserved& u : s.values) r.real(u.rhoU, realBytes);
    for (const Conserved& u : s.values) r.real(u.rhoV, realBytes);
    for (const Conserved& u : s.values) r.real(u.E, realBytes);
  });
}

// formats.md section 3 applied by hand.
std::string oracleFile(const Solution& s, const SolutionEncoding& e) {
  FortranBytes f(e.bigEndian);
  f.record([&](FortranBytes& r) { r.int32(static_cast<std::int32_t>(s.values.size())); });
  headerRecord(f, s, e.realBytes);
  valuesRecord(f, s, e.realBytes);
  return f.bytes();
}

std::uint64_t bits(double value) {
  std::uint64_t b = 0;
  std::memcpy(&b, &value, 8);
  return b;
}

void expectIdentical(const Solution& actual, const Solution& expected) {
  EXPECT_EQ(bits(actual.fsmach), bits(expected.fsmach));
  EXPECT_EQ(bits(actual.alpha), bits(expected.alpha));
  EXPECT_EQ(bits(actual.re), bits(expected.re));
  EXPECT_EQ(bits(actual.time), bits(expected.time));
  ASSERT_EQ(actual.values.size(), expected.values.size());
  for (std::size_t j = 0; j < actual.values.size(); ++j) {
    SCOPED_TRACE("point " + std::to_string(j + 1));
    EXPECT_EQ(bits(actual.values[j].rho), bits(expected.values[j].rho));
    EXPECT_EQ(bits(actual.values[j].rhoU), bits(expected.values[j].rhoU));
    EXPECT_EQ(bits(actual.values[j].rhoV), bits(expected.values[j].rhoV));
    EXPECT_EQ(bits(actual.values[j].E), bits(expected.values[j].E));
  }
}

// Values no decimal or binary shortcut gets right by accident: tiny, huge, subnormal, signed zero, thirds.
Solution awkwardDoubles() {
  Solution s;
  s.fsmach = 0.8;
  s.alpha = -1.25;
  s.re = 6.5e6;
  s.time = 1.0 / 3.0;
  const double denormal = std::numeric_limits<double>::denorm_min();
  s.values = {
      {1e-300, -0.0, 0.0, 2.5},
      {1.0 / 3.0, 4.9406564584124654e-324, -denormal * 12345, std::numeric_limits<double>::max()},
      {0.1, -1e300, 2.2250738585072014e-308, -std::numeric_limits<double>::min()},
      {3.141592653589793, 1e22, -123456789.0123, 1.7976931348623157e308 / 3},
      {1.0, 0.0, 0.0, 2.5},
  };
  return s;
}

// Every value exactly a float: what REAL*4 can carry unchanged.
Solution awkwardFloats() {
  Solution s;
  s.fsmach = 2.9f;
  s.alpha = -0.0f;
  s.re = 1e-45f;  // the smallest subnormal float
  s.time = 16777215.0f;
  s.values = {
      {1.0f / 3.0f, -0.0f, std::numeric_limits<float>::max(), 0.1f},
      {std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::min(), 1e30f, -7.5f},
      {1.4f, 4.2f, 5.6f, 20.0f},
  };
  return s;
}

Solution withEncoding(Solution s, const SolutionEncoding& e) {
  s.encoding = e;
  return s;
}

// ---- Round trips ----------------------------------------------------------------------------------------

TEST(SolutionFile, BinaryReal8IsTheOracleByteForByteAndReadsBackBitIdentical) {
  for (const SolutionEncoding& e : {kLe8, kBe8}) {
    SCOPED_TRACE(describe(e));
    const Solution s = withEncoding(awkwardDoubles(), e);
    const std::string expected = oracleFile(s, e);
    EXPECT_EQ(expected.size(), 3 * 8 + 4 + 32 + 4 * 5 * 8u);
    EXPECT_EQ(formatSolution(s, e), expected);
    const Solution read = parseSolution(expected, "s.bin");
    expectIdentical(read, s);
    EXPECT_EQ(read.encoding, e);
    EXPECT_EQ(formatSolution(read, read.encoding), expected);
  }
}

TEST(SolutionFile, BinaryReal4OfFloatValuesIsTheOracleAndReadsBackBitIdentical) {
  for (const SolutionEncoding& e : {kLe4, kBe4}) {
    SCOPED_TRACE(describe(e));
    const Solution s = withEncoding(awkwardFloats(), e);
    const std::string expected = oracleFile(s, e);
    EXPECT_EQ(expected.size(), 3 * 8 + 4 + 16 + 4 * 3 * 4u);
    EXPECT_EQ(formatSolution(s, e), expected);
    const Solution read = parseSolution(expected, "s.bin");
    expectIdentical(read, s);
    EXPECT_EQ(read.encoding, e);
    EXPECT_EQ(formatSolution(read, read.encoding), expected);
  }
}

TEST(SolutionFile, Real4RoundsEachValueToTheNearestFloat) {
  Solution s = awkwardDoubles();
  // REAL*4 cannot hold 1e300 or DBL_MAX: keep those out, and one value just under the rounding limit.
  s.values[1].E = 3.4028235e38;  // rounds to FLT_MAX
  s.values[2].rhoU = -1e-50;     // underflows to -0
  s.values[3].rhoU = 1e22;
  s.values[3].E = 0x1.fffffefffffffp127;  // above FLT_MAX, nearer it than the halfway point
  for (const SolutionEncoding& e : {kLe4, kBe4}) {
    SCOPED_TRACE(describe(e));
    const std::string written = formatSolution(s, e);
    // The oracle rounds with the conversion of the language (round to nearest, ties to even).
    EXPECT_EQ(written, oracleFile(s, e));
    const Solution read = parseSolution(written, "s.bin");
    ASSERT_EQ(read.values.size(), s.values.size());
    for (std::size_t j = 0; j < s.values.size(); ++j) {
      EXPECT_EQ(bits(read.values[j].rho), bits(static_cast<float>(s.values[j].rho)));
      EXPECT_EQ(bits(read.values[j].E), bits(static_cast<float>(s.values[j].E)));
    }
    EXPECT_EQ(read.values[3].E, std::numeric_limits<float>::max());
    EXPECT_EQ(bits(read.values[2].rhoU), bits(-0.0));
    EXPECT_EQ(bits(read.values[0].rho), bits(0.0));  // 1e-300 is below the subnormal floats
  }
}

TEST(SolutionFile, Real4RefusesValuesBeyondItsRange) {
  for (double big : {1e39, -1e300, std::numeric_limits<double>::max(), 0x1.ffffffp127}) {
    Solution s = awkwardFloats();
    s.values[2].rhoV = big;
    try {
      formatSolution(s, kLe4);
      ADD_FAILURE() << big << " was written as REAL*4";
    } catch (const OutputError& error) {
      const std::string what = error.what();
      EXPECT_NE(what.find("the y momentum (rho*v) at point 3"), std::string::npos) << what;
      EXPECT_NE(what.find("REAL*4"), std::string::npos) << what;
    }
    EXPECT_NO_THROW(formatSolution(s, kLe8));
  }
}

// The writer's ASCII layout (docs/formats.md): n_points, the header line, then one value per line, the
// variables one block after another.
TEST(SolutionFile, AsciiLayoutAndBitIdenticalRoundTrip) {
  const Solution s = withEncoding(awkwardDoubles(), kAscii);
  const std::string text = formatSolution(s, kAscii);
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    lines.push_back(text.substr(start, end - start));
  EXPECT_EQ(start, text.size()) << "the text ends with a newline";
  const std::size_t n = s.values.size();
  ASSERT_EQ(lines.size(), 2 + 4 * n);
  EXPECT_EQ(lines[0], std::to_string(n));
  char header[200];
  std::snprintf(header, sizeof header, "%.17g %.17g %.17g %.17g", s.fsmach, s.alpha, s.re, s.time);
  EXPECT_EQ(lines[1], header);
  for (std::size_t j = 0; j < n; ++j) {
    const double expected[4] = {s.values[j].rho, s.values[j].rhoU, s.values[j].rhoV, s.values[j].E};
    for (std::size_t v = 0; v < 4; ++v) {
      const std::string& line = lines[2 + v * n + j];
      char* end = nullptr;
      const double value = std::strtod(line.c_str(), &end);
      EXPECT_EQ(*end, '\0') << line;
      EXPECT_EQ(bits(value), bits(expected[v])) << "variable " << v << " point " << j + 1 << ": " << line;
    }
  }
  const Solution read = parseSolution(text, "s.txt");
  expectIdentical(read, s);
  EXPECT_EQ(read.encoding, kAscii);
  EXPECT_EQ(formatSolution(read, read.encoding), text);
}

TEST(SolutionFile, AnEncodingConvertsToAnyOther) {
  const Solution s = withEncoding(awkwardFloats(), kBe4);
  for (const SolutionEncoding& e : {kLe8, kBe8, kLe4, kBe4, kAscii}) {
    SCOPED_TRACE(describe(e));
    const Solution read = parseSolution(formatSolution(s, e), "s");
    expectIdentical(read, s);
    EXPECT_EQ(read.encoding, e);
  }
}

TEST(SolutionFile, EncodingIsToldFromTheFirstMarkerAndRecord2) {
  Solution s;
  s.values = {{1, 2, 3, 4}};
  for (const SolutionEncoding& e : kBinaryEncodings) {
    SCOPED_TRACE(describe(e));
    const std::string bytes = oracleFile(s, e);
    // Little-endian files start 04 00 00 00, big-endian ones 00 00 00 04.
    EXPECT_EQ(bytes.substr(0, 4), e.bigEndian ? std::string("\0\0\0\4", 4) : std::string("\4\0\0\0", 4));
    EXPECT_EQ(parseSolution(bytes, "s").encoding, e);
  }
  // Text starting with digits, blanks or a comment is ASCII.
  for (const char* text :
       {"1 0 0 0 0 1 2 3 4", "  1\n0 0 0 0\n1\n2\n3\n4\n", "! a comment\n1\n0,0,0,0\n1 2 3 4",
        "\t1 0 0 0 0 1 2 3 4\n", "4 0 0 0 0\n1 1 1 1\n2 2 2 2\n3 3 3 3\n4 4 4 4\n"}) {
    SCOPED_TRACE(text);
    EXPECT_EQ(parseSolution(text, "s").encoding, kAscii);
  }
}

TEST(SolutionFile, HandMadeAsciiFile) {
  // Comments, commas, a Fortran D exponent, records across lines, one point per line as a person might.
  const std::string text =
      "! channel inflow, three points\n"
      "3\n"
      "2.9, 0.0 , 1.0D+06\n"
      "  0.5   ! time\n"
      "1.0 1.0 1.69997\n"
      "2.9 2.9 4.4443\n"
      "0 -0.0 -0.86072\n"
      "6.0 6.0 1.0D+01\n";
  const Solution s = parseSolution(text, "inflow.txt");
  EXPECT_EQ(s.fsmach, 2.9);
  EXPECT_EQ(s.alpha, 0.0);
  EXPECT_EQ(s.re, 1e6);
  EXPECT_EQ(s.time, 0.5);
  ASSERT_EQ(s.values.size(), 3u);
  EXPECT_EQ(s.values[2].rho, 1.69997);
  EXPECT_EQ(s.values[2].rhoU, 4.4443);
  EXPECT_EQ(s.values[2].rhoV, -0.86072);
  EXPECT_EQ(s.values[2].E, 10.0);
  EXPECT_EQ(bits(s.values[1].rhoV), bits(-0.0));
  EXPECT_EQ(s.values[0].E, 6.0);
  EXPECT_EQ(s.encoding, kAscii);
  EXPECT_NO_THROW(checkSolution(s, 3, 1.4, "inflow.txt"));
}

TEST(SolutionFile, WriteThenReadTheFile) {
  const std::string dir = test::scratchDirectory("SolutionWriteRead");
  for (const SolutionEncoding& e : {kLe8, kBe8, kLe4, kBe4, kAscii}) {
    SCOPED_TRACE(describe(e));
    const Solution s = withEncoding(awkwardFloats(), e);
    const std::string path = dir + "/soln.new";
    writeSolutionFile(path, s, e);
    EXPECT_EQ(test::readFile(path), formatSolution(s, e));
    if (e.kind == Kind::Binary) {
      EXPECT_EQ(test::readFile(path), oracleFile(s, e));
    }
    expectIdentical(readSolutionFile(path), s);
    EXPECT_EQ(readSolutionFile(path).encoding, e);
  }
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"soln.new"});
}

// ---- Malformed binary files -----------------------------------------------------------------------------

Solution smallSolution() {
  Solution s;
  s.fsmach = 0.5;
  s.values = {{1, 0.1, 0.2, 2.5}, {1.1, 0.3, 0.4, 2.6}, {1.2, 0.5, 0.6, 2.7}};
  return s;
}

void expectRecordError(const std::string& bytes, int record, const std::vector<std::string>& words) {
  std::vector<std::string> all = words;
  all.push_back("s.bin: record " + std::to_string(record) + ": ");
  test::expectInputError([&] { parseSolution(bytes, "s.bin"); }, "s.bin", 0, all);
}

TEST(SolutionFile, ReadSolutionFileNamesTheFileItCannotOpen) {
  const std::string dir = test::scratchDirectory("SolutionCannotOpen");
  test::expectInputError([&] { readSolutionFile(dir + "/missing.bin"); }, dir + "/missing.bin", 0,
                         {"cannot read", "No such file"});
  test::expectInputError([&] { readSolutionFile(dir); }, dir, 0, {"cannot read", "directory"});
  test::writeFile(dir + "/empty.bin", "");
  test::expectInputError([&] { readSolutionFile(dir + "/empty.bin"); }, dir + "/empty.bin", 0, {"empty"});
}

TEST(SolutionFile, TruncatedRecordsNameTheRecordAndTheBytesLeft) {
  for (const SolutionEncoding& e : kBinaryEncodings) {
    SCOPED_TRACE(describe(e));
    const std::string file = oracleFile(smallSolution(), e);
    const std::size_t r = static_cast<std::size_t>(e.realBytes);
    const std::size_t record2 = 12, record3 = record2 + 8 + 4 * r;
    expectRecordError(file.substr(0, 6), 1, {"truncated", "the marker says 4 bytes, 2 are left"});
    expectRecordError(file.substr(0, 10), 1, {"truncated", "trailing marker", "2 are left"});
    expectRecordError(file.substr(0, record2), 2, {"missing", "ends after record 1"});
    expectRecordError(file.substr(0, record2 + 3), 2, {"truncated", "leading marker", "3 are left"});
    expectRecordError(file.substr(0, record2 + 4 + 5), 2,
                      {"truncated", "the marker says " + std::to_string(4 * r) + " bytes, 5 are left"});
    expectRecordError(file.substr(0, record3), 3, {"missing", "ends after record 2"});
    expectRecordError(file.substr(0, record3 + 4 + 12 * r - 1), 3,
                      {"truncated", "the marker says " + std::to_string(12 * r) + " bytes, " +
                                        std::to_string(12 * r - 1) + " are left"});
    expectRecordError(file.substr(0, file.size() - 1), 3, {"truncated", "trailing marker", "3 are left"});
  }
}

TEST(SolutionFile, TheIssuesExampleOfATruncatedRecord3) {
  Solution s;
  s.values.assign(1000, Conserved{1.0, 0.0, 0.0, 2.5});
  const std::string file = oracleFile(s, kBe8);
  const std::size_t record3Data = 12 + 40 + 4;
  expectRecordError(file.substr(0, record3Data + 1200), 3,
                    {"truncated: the marker says 32000 bytes, 1200 are left"});
}

TEST(SolutionFile, MarkersThatDisagreeAreRefused) {
  const Solution s = smallSolution();
  for (const SolutionEncoding& e : kBinaryEncodings) {
    SCOPED_TRACE(describe(e));
    const int r = e.realBytes;
    {
      FortranBytes f(e.bigEndian);
      f.record([&](FortranBytes& b) { b.int32(3); }, 4, 5);
      expectRecordError(f.bytes(), 1, {"the leading marker says 4 bytes, the trailing marker 5"});
    }
    {
      FortranBytes f(e.bigEndian);
      f.record([&](FortranBytes& b) { b.int32(3); });
      f.record(
          [&](FortranBytes& b) {
            for (int k = 0; k < 4; ++k) b.real(0.5, r);
          },
          4 * r, 0);
      valuesRecord(f, s, r);
      expectRecordError(
          f.bytes(), 2,
          {"the leading marker says " + std::to_string(4 * r) + " bytes, the trailing marker 0"});
    }
    {
      FortranBytes f(e.bigEndian);
      f.record([&](FortranBytes& b) { b.int32(3); });
      headerRecord(f, s, r);
      f.record(
          [&](FortranBytes& b) {
            for (int k = 0; k < 12; ++k) b.real(1.0, r);
          },
          12 * r, 12 * r + 256);
      expectRecordError(f.bytes(), 3,
                        {"the leading marker says " + std::to_string(12 * r) +
                         " bytes, the trailing marker " + std::to_string(12 * r + 256)});
    }
  }
}

TEST(SolutionFile, RecordsOfTheWrongLengthAreRefused) {
  const Solution s = smallSolution();
  for (const bool big : {false, true}) {
    SCOPED_TRACE(big ? "big-endian" : "little-endian");
    {
      // n_points as an 8-byte integer (a compiler's default INTEGER*8): the first marker is 8.
      FortranBytes f(big);
      f.record([&](FortranBytes& b) { b.integer(3, 8); });
      headerRecord(f, s, 8);
      valuesRecord(f, s, 8);
      expectRecordError(f.bytes(), 1, {"the leading marker says 8 bytes", "not 4", "n_points"});
    }
    {
      // Record 2 with three reals only.
      FortranBytes f(big);
      f.record([&](FortranBytes& b) { b.int32(3); });
      f.record([&](FortranBytes& b) {
        for (int k = 0; k < 3; ++k) b.real8(0.5);
      });
      valuesRecord(f, s, 8);
      expectRecordError(f.bytes(), 2, {"24 bytes", "16 bytes as REAL*4 or 32 as REAL*8"});
    }
    for (const int r : {4, 8}) {
      // Record 3 one point short: the file could hold what n_points says, the marker disagrees.
      FortranBytes f(big);
      f.record([&](FortranBytes& b) { b.int32(3); });
      headerRecord(f, s, r);
      f.record([&](FortranBytes& b) {
        for (int k = 0; k < 8; ++k) b.real(1.0, r);
      });
      f.raw(std::string(64, '\0'));
      expectRecordError(
          f.bytes(), 3,
          {"the record is " + std::to_string(8 * r) + " bytes long", "n_points = 3",
           "REAL*" + std::to_string(r), "4 x 3 x " + std::to_string(r) + " = " + std::to_string(12 * r)});
    }
  }
}

TEST(SolutionFile, PointCountsMustBePositiveAndFitTheFile) {
  const Solution s = smallSolution();
  for (const SolutionEncoding& e : kBinaryEncodings) {
    SCOPED_TRACE(describe(e));
    for (const std::int32_t n : {0, -3, std::numeric_limits<std::int32_t>::min()}) {
      FortranBytes f(e.bigEndian);
      f.record([&](FortranBytes& b) { b.int32(n); });
      headerRecord(f, s, e.realBytes);
      valuesRecord(f, s, e.realBytes);
      expectRecordError(f.bytes(), 1, {"n_points is " + std::to_string(n), "at least one point"});
    }
    // A count far beyond what the file holds: refused, not allocated.
    for (const std::int32_t n : {1 << 30, std::numeric_limits<std::int32_t>::max(), 4}) {
      FortranBytes f(e.bigEndian);
      f.record([&](FortranBytes& b) { b.int32(n); });
      headerRecord(f, s, e.realBytes);
      valuesRecord(f, s, e.realBytes);
      expectRecordError(f.bytes(), 1, {"n_points = " + std::to_string(n), "more than the file can hold"});
    }
  }
}

TEST(SolutionFile, TrailingBytesAfterRecord3AreRefused) {
  for (const SolutionEncoding& e : kBinaryEncodings) {
    SCOPED_TRACE(describe(e));
    const std::string file = oracleFile(smallSolution(), e);
    expectRecordError(file + std::string(1, '\0'), 3, {"the last record, yet 1 more bytes follow it"});
    expectRecordError(file + file, 3, {std::to_string(file.size()) + " more bytes follow"});
  }
}

TEST(SolutionFile, NanAndInfiniteValuesNameTheVariableAndThePoint) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const SolutionEncoding& e : kBinaryEncodings) {
    SCOPED_TRACE(describe(e));
    const int r = e.realBytes;
    {
      Solution s = smallSolution();
      s.re = -inf;
      FortranBytes f(e.bigEndian);
      f.record([&](FortranBytes& b) { b.int32(3); });
      headerRecord(f, s, r);
      valuesRecord(f, s, r);
      expectRecordError(f.bytes(), 2, {"re is infinite"});
    }
    const char* const names[] = {"the density (rho)", "the x momentum (rho*u)", "the y momentum (rho*v)",
                                 "the total energy (E)"};
    for (int v = 0; v < 4; ++v) {
      for (const double bad : {nan, inf, -inf}) {
        Solution s = smallSolution();
        Conserved& u = s.values[2];
        (v == 0 ? u.rho : v == 1 ? u.rhoU : v == 2 ? u.rhoV : u.E) = bad;
        FortranBytes f(e.bigEndian);
        f.record([&](FortranBytes& b) { b.int32(3); });
        headerRecord(f, s, r);
        valuesRecord(f, s, r);
        expectRecordError(
            f.bytes(), 3,
            {std::string(names[v]) + " at point 3 is " + (std::isnan(bad) ? "NaN" : "infinite")});
      }
    }
  }
}

TEST(SolutionFile, AFileThatIsNeitherBinaryNorText) {
  test::expectInputError([] { parseSolution(std::string("\x01\x02", 2), "s.bin"); }, "s.bin", 0,
                         {"record 1", "truncated", "2 are left"});
  test::expectInputError([] { parseSolution(std::string("\x10\x00\x00\x00\x01\x00", 6), "s.bin"); }, "s.bin",
                         0, {"record 1", "says 16 bytes", "little-endian", "not 4"});
  test::expectInputError([] { parseSolution(std::string("\x00\x00\x01\x00", 4), "s.bin"); }, "s.bin", 0,
                         {"record 1", "says 256 bytes", "big-endian", "not 4"});
}

TEST(SolutionFile, EveryTruncationOfABinaryFileIsRefusedWithItsRecord) {
  for (const SolutionEncoding& e : kBinaryEncodings) {
    SCOPED_TRACE(describe(e));
    const std::string file = oracleFile(smallSolution(), e);
    for (std::size_t length = 0; length < file.size(); ++length) {
      try {
        parseSolution(file.substr(0, length), "s.bin");
        ADD_FAILURE() << "a file cut to " << length << " bytes was read";
      } catch (const InputError& error) {
        const std::string what = error.what();
        EXPECT_EQ(error.line(), 0u) << what;
        EXPECT_TRUE(length == 0 ? what == "s.bin: the file is empty: a solution file starts with n_points"
                                : what.rfind("s.bin: record ", 0) == 0)
            << what;
      }
    }
  }
}

// ---- Malformed ASCII files ------------------------------------------------------------------------------

void expectLineError(const std::string& text, std::size_t line, const std::vector<std::string>& words) {
  SCOPED_TRACE(text);
  test::expectInputError([&] { parseSolution(text, "s.txt"); }, "s.txt", line, words);
}

TEST(SolutionFile, MalformedAsciiFilesNameTheLine) {
  expectLineError("   \n\n", 1, {"n_points", "end of file"});
  expectLineError("! only a comment\n", 1, {"n_points", "end of file"});
  expectLineError("\n3.0\n0 0 0 0\n", 2, {"n_points", "not an integer"});
  expectLineError("\n\n0\n0 0 0 0\n", 3, {"n_points is 0", "at least one point"});
  expectLineError("-2\n0 0 0 0\n", 1, {"n_points is -2"});
  expectLineError("3000000000\n0 0 0 0\n", 1, {"more than a 4-byte integer"});
  expectLineError("1\n0 0 x 0\n1 2 3 4\n", 2, {"re (record 2)", "\"x\""});
  expectLineError("1\n0 0 0 inf\n1 2 3 4\n", 2, {"time (record 2)", "NaN and infinite"});
  expectLineError("1000\n0 0 0 0\n1 2 3 4\n", 1, {"n_points = 1000", "more than the file can hold"});
  expectLineError("2\n0 0 0 0\n1\n1\n2\n2\n3\nnan\n4\n4\n", 8, {"the y momentum (rho*v) at point 2", "NaN"});
  expectLineError("2\n0 0 0 0\n1\n1\n2\n2\n3\n3\n4\n-1e999\n", 10,
                  {"the total energy (E) at point 2", "out of range"});
  expectLineError("2\n0 0 0 0\n1\n1\n2\n2\n3\n3\n4\n", 9, {"the total energy (E) at point 2", "end of file"});
  expectLineError("2\n0 0 0 0\n1\n1\n2\n2\n3\n3\n4\n4\n\n5\n", 12, {"unexpected data", "\"5\""});
}

// ---- checkSolution --------------------------------------------------------------------------------------

TEST(SolutionFile, CheckSolutionAgainstTheGrid) {
  const Solution s = smallSolution();
  EXPECT_NO_THROW(checkSolution(s, 3, 1.4, "s.bin"));
  test::expectInputError([&] { checkSolution(s, 4, 1.4, "s.bin"); }, "s.bin", 0,
                         {"the solution has 3 points, the grid 4"});
  Solution big;
  big.values.assign(120, Conserved{});
  test::expectInputError([&] { checkSolution(big, 118, 1.4, "soln.dat"); }, "soln.dat", 0,
                         {"the solution has 120 points, the grid 118"});
}

TEST(SolutionFile, CheckSolutionRefusesNonPositiveDensityAndPressure) {
  for (const double rho : {0.0, -0.0, -0.5}) {
    Solution s = smallSolution();
    s.values[1].rho = rho;
    test::expectInputError([&] { checkSolution(s, 3, 1.4, "s.bin"); }, "s.bin", 0,
                           {"point 2", "density", rho == -0.5 ? "-0.5" : "0", "positive"});
  }
  // Point 3: rho = 2, u = 1, v = 0: p = (gamma - 1) (E - 1) is about -0.4 for E = 0, exactly 0 for E = 1.
  for (const double E : {0.0, 1.0}) {
    Solution s = smallSolution();
    s.values[2] = {2.0, 2.0, 0.0, E};
    test::expectInputError([&] { checkSolution(s, 3, 1.4, "s.bin"); }, "s.bin", 0,
                           {"point 3", "pressure", E == 0.0 ? "is -0.3999" : "is 0:", "positive"});
  }
  // The first offending point is named.
  Solution s = smallSolution();
  s.values[0].E = 0.0;
  s.values[2].rho = -1.0;
  test::expectInputError([&] { checkSolution(s, 3, 1.4, "s.bin"); }, "s.bin", 0, {"point 1", "pressure"});
  // Gamma decides: E - rho|u|^2/2 > 0 whatever gamma > 1.
  EXPECT_NO_THROW(checkSolution(smallSolution(), 3, 5.0 / 3.0, "s.bin"));
}

// ---- The writer -----------------------------------------------------------------------------------------

std::vector<std::string> filesIn(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(SolutionFile, AFailedWriteLeavesTheTargetAsItWas) {
  const std::string dir = test::scratchDirectory("SolutionAtomic");
  const std::string path = dir + "/soln.new";
  test::writeFile(path, "old content\n");
  const Solution good = smallSolution();

  // Values the reader would refuse: refused before anything is written.
  Solution bad = smallSolution();
  bad.values[1].E = std::numeric_limits<double>::quiet_NaN();
  for (const SolutionEncoding& e : {kLe8, kBe4, kAscii}) {
    try {
      writeSolutionFile(path, bad, e);
      ADD_FAILURE() << "a NaN was written";
    } catch (const OutputError& error) {
      const std::string what = error.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find("the total energy (E) at point 2 is NaN"), std::string::npos) << what;
    }
  }
  Solution empty;
  EXPECT_THROW(writeSolutionFile(path, empty, kLe8), OutputError);
  EXPECT_THROW(writeSolutionFile(path, good, SolutionEncoding{Kind::Binary, 2, false}), OutputError);
  EXPECT_EQ(test::readFile(path), "old content\n");
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"soln.new"});

  // The target is a non-empty directory: the rename fails and the directory stays as it was. (A read-only
  // directory would not do: the tests run as root in CI.)
  const std::string target = dir + "/taken";
  fs::create_directory(target);
  test::writeFile(target + "/inside", "x");
  EXPECT_THROW(writeSolutionFile(target, good, kBe8), OutputError);
  EXPECT_EQ(filesIn(target), std::vector<std::string>{"inside"});

  // The directory of the target is a regular file: no temporary can be made.
  const std::string notADirectory = dir + "/plain";
  test::writeFile(notADirectory, "plain\n");
  EXPECT_THROW(writeSolutionFile(notADirectory + "/soln.new", good, kAscii), OutputError);
  EXPECT_EQ(test::readFile(notADirectory), "plain\n");
  EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"plain", "soln.new", "taken"}));
  EXPECT_EQ(test::readFile(path), "old content\n");

  // A successful write replaces the old content whole.
  writeSolutionFile(path, good, kLe8);
  EXPECT_EQ(test::readFile(path), oracleFile(good, kLe8));
}

}  // namespace
}  // namespace harley
