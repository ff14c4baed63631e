#pragma once
/// \file NumberFormat.h
/// The text writers' number formatting (issue 20 item 5): a double with 17 significant digits, byte for
/// byte what `std::to_chars(..., std::chars_format::general, 17)` (C's "%.17g") writes, and an integer,
/// byte for byte what `std::to_chars` writes, both several times faster than the library.
///
/// Both write into a buffer the caller sizes with kNumberRoom: they may store scratch bytes past the end
/// they return, never past out + kNumberRoom.
///
/// Integers below 10^8 (every id of a grid below 10^8 points) are eight digits made at once in a 64-bit
/// word, by multiplications that split all its lanes together (digitBytesOfEight), stored whole and
/// shifted past their leading zeros: no division, no table, no loop and no branch on the length.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace harley {

/// The room formatReal17 and formatInt need at `out` (the longest real is 24 characters).
inline constexpr std::size_t kNumberRoom = 48;

/// Writes `value` exactly as std::to_chars(out, out + kNumberRoom, value, std::chars_format::general, 17)
/// does ("0.10000000000000001", "1", "1e+300", "-0", "inf", "-nan") and returns the end.
char* formatReal17(char* out, double value);

/// formatReal17's own path alone: nullptr for infinity and NaN, and where its error bound does not decide
/// the rounding (formatReal17 then asks std::to_chars). For the tests, which count how rarely that is.
char* formatReal17Fast(char* out, double value);

namespace number_format_detail {

/// The eight decimal digits of n < 10^8 (leading zeros included) as eight ASCII bytes, the first digit in
/// the lowest byte, so that storing the word little-endian writes them in order. Split in lanes, each step
/// a multiplication that divides every lane at once: n into n / 10^4 and n % 10^4 (two 32-bit lanes), each
/// into / 100 and % 100 (16-bit lanes), each into / 10 and % 10 (bytes). The divisions by reciprocals are
/// exact over the lanes' ranges (checked below, and n / 10^4 by the bound of the header: n 0.2224 < 2^40 /
/// 10^4), and no lane's product reaches the next lane's bits.
constexpr std::uint64_t digitBytesOfEight(std::uint32_t n) {
  // Each step puts quotient | remainder << width as lanes 2^width - quotient (100 2^width - 1), which
  // needs no borrow between lanes since every lane's result is that non-negative pair.
  const std::uint64_t high = (std::uint64_t{n} * 109'951'163) >> 40;  // n / 10^4
  std::uint64_t lanes = (std::uint64_t{n} << 32) - high * ((10'000ull << 32) - 1);
  const std::uint64_t hundreds = ((lanes * 10'486) >> 20) & 0x0000'007F'0000'007F;
  lanes = (lanes << 16) - hundreds * ((100ull << 16) - 1);
  const std::uint64_t tens = ((lanes * 103) >> 10) & 0x000F'000F'000F'000F;
  lanes = (lanes << 8) - tens * ((10ull << 8) - 1);
  return lanes | 0x3030'3030'3030'3030;
}

constexpr bool laneDivisionsAreExact() {
  for (std::uint64_t l = 0; l < 10'000; ++l)
    if (((l * 10'486) >> 20) != l / 100) return false;
  for (std::uint64_t l = 0; l < 100; ++l)
    if (((l * 103) >> 10) != l / 10) return false;
  return 99'999'999ull * 109'951'163 < (std::uint64_t{1} << 63) &&
         (99'999'999ull * 109'951'163 >> 40) == 9'999 && (10'000ull * 109'951'163 >> 40) == 1 &&
         (9'999ull * 109'951'163 >> 40) == 0;
}
static_assert(laneDivisionsAreExact());

inline void storeWord(char* out, std::uint64_t bytes) {
  static_assert(std::endian::native == std::endian::little, "digit words are stored little-endian");
  std::memcpy(out, &bytes, 8);
}

/// Exactly eight digits of n < 10^8, leading zeros included.
inline char* putEightDigits(char* out, std::uint32_t n) {
  storeWord(out, digitBytesOfEight(n));
  return out + 8;
}

/// Per binade j (2^j <= n < 2^(j+1)): d << 32 with d the digits of 2^j, plus 2^32 - 10^d when 10^d is
/// in the binade, so that (n + entry) >> 32 is d, or d + 1 exactly when n >= 10^d.
inline constexpr auto kDigitCountSteps = [] {
  std::array<std::uint64_t, 32> steps{};
  for (int j = 0; j < 32; ++j) {
    const std::uint64_t lowest = std::uint64_t{1} << j;
    std::uint64_t power = 10;
    int digits = 1;
    while (power <= lowest) {
      power *= 10;
      ++digits;
    }
    steps[j] = (std::uint64_t(digits) << 32) + (power < 2 * lowest ? (std::uint64_t{1} << 32) - power : 0);
  }
  return steps;
}();

/// The number of decimal digits of n (1 for 0): one table step by the binade, no multiplication.
inline int decimalDigits(std::uint32_t n) {
  return static_cast<int>((n + kDigitCountSteps[std::bit_width(n | 1) - 1]) >> 32);
}

/// An unsigned value of 2^32 or more (three or more groups of eight digits at most).
char* formatLargeUnsigned(char* out, std::uint64_t value);

}  // namespace number_format_detail

/// Writes n as std::to_chars does (no sign, no leading zeros) and returns the end.
inline char* formatUnsigned(char* out, std::uint32_t n) {
  using namespace number_format_detail;
  if (n >= 100'000'000) {
    const std::uint32_t high = n / 100'000'000;  // 1 ... 42
    if (high >= 10) *out++ = static_cast<char>('0' + high / 10);
    *out++ = static_cast<char>('0' + high % 10);
    return putEightDigits(out, n - high * 100'000'000);
  }
  if (n < 10) {  // the grid's "no cell" 0 and small counts: one character
    *out = static_cast<char>('0' + n);
    return out + 1;
  }
  // The length from the comparisons alone, so that the next number's place is known before the digits.
  const int digits = decimalDigits(n);
  storeWord(out, digitBytesOfEight(n) >> (8 * (8 - digits)));  // past the leading zeros
  return out + digits;
}

/// Writes `value` as std::to_chars does ("-12", "0", "-9223372036854775808") and returns the end.
inline char* formatInt(char* out, long long value) {
  std::uint64_t magnitude = static_cast<std::uint64_t>(value);
  if (value < 0) {
    *out++ = '-';
    magnitude = 0 - magnitude;
  }
  if (magnitude <= 0xFFFFFFFFu) return formatUnsigned(out, static_cast<std::uint32_t>(magnitude));
  return number_format_detail::formatLargeUnsigned(out, magnitude);
}

}  // namespace harley
