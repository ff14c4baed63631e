// The common lexical rules of formats.md: separators, comments, number forms, line numbers, messages.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "io/Lexer.h"
#include "support/InputErrors.h"
#include "support/TestData.h"
#include "util/Errors.h"

namespace harley {
namespace {

constexpr std::size_t kAny = std::numeric_limits<std::size_t>::max();

using test::expectInputError;

TEST(Lexer, SeparatorsAreSpacesTabsCommasAndNewlines) {
  const std::string text = "1, 2\t3\r\n4,,5 ,\t6\n";
  Lexer lexer(text, "f");
  for (long long expected = 1; expected <= 6; ++expected) EXPECT_EQ(lexer.readInt("an integer"), expected);
  EXPECT_TRUE(lexer.atEnd());
}

TEST(Lexer, CommentsRunToTheEndOfTheLine) {
  const std::string text = "! a header comment\n 3 ! three\n!only a comment, 5 6\n4!right after\n! last";
  Lexer lexer(text, "f");
  EXPECT_EQ(lexer.line(), 2u);
  EXPECT_EQ(lexer.readCount("a count", kAny), 3u);
  EXPECT_EQ(lexer.line(), 4u);
  EXPECT_EQ(lexer.readCount("a count", kAny), 4u);
  EXPECT_TRUE(lexer.atEnd());
}

TEST(Lexer, RealsInEveryStrtodFormAndFortranExponents) {
  const std::string text =
      "1 -0.5 1.0E-02 1.0D-02 1.0d+02 -2.5D3 1D0 .5 5. +1.5 +0.5e1 +1.0D2 0x1.8p1 -0X10 1e-310";
  Lexer lexer(text, "f");
  const std::vector<double> expected = {1, -0.5, 0.01, 0.01, 100, -2500, 1,     0.5,
                                        5, 1.5,  5,    100,  3,   -16,   1e-310};
  for (double value : expected) EXPECT_EQ(lexer.readReal("a real"), value);
  EXPECT_TRUE(lexer.atEnd());
}

TEST(Lexer, FortranExponentGivesTheSameDoubleAsStrtod) {
  const char* forms[][2] = {{"1.0D-02", "1.0e-02"},
                            {"0.1D0", "0.1e0"},
                            {"-3.14159265358979323846D+00", "-3.14159265358979323846e+00"},
                            {"2.2250738585072014d-308", "2.2250738585072014e-308"}};
  for (const auto& form : forms) {
    Lexer lexer(form[0], "f");
    const double value = lexer.readReal("a real");
    const double reference = std::strtod(form[1], nullptr);
    EXPECT_EQ(std::memcmp(&value, &reference, sizeof value), 0) << form[0];
  }
}

TEST(Lexer, LeadingPlusOnIntegersAndCounts) {
  Lexer lexer("+7 +12", "f");
  EXPECT_EQ(lexer.readInt("an integer"), 7);
  EXPECT_EQ(lexer.readCount("a count", kAny), 12u);
}

TEST(Lexer, UnderflowIsAcceptedAsStrtodDoes) {
  Lexer lexer("1e-400 -1e-400 4.9e-324", "f");
  EXPECT_EQ(lexer.readReal("a real"), 0.0);
  const double negative = lexer.readReal("a real");
  EXPECT_EQ(negative, 0.0);
  EXPECT_TRUE(std::signbit(negative));
  EXPECT_EQ(lexer.readReal("a real"), std::numeric_limits<double>::denorm_min());
}

TEST(Lexer, NegativeZeroKeepsItsSign) {
  Lexer lexer("-0 -0.0 -0D0", "f");
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::signbit(lexer.readReal("a real")));
}

TEST(Lexer, LinesAreCountedAcrossMultiLineRecords) {
  const std::string text = "1\n\n  2,\n! comment\n 3\r\n\n4";
  Lexer lexer(text, "f");
  const std::vector<std::size_t> lines = {1, 3, 5, 7};
  for (std::size_t line : lines) {
    EXPECT_EQ(lexer.line(), line);
    lexer.readInt("an integer");
    EXPECT_EQ(lexer.tokenLine(), line);
  }
  EXPECT_EQ(lexer.tokenCount(), 4u);
  EXPECT_EQ(lexer.lineOfToken(0), 1u);
  EXPECT_EQ(lexer.lineOfToken(2), 5u);
  EXPECT_EQ(lexer.lineOfToken(3), 7u);
  EXPECT_EQ(lexer.lineOfToken(99), 7u);
}

TEST(Lexer, EndOfFileIsReportedWhereTheDataStop) {
  expectInputError(
      [] {
        Lexer lexer("1 2\n3\n", "points.txt");
        lexer.readReal("an x coordinate");
        lexer.readReal("a y coordinate");
        lexer.readReal("an x coordinate");
        lexer.readReal("a y coordinate");
      },
      "points.txt", 2, {"expected a y coordinate, found end of file"});
  expectInputError(
      [] {
        Lexer lexer("1\n2\n\n! trailing comment\n\n", "f");
        lexer.readInt("an integer");
        lexer.readInt("an integer");
        lexer.readInt("the number of points of curve 2");
      },
      "f", 2, {"expected the number of points of curve 2, found end of file"});
  expectInputError([] { Lexer("", "empty").readCount("the number of curves", kAny); }, "empty", 1,
                   {"expected the number of curves, found end of file"});
  expectInputError([] { Lexer("\n\n! only comments\n", "c").readInt("an integer"); }, "c", 1,
                   {"expected an integer, found end of file"});
}

TEST(Lexer, NanAndInfinityAreRejected) {
  for (const char* token : {"nan", "NaN", "-nan", "inf", "-Infinity", "INF", "nan(0x1)"}) {
    SCOPED_TRACE(token);
    expectInputError([&] { Lexer(std::string("\n") + token, "f").readReal("a y coordinate"); }, "f", 2,
                     {"expected a y coordinate", "NaN and infinite values are not allowed"});
  }
  expectInputError([] { Lexer("1e999", "f").readReal("an x coordinate"); }, "f", 1,
                   {"expected an x coordinate", "\"1e999\"", "out of range"});
  expectInputError([] { Lexer("-1.0D400", "f").readReal("an x coordinate"); }, "f", 1, {"out of range"});
  expectInputError([] { Lexer("0x1p99999", "f").readReal("an x coordinate"); }, "f", 1, {"out of range"});
  Lexer tiny("0x1p-99999 -0x1p-1074", "f");
  EXPECT_EQ(tiny.readReal("a real"), 0.0);
  EXPECT_EQ(tiny.readReal("a real"), -std::numeric_limits<double>::denorm_min());
}

TEST(Lexer, NonNumbersAreRejectedWithTheTokenQuoted) {
  for (const char* token : {"abc", "1.2.3", "1e", "--1", "+-1", "1x", "+", "-", "0x", "0xg", "1D", "3;"}) {
    SCOPED_TRACE(token);
    const std::string text = std::string("0\n") + token;
    expectInputError(
        [&] {
          Lexer lexer(text, "f");
          lexer.readReal("a real");
          lexer.readReal("a y coordinate");
        },
        "f", 2, {"expected a y coordinate, found \"" + std::string(token) + "\""});
  }
}

TEST(Lexer, IntegersAreDecimalOnly) {
  expectInputError([] { Lexer("3.0", "f").readCount("the number of points of curve 2", kAny); }, "f", 1,
                   {"expected the number of points of curve 2, found \"3.0\"", "not an integer"});
  expectInputError([] { Lexer("1e3", "f").readInt("an integer"); }, "f", 1, {"not an integer"});
  expectInputError([] { Lexer("abc", "f").readCount("the number of points of curve 2", kAny); }, "f", 1,
                   {"expected the number of points of curve 2, found \"abc\""});
  expectInputError([] { Lexer("12abc", "f").readInt("an integer"); }, "f", 1, {"found \"12abc\""});
  expectInputError([] { Lexer("0x10", "f").readInt("an integer"); }, "f", 1, {"found \"0x10\""});
}

TEST(Lexer, HugeAndNegativeCounts) {
  expectInputError([] { Lexer("99999999999999999999999", "f").readInt("an integer"); }, "f", 1,
                   {"\"99999999999999999999999\"", "out of range"});
  expectInputError([] { Lexer("99999999999999999999999", "f").readCount("a count", 1000); }, "f", 1,
                   {"more than the maximum 1000"});
  expectInputError([] { Lexer("1001", "f").readCount("a count", 1000); }, "f", 1,
                   {"more than the maximum 1000"});
  expectInputError([] { Lexer("-3", "f").readCount("a count", kAny); }, "f", 1,
                   {"a count cannot be negative"});
  expectInputError([] { Lexer("-99999999999999999999999", "f").readCount("a count", kAny); }, "f", 1,
                   {"a count cannot be negative"});
  Lexer lexer("1000 9223372036854775807 -9223372036854775808", "f");
  EXPECT_EQ(lexer.readCount("a count", 1000), 1000u);
  EXPECT_EQ(lexer.readInt("an integer"), std::numeric_limits<long long>::max());
  EXPECT_EQ(lexer.readInt("an integer"), std::numeric_limits<long long>::min());
}

TEST(Lexer, DescriptionsAreBuiltOnlyOnFailure) {
  int built = 0;
  const auto describe = [&] {
    ++built;
    return std::string("the x coordinate of point 3 of curve 2");
  };
  Lexer lexer("1.5 2 3", "f");
  EXPECT_EQ(lexer.readReal(describe), 1.5);
  EXPECT_EQ(lexer.readInt(describe), 2);
  EXPECT_EQ(lexer.readCount(describe, kAny), 3u);
  EXPECT_EQ(built, 0);
  expectInputError([&] { lexer.readReal(describe); }, "f", 1,
                   {"expected the x coordinate of point 3 of curve 2, found end of file"});
  EXPECT_EQ(built, 1);
}

TEST(Lexer, QuotedTokensAreEscapedAndShortened) {
  EXPECT_EQ(Lexer::quote("abc"), "\"abc\"");
  EXPECT_EQ(Lexer::quote(std::string("a\0b", 3)), "\"a\\x00b\"");
  EXPECT_EQ(Lexer::quote("\"q\""), "\"\\x22q\\x22\"");
  const std::string quoted = Lexer::quote(std::string(1000, '7'));
  EXPECT_LT(quoted.size(), 60u);
  EXPECT_NE(quoted.find("..."), std::string::npos);
}

TEST(Lexer, RoomBoundsHowManyNumbersCanFollow) {
  const std::string text = "5 1 2 3 4 5";
  Lexer lexer(text, "f");
  lexer.readCount("a count", kAny);
  EXPECT_EQ(lexer.remainingBytes(), 10u);
  EXPECT_GE(lexer.maxRecords(1), 5u);
  EXPECT_LT(lexer.maxRecords(1), 6u);
  EXPECT_EQ(lexer.maxRecords(2), 2u);
  EXPECT_FALSE(lexer.atEnd());
  EXPECT_GE(lexer.maxRecords(1), 5u);  // still a bound after the separators were skipped
}

TEST(Lexer, FailReportsTheLineOfTheNextToken) {
  expectInputError(
      [] {
        Lexer lexer("1\n\n2", "f");
        lexer.readInt("an integer");
        lexer.fail("something about the next record");
      },
      "f", 3, {"something about the next record"});
  expectInputError([] { Lexer("1", "f").failAt(0, "a problem with no line"); }, "f", 0,
                   {"a problem with no line"});
}

TEST(Lexer, ReadTextFileReadsAllBytesAndReportsMissingFiles) {
  const std::string dir = test::scratchDirectory("LexerReadTextFile");
  std::string content(3'000'000, 'x');
  content[0] = '\0';
  content += "end";
  test::writeFile(dir + "/big.txt", content);
  EXPECT_EQ(readTextFile(dir + "/big.txt"), content);
  test::writeFile(dir + "/empty.txt", "");
  EXPECT_EQ(readTextFile(dir + "/empty.txt"), "");
  expectInputError([&] { readTextFile(dir + "/missing.txt"); }, dir + "/missing.txt", 0,
                   {"cannot read", "No such file"});
  expectInputError([&] { readTextFile(dir); }, dir, 0, {"cannot read", "directory"});
}

TEST(Lexer, InputTextMapsRegularFilesAndReadsOthers) {
  const std::string dir = test::scratchDirectory("LexerInputText");
  const std::string content = "3\n1 2 ! x\n";
  test::writeFile(dir + "/small.txt", content);
  EXPECT_EQ(InputText(dir + "/small.txt").text(), content);
  test::writeFile(dir + "/empty.txt", "");
  EXPECT_EQ(InputText(dir + "/empty.txt").text(), "");
  const InputText proc("/proc/self/status");  // reports size 0: read, not mapped
  EXPECT_NE(proc.text().find("Name:"), std::string_view::npos);
  expectInputError([&] { InputText text(dir + "/missing.txt"); }, dir + "/missing.txt", 0,
                   {"cannot read", "No such file"});
  expectInputError([&] { InputText text(dir); }, dir, 0, {"cannot read", "directory"});
}

}  // namespace
}  // namespace harley
