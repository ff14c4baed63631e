// The Hilbert key by table look-ups (triangulate/HilbertKey.h), against two oracles of its own: the
// curve's defining property (over the first 4^10 keys, which fill the 2^10 x 2^10 square at the origin,
// every cell has one key, and cells with consecutive keys are side neighbours), and the key one bit of x
// and y at a time as the textbook gives it (the form the engine used before the table, so the insertion
// orders, and the grids written, stay the same).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <random>
#include <vector>

#include "triangulate/HilbertKey.h"

namespace harley {
namespace {

// One level at a time: the quarter's digit, then the frame turned (reflected when x's bit is 1 and y's
// is 0, swapped when y's bit is 0) so the sub-curve is in standard position.
std::uint32_t keyBitByBit(std::uint32_t x, std::uint32_t y) {
  const std::uint32_t n = kHilbertCells;
  x &= n - 1;
  y &= n - 1;
  std::uint32_t key = 0;
  for (std::uint32_t s = n / 2; s > 0; s /= 2) {
    const std::uint32_t rx = (x & s) != 0 ? 1 : 0, ry = (y & s) != 0 ? 1 : 0;
    key += s * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = n - 1 - x;
        y = n - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return key;
}

TEST(HilbertKey, TheFirstKeysFillTheCornerSquareAlongACurveOfNeighbours) {
  constexpr std::uint32_t side = 1u << 10;
  std::vector<std::uint32_t> cellOfKey(side * side, ~0u);
  for (std::uint32_t x = 0; x < side; ++x) {
    for (std::uint32_t y = 0; y < side; ++y) {
      const std::uint32_t key = hilbertKey(x, y);
      ASSERT_LT(key, side * side) << x << ", " << y;
      ASSERT_EQ(cellOfKey[key], ~0u) << "key " << key << " twice";
      cellOfKey[key] = x * side + y;
    }
  }
  EXPECT_EQ(cellOfKey[0], 0u);  // the curve starts at the origin
  for (std::uint32_t key = 1; key < side * side; ++key) {
    const int ax = static_cast<int>(cellOfKey[key - 1] / side),
              ay = static_cast<int>(cellOfKey[key - 1] % side);
    const int bx = static_cast<int>(cellOfKey[key] / side), by = static_cast<int>(cellOfKey[key] % side);
    ASSERT_EQ(std::abs(ax - bx) + std::abs(ay - by), 1) << "keys " << key - 1 << " and " << key;
  }
}

TEST(HilbertKey, TheWholeGridGivesTheBitByBitKeys) {
  constexpr std::uint32_t last = kHilbertCells - 1;
  for (std::uint32_t x : {0u, 1u, 2u, last / 2, last / 2 + 1, last - 1, last})
    for (std::uint32_t y : {0u, 1u, 2u, last / 2, last / 2 + 1, last - 1, last})
      EXPECT_EQ(hilbertKey(x, y), keyBitByBit(x, y)) << x << ", " << y;
  EXPECT_EQ(hilbertKey(0, last), keyBitByBit(0, last));
  EXPECT_EQ(hilbertKey(last, 0), 4u * (kHilbertCells / 2) * (kHilbertCells / 2) - 1);  // the curve's end
  std::mt19937_64 random(20261224);
  for (int k = 0; k < 1000000; ++k) {
    const auto x = static_cast<std::uint32_t>(random()), y = static_cast<std::uint32_t>(random());
    ASSERT_EQ(hilbertKey(x, y), keyBitByBit(x, y)) << x << ", " << y;  // high bits ignored by both
  }
}

}  // namespace
}  // namespace harley
