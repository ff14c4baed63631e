// The powers of ten formatReal17 multiplies by (io/PowersOfTen.h), checked entry by entry against GMP's
// integers: T = floor(10^j / 2^t) with 2^127 <= T < 2^128, exact when nothing was cut, and the threshold
// ceil((T + delta) / 2^64) that finds a double's decimal exponent.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cstdint>

#include "io/PowersOfTen.h"

namespace harley {
namespace {

using number_format_detail::kMaxPowerOfTen;
using number_format_detail::kMinPowerOfTen;
using number_format_detail::powerOfTen;

mpz_class fromWords(std::uint64_t high, std::uint64_t low) {
  mpz_class value = static_cast<unsigned long>(high >> 32);
  value <<= 32;
  value += static_cast<unsigned long>(high & 0xFFFFFFFFu);
  value <<= 32;
  value += static_cast<unsigned long>(low >> 32);
  value <<= 32;
  value += static_cast<unsigned long>(low & 0xFFFFFFFFu);
  return value;
}

TEST(PowersOfTen, EveryEntryIsTheTruncatedMantissaGmpComputes) {
  const mpz_class two127 = mpz_class(1) << 127;
  const mpz_class two128 = mpz_class(1) << 128;
  for (int j = kMinPowerOfTen; j <= kMaxPowerOfTen; ++j) {
    // 10^j = numerator / denominator, both integers.
    mpz_class numerator = 1, denominator = 1;
    mpz_class ten = 10;
    mpz_pow_ui((j >= 0 ? numerator : denominator).get_mpz_t(), ten.get_mpz_t(),
               static_cast<unsigned long>(j >= 0 ? j : -j));
    // The t with 2^127 <= 10^j / 2^t < 2^128, found by search from the bit lengths.
    int t = static_cast<int>(mpz_sizeinbase(numerator.get_mpz_t(), 2)) -
            static_cast<int>(mpz_sizeinbase(denominator.get_mpz_t(), 2)) - 128;
    mpz_class scaled, remainder;
    bool found = false;
    for (int attempt = 0; attempt < 4 && !found; ++attempt, ++t) {
      mpz_class top = numerator, bottom = denominator;
      if (t >= 0)
        bottom <<= t;
      else
        top <<= -t;
      mpz_fdiv_qr(scaled.get_mpz_t(), remainder.get_mpz_t(), top.get_mpz_t(), bottom.get_mpz_t());
      found = scaled >= two127 && scaled < two128;
      if (found) --t;  // undo the loop's step
    }
    ASSERT_TRUE(found) << "j = " << j;
    const auto& entry = powerOfTen(j);
    EXPECT_EQ(fromWords(entry.high, entry.low), scaled) << "j = " << j;
    EXPECT_EQ(entry.binaryExponent, t) << "j = " << j;
    EXPECT_EQ(entry.exact, remainder == 0) << "j = " << j;
    // The least M with M 2^64 >= 10^j / 2^t.
    mpz_class threshold;
    mpz_class top = numerator, bottom = denominator;
    if (t >= 0)
      bottom <<= t;
    else
      top <<= -t;
    bottom <<= 64;
    mpz_cdiv_q(threshold.get_mpz_t(), top.get_mpz_t(), bottom.get_mpz_t());
    EXPECT_EQ(fromWords(0, entry.threshold), threshold) << "j = " << j;
  }
}

}  // namespace
}  // namespace harley
