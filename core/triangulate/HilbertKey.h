#pragma once
/// \file HilbertKey.h
/// The position of a cell along the Hilbert curve over a 2^14 x 2^14 grid (the order the insertion loops
/// visit their points in, triangulate/SpatialSort.cpp), four levels of the curve a table look-up.
///
/// The curve starts at cell (0, 0) and first covers the quarter x < 2^13, y < 2^13, then the one above it
/// (y >= 2^13), then the one above and right, then the one right. At each level the cell's two bits (the
/// x bit and the y bit, read in the quarter's own frame) give the level's digit: 0 for (0, 0), 1 for
/// (0, 1), 2 for (1, 1), 3 for (1, 0). The frame of the next level is the quarter's: when the y bit is 0 it
/// swaps x and y, complementing both first when the x bit is 1. Swapping and complementing both
/// coordinates commute, so a frame is one of four (swapped or not, complemented or not), and the digits of
/// four levels with the frame after them depend only on the frame before and the cell's four x and four y
/// bits: 1024 entries, made at compile time from the rule above.

#include <array>
#include <cstdint>

namespace harley {

inline constexpr int kHilbertOrder = 14;
inline constexpr std::uint32_t kHilbertCells = std::uint32_t{1} << kHilbertOrder;

namespace hilbert_detail {

// Entry (frame << 8 | x bits << 4 | y bits): the four levels' digits in bits 0-7 (the first level highest),
// the frame after them in bits 8-9. A frame's bit 0: x and y swapped; bit 1: both complemented.
constexpr std::array<std::uint16_t, 1024> makeTable() {
  std::array<std::uint16_t, 1024> table{};
  for (std::uint32_t entry = 0; entry < 1024; ++entry) {
    std::uint32_t swapped = (entry >> 8) & 1u, complemented = (entry >> 9) & 1u;
    std::uint32_t digits = 0;
    for (int level = 3; level >= 0; --level) {
      const std::uint32_t bx = ((entry >> (4 + level)) & 1u) ^ complemented;
      const std::uint32_t by = ((entry >> level) & 1u) ^ complemented;
      const std::uint32_t rx = swapped ? by : bx, ry = swapped ? bx : by;
      digits = (digits << 2) | ((3u * rx) ^ ry);
      if (ry == 0) {
        swapped ^= 1u;
        complemented ^= rx;
      }
    }
    table[entry] = static_cast<std::uint16_t>(digits | (swapped << 8) | (complemented << 9));
  }
  return table;
}

inline constexpr std::array<std::uint16_t, 1024> kTable = makeTable();

}  // namespace hilbert_detail

/// The cell (x, y)'s position along the curve, 0 .. 4^14 - 1; bits of x and y from the 14th up are
/// ignored. The 14 levels are taken as 16 whose last two read zero bits, and their digits dropped.
constexpr std::uint32_t hilbertKey(std::uint32_t x, std::uint32_t y) {
  x <<= 2;
  y <<= 2;
  std::uint32_t key = 0, frame = 0;
  for (int shift = 12; shift >= 0; shift -= 4) {
    const std::uint32_t entry =
        hilbert_detail::kTable[(frame << 8) | (((x >> shift) & 15u) << 4) | ((y >> shift) & 15u)];
    key = (key << 8) | (entry & 0xFFu);
    frame = entry >> 8;
  }
  return key >> 4;
}

}  // namespace harley
