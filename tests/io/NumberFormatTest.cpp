// The writers' number formatting (io/NumberFormat.h) against the library: every real must be the bytes of
// std::to_chars(general, 17) and of snprintf("%.17g"), every integer those of std::to_chars; the fast path
// must decide nearly every real itself (a path that always asked the library would pass the rest).
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "io/AtomicFile.h"
#include "io/NumberFormat.h"

namespace harley {
namespace {

std::string libraryReal(double value) {
  char text[64];
  return std::string(text,
                     std::to_chars(text, text + sizeof text, value, std::chars_format::general, 17).ptr);
}

std::string printfReal(double value) {
  char text[64];
  const int length = std::snprintf(text, sizeof text, "%.17g", value);
  return std::string(text, static_cast<std::size_t>(length));
}

std::string ourReal(double value) {
  char text[kNumberRoom];
  return std::string(text, formatReal17(text, value));
}

std::string libraryInt(long long value) {
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, value).ptr);
}

std::string ourInt(long long value) {
  char text[kNumberRoom];
  return std::string(text, formatInt(text, value));
}

/// Checks values against the library and counts the fast path's refusals; stops reporting after a few
/// mismatches so that a broken formatter does not print millions of lines.
class RealChecker {
 public:
  /// `printfEvery`: every how many values snprintf is asked too (it is four times slower than to_chars).
  explicit RealChecker(int printfEvery = 1) : printfEvery_(printfEvery) {}

  void check(double value) {
    ++checked_;
    const std::string ours = ourReal(value);
    const std::string expected = libraryReal(value);
    if (ours != expected && ++mismatches_ <= 10)
      ADD_FAILURE() << "bits 0x" << std::hex << std::bit_cast<std::uint64_t>(value) << std::dec << ": ours '"
                    << ours << "', to_chars '" << expected << "'";
    if (checked_ % printfEvery_ == 0) {
      const std::string printed = printfReal(value);
      if (ours != printed && ++mismatches_ <= 10)
        ADD_FAILURE() << "bits 0x" << std::hex << std::bit_cast<std::uint64_t>(value) << std::dec
                      << ": ours '" << ours << "', %.17g '" << printed << "'";
    }
    char fast[kNumberRoom];
    if (std::isfinite(value)) {
      ++finite_;
      if (formatReal17Fast(fast, value) == nullptr) ++fallbacks_;
    } else {
      EXPECT_EQ(formatReal17Fast(fast, value), nullptr);
    }
  }
  /// The value and its `ulps` neighbours on each side.
  void checkAround(double value, int ulps) {
    check(value);
    double below = value, above = value;
    for (int i = 0; i < ulps; ++i) {
      below = std::nextafter(below, -std::numeric_limits<double>::infinity());
      above = std::nextafter(above, std::numeric_limits<double>::infinity());
      check(below);
      check(above);
    }
  }

  long checked() const { return checked_; }
  long finite() const { return finite_; }
  long fallbacks() const { return fallbacks_; }
  long mismatches() const { return mismatches_; }

 private:
  int printfEvery_;
  long checked_ = 0;
  long finite_ = 0;
  long fallbacks_ = 0;
  long mismatches_ = 0;
};

/// A double with 18 significant digits, the last a 5: odd m times 2^-j with j fraction digits and
/// 18 - j integer digits (or leading zeros), exactly halfway between two 17-digit decimals.
std::vector<double> exactTies(std::mt19937_64& random, int perScale) {
  std::vector<double> ties;
  for (int j = 2; j <= 60; ++j) {
    const long double scale = std::ldexp(1.0L, j);
    // x in [10^(17-j), 10^(18-j)) and m = x 2^j odd below 2^53.
    const long double lowest = std::pow(10.0L, 17 - j) * scale;
    const long double highest = std::min(std::pow(10.0L, 18 - j) * scale, std::ldexp(1.0L, 53));
    if (highest < 1) break;  // no integer m: the scales beyond have none either
    const auto from = static_cast<std::uint64_t>(std::ceil(lowest));
    const auto to = static_cast<std::uint64_t>(std::ceil(highest));  // exclusive
    if (from >= to) continue;
    std::uniform_int_distribution<std::uint64_t> pick(from, to - 1);
    for (int i = 0; i < perScale; ++i) {
      std::uint64_t m = pick(random) | 1;
      if (m >= to) m -= 2;
      if (m < from) continue;
      ties.push_back(std::ldexp(static_cast<double>(m), -j));
    }
  }
  return ties;
}

/// Counts the significant digits of a finite value's exact decimal expansion (for checking exactTies).
int exactSignificantDigits(double value) {
  char text[1200];
  std::snprintf(text, sizeof text, "%.1100f", value);
  std::string digits;
  for (const char* c = text; *c; ++c)
    if (*c >= '0' && *c <= '9') digits += *c;
  const auto first = digits.find_first_not_of('0');
  const auto last = digits.find_last_not_of('0');
  return first == std::string::npos ? 0 : static_cast<int>(last - first + 1);
}

TEST(NumberFormat, NamedExamplesAreTheLibrarysBytes) {
  EXPECT_EQ(ourReal(0.1), "0.10000000000000001");
  EXPECT_EQ(ourReal(1.0), "1");
  EXPECT_EQ(ourReal(1e300), "1.0000000000000001e+300");
  EXPECT_EQ(ourReal(-0.0), "-0");
  EXPECT_EQ(ourReal(0.0), "0");
  EXPECT_EQ(ourReal(1125899906842624.25), "1125899906842624.2");  // a tie: half to even
  EXPECT_EQ(ourReal(1125899906842624.75), "1125899906842624.8");
  EXPECT_EQ(ourReal(1e16), "10000000000000000");
  EXPECT_EQ(ourReal(1e17), "1e+17");
  EXPECT_EQ(ourReal(1e-4), "0.0001");
  EXPECT_EQ(ourReal(1e-5), "1.0000000000000001e-05");
  EXPECT_EQ(ourReal(-2.2250738585072014e-308), "-2.2250738585072014e-308");
  EXPECT_EQ(ourReal(std::numeric_limits<double>::infinity()),
            libraryReal(std::numeric_limits<double>::infinity()));
  EXPECT_EQ(ourReal(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(ourReal(std::numeric_limits<double>::quiet_NaN()),
            libraryReal(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(ourReal(-std::numeric_limits<double>::quiet_NaN()),
            libraryReal(-std::numeric_limits<double>::quiet_NaN()));
}

TEST(NumberFormat, RandomBitPatternsAreTheLibrarysBytesAndRarelyFallBack) {
  std::mt19937_64 random(20);
  RealChecker checker(8);
  constexpr long kPatterns = 10'000'000;
  for (long i = 0; i < kPatterns; ++i) checker.check(std::bit_cast<double>(random()));
  EXPECT_EQ(checker.mismatches(), 0);
  EXPECT_GT(checker.finite(), kPatterns * 99 / 100);
  EXPECT_LT(checker.fallbacks(), checker.finite() / 10'000) << checker.fallbacks() << " fallbacks";
}

TEST(NumberFormat, SubnormalsAreTheLibrarysBytes) {
  std::mt19937_64 random(21);
  RealChecker checker;
  const std::uint64_t fractionMask = (std::uint64_t{1} << 52) - 1;
  for (int i = 0; i < 200'000; ++i) {
    const std::uint64_t fraction = (random() & fractionMask) >> (random() % 52);  // every length of them
    checker.check(std::bit_cast<double>(fraction | ((random() & 1) << 63)));
  }
  checker.checkAround(std::numeric_limits<double>::denorm_min(), 1000);
  checker.checkAround(std::numeric_limits<double>::min(), 1000);
  EXPECT_EQ(checker.mismatches(), 0);
  EXPECT_LT(checker.fallbacks(), checker.finite() / 10'000 + 1);
}

TEST(NumberFormat, UniformAndLogUniformValuesOfBothSignsAreTheLibrarysBytes) {
  std::mt19937_64 random(22);
  RealChecker checker(4);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> decade(-300.0, 300.0);
  for (int i = 0; i < 1'000'000; ++i) {
    const double sign = (random() & 1) ? -1.0 : 1.0;
    checker.check(sign * unit(random));
    checker.check(sign * std::pow(10.0, decade(random)));
  }
  EXPECT_EQ(checker.mismatches(), 0);
  EXPECT_LT(checker.fallbacks(), checker.finite() / 10'000) << checker.fallbacks() << " fallbacks";
}

TEST(NumberFormat, IntegersAreTheLibrarysBytes) {
  std::mt19937_64 random(23);
  RealChecker checker(4);
  for (int i = -100'000; i <= 100'000; ++i) checker.check(i);
  for (double base : {std::ldexp(1.0, 53), 1e16, 1e17, 1e18, 1e22, 1e23})
    for (int i = -2000; i <= 2000; ++i) checker.check(base + i * std::ldexp(1.0, std::ilogb(base) - 52));
  std::uniform_int_distribution<std::int64_t> wide(-(std::int64_t{1} << 53), std::int64_t{1} << 53);
  for (int i = 0; i < 300'000; ++i) checker.check(static_cast<double>(wide(random)));
  EXPECT_EQ(checker.mismatches(), 0);
  EXPECT_EQ(checker.fallbacks(), 0);
}

TEST(NumberFormat, PowersOfTenTwoAndTheirNeighboursAreTheLibrarysBytes) {
  RealChecker checker;
  for (int e = -324; e <= 308; ++e) {
    const std::string text = "1e" + std::to_string(e);
    checker.checkAround(std::strtod(text.c_str(), nullptr), 4);
    checker.checkAround(-std::strtod(text.c_str(), nullptr), 1);
  }
  for (int e = -1074; e <= 1023; ++e) checker.checkAround(std::ldexp(1.0, e), 2);
  checker.checkAround(std::numeric_limits<double>::max(), 4);
  EXPECT_EQ(checker.mismatches(), 0);
  // Each binade's first and last values find their decimal exponent by the table, never by the library.
  EXPECT_EQ(checker.fallbacks(), 0);
}

TEST(NumberFormat, ValuesWhereTheExponentChangesOrRoundingCarriesAreTheLibrarysBytes) {
  RealChecker checker;
  for (int e = -324; e <= 308; ++e) {
    // 17 nines then a 5 (rounds up to a new digit), 16 nines then a 5, and 9.9999999999999999e(e).
    for (const char* mantissa : {"9.99999999999999995", "9.9999999999999995", "9.9999999999999999",
                                 "9.99999999999999994", "1.00000000000000005", "9.99999999999999985"}) {
      const std::string text = std::string(mantissa) + "e" + std::to_string(e);
      const double value = std::strtod(text.c_str(), nullptr);
      if (std::isfinite(value)) checker.checkAround(value, 3);
    }
  }
  checker.checkAround(9.9999999999999995e-5, 8);
  checker.checkAround(9.9999999999999995e-6, 8);
  checker.checkAround(9.9999999999999995e16, 8);
  checker.checkAround(99999999999999999.0, 8);
  EXPECT_EQ(checker.mismatches(), 0);
  EXPECT_LT(checker.fallbacks(), checker.finite() / 10'000 + 1);
}

TEST(NumberFormat, ExactTiesRoundHalfToEvenWithoutTheLibrary) {
  std::mt19937_64 random(24);
  const std::vector<double> ties = exactTies(random, 2000);
  ASSERT_GT(ties.size(), 30'000u);
  int checkedDigits = 0;
  for (std::size_t i = 0; i < ties.size(); i += 97) {
    ASSERT_EQ(exactSignificantDigits(ties[i]), 18) << libraryReal(ties[i]);
    ++checkedDigits;
  }
  EXPECT_GT(checkedDigits, 300);
  RealChecker checker;
  for (const double t : ties) {
    checker.check(t);
    checker.check(-t);
    checker.checkAround(t, 1);
  }
  EXPECT_EQ(checker.mismatches(), 0);
  EXPECT_EQ(checker.fallbacks(), 0);  // every tie is at a scale whose power of ten is exact
}

TEST(NumberFormat, IntegersAroundEveryPowerOfTenAreTheLibrarysBytes) {
  long mismatches = 0;
  const auto check = [&](long long v) {
    if (ourInt(v) != libraryInt(v) && ++mismatches <= 10)
      ADD_FAILURE() << v << ": ours '" << ourInt(v) << "', to_chars '" << libraryInt(v) << "'";
  };
  for (long long v = 0; v < 10'000'000; ++v) check(v);
  for (long long v = -1'000'000; v < 0; ++v) check(v);
  for (int j = 0; j <= 18; ++j) {
    long long power = 1;
    for (int i = 0; i < j; ++i) power *= 10;
    for (long long d = -2000; d <= 2000; ++d) {
      check(power + d);
      check(-(power + d));
    }
  }
  for (long long around : {LLONG_MIN, LLONG_MAX, (1LL << 32), -(1LL << 32), (1LL << 31)})
    for (long long d = -2000; d <= 2000; ++d) {
      const long long v =
          (d < 0 && around == LLONG_MIN) || (d > 0 && around == LLONG_MAX) ? around - d : around + d;
      check(v);
    }
  std::mt19937_64 random(25);
  for (int i = 0; i < 2'000'000; ++i) check(static_cast<long long>(random()) >> (random() % 64));
  EXPECT_EQ(mismatches, 0);
}

TEST(NumberFormat, UnsignedBelowTwoToTheThirtyTwoAreTheLibrarysBytes) {
  long mismatches = 0;
  const auto check = [&](std::uint32_t n) {
    char ours[kNumberRoom], theirs[16];
    const std::string a(ours, formatUnsigned(ours, n));
    const std::string b(theirs, std::to_chars(theirs, theirs + sizeof theirs, n).ptr);
    if (a != b && ++mismatches <= 10) ADD_FAILURE() << n << ": ours '" << a << "', to_chars '" << b << "'";
  };
  for (std::uint32_t n = 0xFFFFFFFFu - 100'000; n != 0; ++n) check(n);  // up to 2^32 - 1
  std::uint64_t power = 1;
  for (int j = 0; j <= 9; ++j, power *= 10)
    for (std::uint64_t n = power > 5000 ? power - 5000 : 0; n <= power + 5000 && n <= 0xFFFFFFFFu; ++n)
      check(static_cast<std::uint32_t>(n));
  std::mt19937 random(26);
  for (int i = 0; i < 3'000'000; ++i) check(random());
  EXPECT_EQ(mismatches, 0);
}

TEST(NumberFormat, TextWritersPrintNumbersThroughIt) {
  StringWriter writer;
  std::string expected;
  std::mt19937_64 random(27);
  for (int i = 0; i < 100'000; ++i) {
    const double real = std::bit_cast<double>(random());
    const long long integer = static_cast<long long>(random()) >> (random() % 64);
    writer.writeReal(real);
    writer.write(' ');
    writer.writeInt(integer);
    writer.write('\n');
    expected += libraryReal(real) + " " + libraryInt(integer) + "\n";
  }
  EXPECT_EQ(writer.take(), expected);
  std::string appended;
  appendReal(appended, 0.1);
  appendInt(appended, -42);
  EXPECT_EQ(appended, "0.10000000000000001-42");
}

}  // namespace
}  // namespace harley
