#include "triangulate/SpatialSort.h"

#include <algorithm>
#include <bit>
#include <numeric>
#include <random>

#include "triangulate/HilbertKey.h"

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
    if (last - first == 2 &&
        (UpX ? coord<Axis>(first[1]) < coord<Axis>(first[0]) : coord<Axis>(first[1]) > coord<Axis>(first[0])))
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

// The Hilbert grid's size (triangulate/HilbertKey.h).
constexpr int kOrder = kHilbertOrder;
constexpr std::uint32_t kCells = kHilbertCells;

struct Keyed {
  std::uint32_t key;
  std::uint32_t index;
};

// Least-significant-digit radix sort on the 32-bit key, 8 bits a pass: linear time, and stable.
void radixSort(std::vector<Keyed>& items) {
  std::vector<Keyed> scratch(items.size());
  for (int shift = 0; shift < 32; shift += 8) {
    std::size_t count[257] = {};
    for (const Keyed& k : items) ++count[((k.key >> shift) & 0xFFu) + 1];
    if (count[1 + ((items.empty() ? 0 : items[0].key >> shift) & 0xFFu)] == items.size())
      continue;  // one bucket
    for (int b = 0; b < 256; ++b) count[b + 1] += count[b];
    for (const Keyed& k : items) scratch[count[(k.key >> shift) & 0xFFu]++] = k;
    items.swap(scratch);
  }
}

// Maps coordinates onto the Hilbert grid over a bounding box, one scale for both axes so the cells are
// square; the half-differences keep the span finite for the widest double ranges.
class GridMap {
 public:
  template <class Range>
  explicit GridMap(const Range& pointsInBox) {
    bool first = true;
    double maxX = 0.0, maxY = 0.0;
    for (const Point2& q : pointsInBox) {
      if (first) {
        minX_ = maxX = q.x;
        minY_ = maxY = q.y;
        first = false;
      }
      minX_ = std::min(minX_, q.x);
      maxX = std::max(maxX, q.x);
      minY_ = std::min(minY_, q.y);
      maxY = std::max(maxY, q.y);
    }
    const double span = std::max(0.5 * maxX - 0.5 * minX_, 0.5 * maxY - 0.5 * minY_);
    scale_ = span > 0.0 ? double(kCells - 1) / (2.0 * span) : 0.0;
  }
  std::uint32_t key(const Point2& q) const {
    const auto gx = static_cast<std::uint32_t>(std::min(double(kCells - 1), (q.x - minX_) * scale_));
    const auto gy = static_cast<std::uint32_t>(std::min(double(kCells - 1), (q.y - minY_) * scale_));
    return hilbertKey(gx, gy);
  }

 private:
  double minX_ = 0.0, minY_ = 0.0, scale_ = 0.0;
};

// Items that share their whole key (points crowded into one grid cell, as in a cluster inside a huge
// spread) are ordered by the median-split recursion, which adapts to any distribution.
void orderCrowdedCells(std::span<const Point2> points, std::vector<Keyed>& items) {
  constexpr std::size_t kCrowdedCell = 32;
  std::vector<Item> crowd;
  for (std::size_t k = 0, end; k < items.size(); k = end) {
    end = k + 1;
    while (end < items.size() && items[end].key == items[k].key) ++end;
    if (end - k < kCrowdedCell) continue;
    crowd.resize(end - k);
    for (std::size_t m = k; m < end; ++m)
      crowd[m - k] = {points[items[m].index].x, points[items[m].index].y, items[m].index};
    sortItems(crowd.data(), crowd.data() + crowd.size());
    for (std::size_t m = k; m < end; ++m) items[m].index = crowd[m - k].index;
  }
}

// splitmix64 finaliser: a well-mixed hash of a point's index, from which its BRIO round is drawn.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

void hilbertSort(std::span<const Point2> points, std::span<std::uint32_t> indices) {
  if (indices.size() < 2) return;
  std::vector<Point2> selected(indices.size());
  for (std::size_t k = 0; k < indices.size(); ++k) selected[k] = points[indices[k]];
  const GridMap grid(selected);
  std::vector<Keyed> items(indices.size());
  for (std::size_t k = 0; k < indices.size(); ++k) items[k] = {grid.key(selected[k]), indices[k]};
  radixSort(items);
  orderCrowdedCells(points, items);
  for (std::size_t k = 0; k < indices.size(); ++k) indices[k] = items[k].index;
}

std::vector<std::uint32_t> brioOrder(std::span<const Point2> points, std::uint64_t seed) {
  // Each point draws its round at random: the last round with probability 7/8, the one before with 7/64,
  // and so on (three random bits a round), which is the BRIO's geometric sampling. The round goes into the
  // top bits of the sort key and the Hilbert position into the low ones, so one radix sort over keys
  // computed in input order (sequential memory access) yields every round sorted along the curve.
  constexpr int kRoundBits = 32 - 2 * kOrder;
  constexpr std::uint32_t kLastRound = (1u << kRoundBits) - 1;
  const std::size_t n = points.size();
  const GridMap grid(points);
  std::vector<Keyed> items(n);
  for (std::size_t k = 0; k < n; ++k) {
    // One round earlier for each group of three zero bits at the bottom, down to round 0.
    const std::uint64_t bits = mix(seed ^ (std::uint64_t(k) * 0xD1B54A32D192ED03ull));
    const auto zeroGroups = static_cast<std::uint32_t>(std::countr_zero(bits) / 3);
    const std::uint32_t round = kLastRound - std::min(zeroGroups, kLastRound);
    items[k] = {(round << (2 * kOrder)) | grid.key(points[k]), static_cast<std::uint32_t>(k)};
  }
  radixSort(items);
  orderCrowdedCells(points, items);
  std::vector<std::uint32_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = items[k].index;
  return order;
}

}  // namespace harley
