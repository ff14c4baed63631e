#include "partition/Bisection.h"

#include <algorithm>
#include <numeric>

namespace harley {

std::size_t weightedSplit(std::span<const double> key, std::span<const std::uint32_t> weight,
                          std::uint64_t target, std::uint32_t minCount, std::vector<std::uint32_t>& order) {
  const std::size_t n = key.size();
  order.resize(n);
  std::iota(order.begin(), order.end(), 0u);
  if (n == 0) return 0;
  const auto less = [&](std::uint32_t a, std::uint32_t b) {
    return key[a] < key[b] || (key[a] == key[b] && a < b);
  };

  // Narrow [lo, hi) round the first prefix that reaches the target; everything before lo is smaller than
  // everything in the range, which is smaller than everything after hi. `before` is the weight before lo.
  std::size_t lo = 0, hi = n;
  std::uint64_t before = 0;
  while (hi - lo > 32) {
    const std::size_t mid = lo + (hi - lo) / 2;
    std::nth_element(order.begin() + lo, order.begin() + mid, order.begin() + hi, less);
    std::uint64_t w = 0;
    for (std::size_t i = lo; i < mid; ++i) w += weight[order[i]];
    if (before + w >= target) {
      hi = mid;
    } else {
      before += w;
      lo = mid;
    }
  }
  std::sort(order.begin() + lo, order.begin() + hi, less);
  // k: the first prefix length whose weight reaches the target (n if none does).
  std::size_t k = lo;
  std::uint64_t prefix = before;
  // (The range always holds that prefix: hi moved only when the prefix up to it reached the target.)
  while (k < hi && prefix < target) {
    prefix += weight[order[k]];
    ++k;
  }
  // Prefer k - 1 when it is nearer the target (or as near).
  if (k > 0 && prefix > target) {
    const std::uint64_t without = prefix - weight[order[k - 1]];
    if (target - without <= prefix - target) --k;
  }
  const std::size_t low = std::min<std::size_t>(minCount, n / 2), high = n - low;
  const std::size_t clamped = std::clamp(k, low, high);
  if (clamped != k) {
    std::nth_element(order.begin(), order.begin() + clamped, order.end(), less);
    k = clamped;
  }
  return k;
}

}  // namespace harley
