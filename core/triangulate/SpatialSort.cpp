#include "triangulate/SpatialSort.h"

#include <algorithm>
#include <numeric>
#include <random>

namespace harley {

namespace {

struct Item {
  double x, y;
  std::uint32_t index;
};

template <int Axis>
inline double coord(const Item& p) {
  return Axis == 0 ? p.x : p.y;
}

// Splits [first, last) at its middle so that the first half holds the smaller (up = true) or larger
// (up = false) coordinates along Axis. Returns the middle.
template <int Axis, bool Up>
Item* splitAtMedian(Item* first, Item* last) {
  Item* middle = first + (last - first) / 2;
  if (first == last || middle == first) return middle;
  std::nth_element(first, middle, last, [](const Item& a, const Item& b) {
    return Up ? coord<Axis>(a) < coord<Axis>(b) : coord<Axis>(a) > coord<Axis>(b);
  });
  return middle;
}

// One level of the Hilbert curve: the cell is cut along Axis (direction UpX), each half along the other
// axis (first half in direction UpY, second half against it), and the four quarters are visited in curve
// order, the first and last with the frame transposed so that the sub-curves join end to end.
template <int Axis, bool UpX, bool UpY>
void hilbertRecurse(Item* first, Item* last) {
  constexpr int kOther = 1 - Axis;
  if (last - first <= 2) {
    if (last - first == 2 && (UpX ? coord<Axis>(first[1]) < coord<Axis>(first[0])
                                  : coord<Axis>(first[1]) > coord<Axis>(first[0])))
      std::swap(first[0], first[1]);
    return;
  }
  Item* m2 = splitAtMedian<Axis, UpX>(first, last);
  Item* m1 = splitAtMedian<kOther, UpY>(first, m2);
  Item* m3 = splitAtMedian<kOther, !UpY>(m2, last);
  hilbertRecurse<kOther, UpY, UpX>(first, m1);
  hilbertRecurse<Axis, UpX, UpY>(m1, m2);
  hilbertRecurse<Axis, UpX, UpY>(m2, m3);
  hilbertRecurse<kOther, !UpY, !UpX>(m3, last);
}

void sortItems(Item* first, Item* last) { hilbertRecurse<0, true, true>(first, last); }

}  // namespace

void hilbertSort(std::span<const Point2> points, std::span<std::uint32_t> indices) {
  std::vector<Item> items(indices.size());
  for (std::size_t k = 0; k < indices.size(); ++k) items[k] = {points[indices[k]].x, points[indices[k]].y, indices[k]};
  sortItems(items.data(), items.data() + items.size());
  for (std::size_t k = 0; k < indices.size(); ++k) indices[k] = items[k].index;
}

std::vector<std::uint32_t> brioOrder(std::span<const Point2> points, std::uint64_t seed) {
  const std::size_t n = points.size();
  std::vector<Item> items(n);
  for (std::size_t k = 0; k < n; ++k) items[k] = {points[k].x, points[k].y, static_cast<std::uint32_t>(k)};
  std::mt19937_64 rng(seed);
  std::shuffle(items.begin(), items.end(), rng);

  // Rounds from the end: the last (largest) round holds 7/8 of what remains, and so on down to a first
  // round small enough to sort in one piece.
  constexpr double kRatio = 0.125;
  constexpr std::size_t kSmallestRound = 64;
  std::size_t end = n;
  while (end > 0) {
    std::size_t begin = end > kSmallestRound ? static_cast<std::size_t>(double(end) * kRatio) : 0;
    if (begin < kSmallestRound) begin = 0;
    sortItems(items.data() + begin, items.data() + end);
    end = begin;
  }
  std::vector<std::uint32_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = items[k].index;
  return order;
}

}  // namespace harley
