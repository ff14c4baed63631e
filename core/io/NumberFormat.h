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
/// word from two four-digit groups of a 40 KB table (digitBytesOfEight), stored whole and shifted past
/// their leading zeros, the length from one table step by the binade: no division, no loop and no branch
/// on the length. (Digit pairs from a 200-byte table with branches on the length were 1.1-1.6x
/// std::to_chars; eight digits split in SWAR lanes by multiplications 1.3-2.3x; the groups 2.5-4x.)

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

/// Every four-digit group 0000 ... 9999 as four ASCII bytes, the first digit in the lowest byte.
inline constexpr auto kFourDigitGroups = [] {
  std::array<std::uint32_t, 10'000> groups{};
  for (std::uint32_t i = 0; i < 10'000; ++i)
    groups[i] = (0x30 + i / 1000) | ((0x30 + i / 100 % 10) << 8) | ((0x30 + i / 10 % 10) << 16) |
                ((0x30 + i % 10) << 24);
  return groups;
}();

/// n / 10^4 for n < 10^8 as (n c) >> 40 with c = ceil(2^40 / 10^4) = 2^40 / 10^4 + e, e = 0.2224...: the
/// error n e / 2^40 stays below 10^-4, the least distance from n / 10^4 up to the next integer, while
/// n < 2^40 / (10^4 e), about 4.9 10^8.
inline constexpr std::uint64_t kTenThousandth = 109'951'163;
static_assert(kTenThousandth * 10'000 - (std::uint64_t{1} << 40) == 2'224 &&
              99'999'999ull * 2'224 < (std::uint64_t{1} << 40));

/// The eight decimal digits of n < 10^8 (leading zeros included) as eight ASCII bytes, the first digit in
/// the lowest byte, so that storing the word little-endian writes them in order.
constexpr std::uint64_t digitBytesOfEight(std::uint32_t n) {
  const std::uint64_t high = (std::uint64_t{n} * kTenThousandth) >> 40;  // n / 10^4
  const std::uint64_t low = n - high * 10'000;
  return kFourDigitGroups[high] | (std::uint64_t{kFourDigitGroups[low]} << 32);
}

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
