// The point file read in parallel chunks (issue 20 item 5): the same points and lines as the reading in
// order, on every layout the format allows, and a refusal (so that the reader in order speaks) wherever the
// reading in order would have something to say.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "io/PointFile.h"
#include "io/PointPairsParallel.h"
#include "support/ThreadCountScope.h"
#include "util/Errors.h"
#include "util/Parallel.h"

namespace harley {
namespace {

// Restores the process's thread count when a test ends.
using test::ThreadCountScope;

std::string real(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", u(rng));
  return buf;
}

// `pairs` pairs in the layouts of formats.md: one a line, separated by spaces, tabs or commas, CRLF ends,
// blank lines, comments, Fortran D exponents; with `split`, some pairs broken over two lines.
std::string pairsText(std::size_t pairs, std::uint64_t seed, bool split) {
  std::mt19937_64 rng(seed);
  std::string text;
  const char* separators[] = {" ", "\t", ", ", "  "};
  for (std::size_t k = 0; k < pairs; ++k) {
    const unsigned style = rng() % 16;
    if (style == 0) text += "! a comment line\n";
    if (style == 1) text += "\n";
    std::string x = real(rng);
    if (style == 2 && x.find('e') != std::string::npos) x[x.find('e')] = 'D';
    text += x;
    text += split && style == 3 ? "\n" : separators[rng() % 4];
    text += real(rng);
    text += style == 4 ? "  ! trailing comment\n" : style == 5 ? "\r\n" : "\n";
  }
  return text;
}

PointInput readInOrder(const std::string& header, const std::string& body) {
  ThreadCountScope one(1);
  return parsePointText(header + body, "cloud.pts");
}

TEST(PointPairsParallel, GivesTheReadingInOrdersPointsAndLinesForEveryCut) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const std::string body = pairsText(200 + 37 * seed, seed, false);
    const PointInput expected = readInOrder("0\n0\n", body);
    for (std::size_t parts = 2; parts <= 7; ++parts) {
      ParallelPairsRead read;
      ASSERT_TRUE(readPairsInParallel(body, 3, 0, parts, 1, read)) << "seed " << seed << " parts " << parts;
      ASSERT_EQ(read.points.size(), expected.interior.size());
      for (std::size_t k = 0; k < read.points.size(); ++k) {
        ASSERT_EQ(read.points[k], expected.interior[k]) << "point " << k + 1;
        ASSERT_EQ(read.lines[k], expected.interiorLines[k]) << "point " << k + 1;
      }
    }
  }
}

TEST(PointPairsParallel, TakesTheDeclaredCountOnlyWhenTheTextHoldsExactlyThat) {
  const std::string body = pairsText(500, 7, false);
  ParallelPairsRead read;
  EXPECT_TRUE(readPairsInParallel(body, 3, 500, 3, 1, read));
  EXPECT_EQ(read.points.size(), 500u);
  EXPECT_FALSE(readPairsInParallel(body, 3, 499, 3, 1, read));
  EXPECT_FALSE(readPairsInParallel(body, 3, 501, 3, 1, read));
  EXPECT_TRUE(read.points.empty());
}

TEST(PointPairsParallel, RefusesWhatTheReadingInOrderMustExplain) {
  const std::string body = pairsText(400, 9, false);
  const std::size_t middle = body.find('\n', body.size() / 2) + 1;
  const std::vector<std::string> bad = {
      body.substr(0, middle) + "1.0 abc\n" + body.substr(middle),    // a malformed number
      body.substr(0, middle) + "1.0 1e300\n" + body.substr(middle),  // outside the decidable range
      body.substr(0, middle) + "nan 1\n" + body.substr(middle),      // not finite
      body + "1.5\n",                                                // an odd count
      body.substr(0, middle) + "2.5\n" + body.substr(middle),        // a lone number in the middle
      body.substr(0, middle) + "+-1 2\n" + body.substr(middle),      // two signs
      body.substr(0, middle) + "1.5e 2\n" + body.substr(middle),     // an exponent without digits
      body.substr(0, middle) + "- 2\n" + body.substr(middle),        // a sign alone
  };
  for (std::size_t k = 0; k < bad.size(); ++k) {
    for (std::size_t parts = 2; parts <= 5; ++parts) {
      ParallelPairsRead read;
      EXPECT_FALSE(readPairsInParallel(bad[k], 3, 0, parts, 1, read)) << "case " << k << " parts " << parts;
    }
  }
  ParallelPairsRead read;
  EXPECT_FALSE(readPairsInParallel("", 3, 0, 2, 1, read));
  EXPECT_FALSE(readPairsInParallel("! only a comment\n\n", 3, 0, 2, 1, read));
}

TEST(PointPairsParallel, PairsBrokenOverLinesAreReadAlikeOrLeftToTheReadingInOrder) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const std::string body = pairsText(300, seed, true);
    const PointInput expected = readInOrder("0\n0\n", body);
    for (std::size_t parts = 2; parts <= 6; ++parts) {
      ParallelPairsRead read;
      if (!readPairsInParallel(body, 3, 0, parts, 1, read)) continue;  // a cut inside a pair: refused
      ASSERT_EQ(read.points, expected.interior);
      ASSERT_EQ(read.lines, expected.interiorLines);
    }
  }
}

// The forms of number the Lexer reads besides plain decimals (a hexadecimal float, a D exponent too long
// for a short copy): the chunks read them as the reading in order does, to the same doubles and lines.
TEST(PointPairsParallel, EveryFormTheLexerReadsIsReadAlike) {
  const std::size_t n = 80000;
  const std::string body = pairsText(n, 5, false);
  const std::size_t middle = body.find('\n', body.size() / 2) + 1;
  const std::string longD = "1." + std::string(70, '0') + "1D+00";
  for (const std::string& odd : {std::string("0x1.8p3 -0X.4P-2\n"), longD + " " + longD + "\n"}) {
    const std::string withOdd = body.substr(0, middle) + odd + body.substr(middle);
    const PointInput expected = readInOrder("0\n0\n", withOdd);
    ASSERT_EQ(expected.interior.size(), n + 1);
    for (std::size_t parts = 2; parts <= 4; ++parts) {
      ParallelPairsRead read;
      ASSERT_TRUE(readPairsInParallel(withOdd, 3, 0, parts, 1, read)) << odd << " parts " << parts;
      EXPECT_EQ(read.points, expected.interior);
      EXPECT_EQ(read.lines, expected.interiorLines);
    }
  }
}

// Through the reader, on a file large enough for its chunks (more than 2 MB): the same input with 1 and 2
// threads, and the same message, naming the same line, for a bad number in the last chunk.
TEST(PointPairsParallel, TheReaderGivesTheSameInputAndTheSameMessagesWithTwoThreads) {
  const std::size_t n = 80000;
  const std::string body = pairsText(n, 3, false);
  ASSERT_GT(body.size(), 2u << 20);
  const std::string text = "0\n" + std::to_string(n) + "\n" + body;
  const PointInput one = readInOrder("", text);
  PointInput two;
  {
    ThreadCountScope twoThreads(2);
    two = parsePointText(text, "cloud.pts");
  }
  EXPECT_EQ(two.interior, one.interior);
  EXPECT_EQ(two.interiorLines, one.interiorLines);

  const std::size_t late = text.find('\n', text.size() - 1000) + 1;
  for (const std::string& broken : {text.substr(0, late) + "0.5 x7\n" + text.substr(late), text + "3 4\n",
                                    text.substr(0, text.size() - 200)}) {
    std::string messages[2];
    for (unsigned threads : {1u, 2u}) {
      ThreadCountScope scope(threads);
      try {
        parsePointText(broken, "cloud.pts");
        ADD_FAILURE() << "no error with " << threads << " threads";
      } catch (const InputError& e) {
        messages[threads - 1] = e.what();
      }
    }
    EXPECT_EQ(messages[1], messages[0]);
    EXPECT_NE(messages[0].find("cloud.pts:"), std::string::npos) << messages[0];
  }
}

}  // namespace
}  // namespace harley
