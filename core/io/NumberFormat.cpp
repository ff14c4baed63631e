#include "io/NumberFormat.h"

// formatReal17: the 17 significant digits of a double, rounded half to even as %.17g rounds them.
//
// A finite nonzero |x| is M 2^E with 2^63 <= M < 2^64 (subnormals normalised too), in the binade
// 2^b <= |x| < 2^(b+1), b = E + 63. Its decimal exponent X = floor(log10 |x|) is d = floor(b log10 2) or
// d + 1 (the binade spans less than a factor 10), and it is d + 1 exactly when 10^(d+1) lies in the same
// binade and |x| >= 10^(d+1): with 10^(d+1) = (T + delta) 2^t, t = b - 127, that is M 2^64 >= T + delta,
// i.e. M >= the entry's threshold (io/PowersOfTen.h).
//
// Then with k = 16 - X, |x| 10^k lies in [10^16, 10^17): its integer part is the 17 digits and its
// fraction decides the rounding. With 10^k = (T + delta) 2^t, |x| 10^k = (P + M delta) 2^-s where
// P = M T (192 bits, exact) and s = -(E + t), which lies in [134, 138] (2^190 <= P <= |x| 10^k 2^s < 2^(57+s)
// and 2^(53+s) < |x| 10^k 2^s < P + 2^64 < 2^193). So P >> s is the integer part q and F = P mod 2^s the
// fraction, low by the error err = M delta, 0 <= err < 2^64 (err = 0 for an exact entry). With the
// fraction's first 64 bits f = floor(F / 2^(s-64)), the true fraction times 2^64 lies in
// [f, f + 1 + 2^(128-s)), within [f, f + 2), so with h = 2^63:
//   * f <= h - 2: the true fraction is below a half (and q is the true integer part): round down;
//   * f >= h + 1: the true value is above q + 1/2 and below q + 1 + 2^-63, so it rounds to q + 1 whether or
//     not it is past q + 1 (the usual case when |x| 10^k is an integer and T is truncated: f is then
//     2^64 - 1): round up;
//   * f is h - 1 or h: the error may decide, and std::to_chars is asked, unless the entry is exact: then
//     f = h - 1 is below the half, and f = h is the half exactly when no bit of F below f's is set (an
//     exact tie, which rounds to the even q), else above it.
// The q so rounded is in [10^16, 10^17] (10^17: one more decimal place), also where q was 10^16 - 1 with
// the true value at or just past 10^16.
// Exact ties need no fallback: |x| 10^k = q + 1/2 makes 2 |x| 10^k an odd integer above 2 10^16 > 2^53,
// impossible for k < 0 (it would be the odd part of m divided by 5^-k, below 2^53) and for k > 55 (then
// |x| < 10^-39 and |x| = odd / 2^(k+1), so |x| 10^k >= 5^k / 2 > 10^17); every tie has an exact entry.
// For the other entries the fallback needs f to be h - 1 or h: about 2 in 2^64 of all doubles.

#include <bit>
#include <charconv>
#include <cstring>

#include "io/PowersOfTen.h"

namespace harley {

namespace number_format_detail {

char* formatLargeUnsigned(char* out, std::uint64_t value) {
  constexpr std::uint64_t kEightDigits = 100'000'000;
  if (value < kEightDigits * kEightDigits) {
    const std::uint64_t high = value / kEightDigits;  // below 10^8: value < 10^16
    out = formatUnsigned(out, static_cast<std::uint32_t>(high));
    return putEightDigits(out, static_cast<std::uint32_t>(value - high * kEightDigits));
  }
  const std::uint64_t high = value / (kEightDigits * kEightDigits);  // at most 1844
  const std::uint64_t rest = value - high * (kEightDigits * kEightDigits);
  out = formatUnsigned(out, static_cast<std::uint32_t>(high));
  out = putEightDigits(out, static_cast<std::uint32_t>(rest / kEightDigits));
  return putEightDigits(out, static_cast<std::uint32_t>(rest % kEightDigits));
}

}  // namespace number_format_detail

namespace {

using namespace number_format_detail;

__extension__ typedef unsigned __int128 Uint128;

constexpr std::uint64_t kSeventeenDigits = 10'000'000'000'000'000;  // 10^16, the smallest
constexpr int kDigits = 17;
constexpr std::uint64_t kZeroBytes = 0x3030'3030'3030'3030;

/// The 17 digits of q in [10^16, 10^17): the first, then digits 2-9 and 10-17 as digit words
/// (digitBytesOfEight), and how many are left without the trailing zeros.
struct SeventeenDigits {
  char first;
  std::uint64_t middle;
  std::uint64_t last;
  int count;
};

SeventeenDigits seventeenDigitsOf(std::uint64_t q) {
  const std::uint64_t first = q / kSeventeenDigits;
  const std::uint64_t rest = q - first * kSeventeenDigits;
  SeventeenDigits d{static_cast<char>('0' + first),
                    digitBytesOfEight(static_cast<std::uint32_t>(rest / 100'000'000)),
                    digitBytesOfEight(static_cast<std::uint32_t>(rest % 100'000'000)), kDigits};
  // Trailing zeros are the high bytes equal to '0' (the last digit in the highest byte).
  if (d.last != kZeroBytes)
    d.count -= std::countl_zero(d.last ^ kZeroBytes) / 8;
  else if (d.middle != kZeroBytes)
    d.count -= 8 + std::countl_zero(d.middle ^ kZeroBytes) / 8;
  else
    d.count = 1;
  return d;
}

/// The e+XX of d.ddde+XX: at least two exponent digits (three from 100 on), without a branch.
char* putExponent(char* out, int exponent) {
  out[0] = 'e';
  out[1] = exponent < 0 ? '-' : '+';
  const unsigned magnitude = static_cast<unsigned>(exponent < 0 ? -exponent : exponent);
  const int wide = magnitude >= 100 ? 1 : 0;
  out[2] = static_cast<char>('0' + magnitude / 100);  // overwritten below when there is no third digit
  out[2 + wide] = static_cast<char>('0' + magnitude / 10 % 10);
  out[3 + wide] = static_cast<char>('0' + magnitude % 10);
  return out + 4 + wide;
}

/// Digit word `word` stored at `out` with a point after its first `before` digits (0 <= before < 8): the
/// word, the point over its digit `before`, then the word shifted by `before` digits one place on. Only
/// stores, each after those it overwrites, so nothing is read back from memory.
void putWordWithPoint(char* out, std::uint64_t word, int before) {
  storeWord(out, word);
  out[before] = '.';
  storeWord(out + before + 1, word >> (8 * before));
}

/// %g's layout of the digits with decimal exponent X: fixed for -4 <= X < 17, else d.ddde+XX; trailing
/// zeros of the fraction and a bare point removed. The words' stores may run past the end returned
/// (never past out + 26).
char* layOut(char* out, const SeventeenDigits& d, int exponent) {
  if (exponent >= kDigits || exponent < -4) {
    out[0] = d.first;
    if (d.count == 1) return putExponent(out + 1, exponent);
    out[1] = '.';
    storeWord(out + 2, d.middle);
    storeWord(out + 10, d.last);
    return putExponent(out + 1 + d.count, exponent);
  }
  if (exponent < 0) {
    std::memcpy(out, "0.000", 5);  // "0." and the -X - 1 zeros after the point
    char* const digits = out + 1 - exponent;
    digits[0] = d.first;
    storeWord(digits + 1, d.middle);
    storeWord(digits + 9, d.last);
    return digits + d.count;
  }
  const int integerDigits = exponent + 1;  // 1 ... 17
  out[0] = d.first;
  if (d.count <= integerDigits) {  // an integer: its digits, and zeros where the fraction was removed
    storeWord(out + 1, d.middle);
    storeWord(out + 9, d.last);
    return out + integerDigits;
  }
  if (integerDigits <= 8) {  // the point among digits 2-9
    putWordWithPoint(out + 1, d.middle, integerDigits - 1);
    storeWord(out + 10, d.last);
  } else {
    storeWord(out + 1, d.middle);
    putWordWithPoint(out + 9, d.last, integerDigits - 9);
  }
  return out + d.count + 1;
}

}  // namespace

char* formatReal17Fast(char* out, double value) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(value);
  const int biased = static_cast<int>((bits >> 52) & 0x7FF);
  std::uint64_t significand = bits & ((std::uint64_t{1} << 52) - 1);
  if (biased == 0x7FF) return nullptr;  // infinity and NaN: as the library spells them
  *out = '-';
  out += bits >> 63;  // no branch on the sign
  if (biased == 0 && significand == 0) {
    *out = '0';
    return out + 1;
  }
  int exponent = -1074;  // of the significand's last bit
  if (biased != 0) {
    significand |= std::uint64_t{1} << 52;
    exponent = biased - 1075;
  }
  const int shift = std::countl_zero(significand);
  const std::uint64_t m = significand << shift;  // |x| = m 2^(exponent - shift)
  exponent -= shift;
  const int binade = exponent + 63;

  int decimal = floorLog10OfPowerOfTwo(binade);
  const PowerOfTen& next = powerOfTen(decimal + 1);
  if (next.binaryExponent + 127 == binade && m >= next.threshold) ++decimal;

  const PowerOfTen& scale = powerOfTen(kDigits - 1 - decimal);
  const Uint128 highProduct = static_cast<Uint128>(m) * scale.high;
  const Uint128 lowProduct = static_cast<Uint128>(m) * scale.low;
  const std::uint64_t p0 = static_cast<std::uint64_t>(lowProduct);
  const Uint128 middle = (lowProduct >> 64) + static_cast<std::uint64_t>(highProduct);
  const std::uint64_t p1 = static_cast<std::uint64_t>(middle);
  const std::uint64_t p2 =
      static_cast<std::uint64_t>(highProduct >> 64) + static_cast<std::uint64_t>(middle >> 64);

  const int s = -(exponent + scale.binaryExponent);
  const int topShift = s - 128;                       // the integer part q is p2 >> topShift
  if (topShift < 6 || topShift > 10) return nullptr;  // never: s is in [134, 138]; kept as a guard
  std::uint64_t q = p2 >> topShift;
  // The fraction's first 64 bits: floor(F / 2^(s-64)); F + err is below (fraction + 1 + 2^(128-s)) 2^(s-64).
  const std::uint64_t fraction = (p2 << (64 - topShift)) | (p1 >> topShift);
  constexpr std::uint64_t kHalf = std::uint64_t{1} << 63;
  bool up = fraction > kHalf;
  if (fraction - (kHalf - 1) <= 1) [[unlikely]] {  // 2^63 - 1 or 2^63: the error may reach the half
    if (!scale.exact) return nullptr;
    // No error: 2^63 - 1 is below the half; 2^63 is the half exactly when no bit below is set.
    const bool bitsBelow = ((p1 & ((std::uint64_t{1} << topShift) - 1)) | p0) != 0;
    up = fraction == kHalf && (bitsBelow || (q & 1) != 0);
  }
  q += up ? 1 : 0;
  if (q < kSeventeenDigits || q > 10 * kSeventeenDigits) return nullptr;  // never: the exponent is exact
  if (q == 10 * kSeventeenDigits) {  // 99999999999999999.5 -> 10^17: one more decimal place
    q = kSeventeenDigits;
    ++decimal;
  }
  return layOut(out, seventeenDigitsOf(q), decimal);
}

char* formatReal17(char* out, double value) {
  if (char* const end = formatReal17Fast(out, value)) return end;
  return std::to_chars(out, out + kNumberRoom, value, std::chars_format::general, 17).ptr;
}

}  // namespace harley
