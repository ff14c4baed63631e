#pragma once
/// \file PowersOfTen.h
/// The powers of ten 10^j, -324 <= j <= 341, as 128-bit truncated binary mantissas, computed at compile
/// time by exact big-integer arithmetic: what `formatReal17` (io/NumberFormat.h) multiplies a double by to
/// find its 17 leading decimal digits, and what it compares a double with to find its decimal exponent.
///
/// Each entry holds T (high:low) and t with 2^127 <= T < 2^128 and T = floor(10^j / 2^t): the first 128
/// bits of 10^j, truncated. So 10^j = (T + delta) 2^t with 0 <= delta < 1, and delta = 0 exactly when
/// `exact` (10^j = 5^j 2^j with 5^j below 2^128, i.e. 0 <= j <= 55); 10^j lies in [2^(t+127), 2^(t+128)).
///
/// For j >= 0 the entry is cut from the integer 10^j; for j < 0 from Q = floor(2^L / 10^-j) with L = 1216
/// (Q has at least 128 bits for every j >= -324), found by dividing 2^L by 10 -j times: each division is a
/// floor, and floor(floor(a / b) / c) = floor(a / (bc)), so Q is the exact floor and its first 128 bits are
/// those of 10^j 2^L, truncated.

#include <array>
#include <bit>
#include <cstdint>

namespace harley::number_format_detail {

struct PowerOfTen {
  std::uint64_t high = 0;  ///< bits 127..64 of T
  std::uint64_t low = 0;   ///< bits 63..0 of T
  /// The least 64-bit M with M 2^64 >= T + delta, i.e. ceil((T + delta) / 2^64): high + 1, or high when
  /// delta = 0 and low = 0. A double's 64-bit normalised significand M is at least 10^j's leading bits
  /// exactly when M >= threshold.
  std::uint64_t threshold = 0;
  int binaryExponent = 0;  ///< t: 10^j = (T + delta) 2^t
  bool exact = false;      ///< delta = 0
};

inline constexpr int kMinPowerOfTen = -324;
inline constexpr int kMaxPowerOfTen = 341;

namespace powers_detail {

/// A non-negative integer of 40 32-bit limbs, least significant first: room for 10^341 (1133 bits) and for
/// 2^1216 (1217 bits).
struct BigInteger {
  static constexpr int kLimbs = 40;
  std::array<std::uint32_t, kLimbs> limb{};

  constexpr void multiplyBy(std::uint32_t factor) {
    std::uint64_t carry = 0;
    for (std::uint32_t& l : limb) {
      const std::uint64_t product = std::uint64_t{l} * factor + carry;
      l = static_cast<std::uint32_t>(product);
      carry = product >> 32;
    }
  }
  constexpr void divideBy(std::uint32_t divisor) {
    std::uint64_t remainder = 0;
    for (int i = kLimbs - 1; i >= 0; --i) {
      const std::uint64_t current = (remainder << 32) | limb[i];
      limb[i] = static_cast<std::uint32_t>(current / divisor);
      remainder = current % divisor;
    }
  }
  /// The 32 bits of the value from bit `position` up (bits below bit 0 read as zero).
  constexpr std::uint32_t bitsFrom(int position) const {
    const int index = position >= 0 ? position / 32 : (position - 31) / 32;  // floor
    const int offset = position - index * 32;
    const std::uint64_t pair = (std::uint64_t{limbAt(index + 1)} << 32) | limbAt(index);
    return static_cast<std::uint32_t>(pair >> offset);
  }
  /// Whether any bit below bit `position` is set.
  constexpr bool anyBitBelow(int position) const {
    for (int i = 0; i < kLimbs && i * 32 < position; ++i) {
      const int bits = position - i * 32;
      const std::uint32_t mask = bits >= 32 ? ~std::uint32_t{0} : (std::uint32_t{1} << bits) - 1;
      if ((limb[i] & mask) != 0) return true;
    }
    return false;
  }
  constexpr int bitLength() const {
    for (int i = kLimbs - 1; i >= 0; --i)
      if (limb[i] != 0) return i * 32 + 32 - std::countl_zero(limb[i]);
    return 0;
  }

 private:
  constexpr std::uint32_t limbAt(int i) const { return i >= 0 && i < kLimbs ? limb[i] : 0; }
};

/// The first 128 bits of `value` (bits below bit 0 counted as zero), which stands for 10^j 2^scale: so
/// the entry's t is bitLength - 128 + scale.
constexpr PowerOfTen leadingBits(const BigInteger& value, int scale, bool valueIsExact) {
  const int lowest = value.bitLength() - 128;  // the bit of value that becomes bit 0 of T
  PowerOfTen p;
  p.low = (std::uint64_t{value.bitsFrom(lowest + 32)} << 32) | value.bitsFrom(lowest);
  p.high = (std::uint64_t{value.bitsFrom(lowest + 96)} << 32) | value.bitsFrom(lowest + 64);
  p.binaryExponent = lowest + scale;
  p.exact = valueIsExact && !value.anyBitBelow(lowest);
  p.threshold = p.high + ((p.exact && p.low == 0) ? 0 : 1);
  return p;
}

constexpr int kNegativeScale = 1216;

constexpr std::array<PowerOfTen, kMaxPowerOfTen - kMinPowerOfTen + 1> makePowersOfTen() {
  std::array<PowerOfTen, kMaxPowerOfTen - kMinPowerOfTen + 1> table{};
  BigInteger power;
  power.limb[0] = 1;
  for (int j = 0; j <= kMaxPowerOfTen; ++j) {
    table[j - kMinPowerOfTen] = leadingBits(power, 0, true);
    power.multiplyBy(10);
  }
  BigInteger quotient;
  quotient.limb[kNegativeScale / 32] = 1;  // 2^1216
  for (int j = -1; j >= kMinPowerOfTen; --j) {
    quotient.divideBy(10);
    // 10^j is not a dyadic rational, so no entry of a negative power is exact.
    table[j - kMinPowerOfTen] = leadingBits(quotient, -kNegativeScale, false);
  }
  return table;
}

}  // namespace powers_detail

inline constexpr auto kPowersOfTen = powers_detail::makePowersOfTen();

constexpr const PowerOfTen& powerOfTen(int j) { return kPowersOfTen[j - kMinPowerOfTen]; }

/// The binade of 10^j: 2^b <= 10^j < 2^(b+1).
constexpr int binadeOfPowerOfTen(int j) { return powerOfTen(j).binaryExponent + 127; }

/// floor(b log10 2), for the binades of every double (proven for them below).
constexpr int floorLog10OfPowerOfTwo(int b) { return (b * 78913) >> 18; }

/// The proof that floorLog10OfPowerOfTwo is exact for every binade a double can have, normalised
/// subnormals included (2^-1074 ... 2^1023): with d = floorLog10OfPowerOfTwo(b), 10^d <= 2^b < 10^(d+1),
/// read from the table's binades (10^d <= 2^b exactly when 10^d's binade is below b, or d = b = 0).
constexpr bool floorLog10IsExactForDoubles() {
  for (int b = -1074; b <= 1023; ++b) {
    const int d = floorLog10OfPowerOfTwo(b);
    const bool atOrBelow = binadeOfPowerOfTen(d) < b || (d == 0 && b == 0);
    const int nextBinade = binadeOfPowerOfTen(d + 1);
    const bool nextAbove = nextBinade > b || (nextBinade == b && d + 1 != 0);
    if (!atOrBelow || !nextAbove) return false;
  }
  return true;
}
static_assert(floorLog10IsExactForDoubles());

/// The threshold high(T) + 1 must not wrap.
constexpr bool noHighPartIsAllOnes() {
  for (const PowerOfTen& p : kPowersOfTen)
    if (p.high == ~std::uint64_t{0}) return false;
  return true;
}
static_assert(noHighPartIsAllOnes());
static_assert(powerOfTen(0).high == std::uint64_t{1} << 63 && powerOfTen(0).low == 0 &&
              powerOfTen(0).binaryExponent == -127 && powerOfTen(0).exact);
static_assert(powerOfTen(55).exact && !powerOfTen(56).exact && !powerOfTen(-1).exact);

}  // namespace harley::number_format_detail
