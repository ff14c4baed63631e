#include "partition/Bisection.h"

#include <algorithm>
#include <numeric>
#include <utility>

namespace harley {

std::size_t weightedSplit(std::span<const double> key, std::span<const std::uint32_t> weight,
                          std::uint64_t target, std::uint32_t minCount, std::vector<std::uint32_t>& order) {
  const std::size_t n = key.size();
  // (key, index) pairs side by side: the selection compares them without an indirection, and the pairs'
  // order is the rule's (key, then index).
  std::vector<std::pair<double, std::uint32_t>> item(n);
  for (std::uint32_t i = 0; i < n; ++i) item[i] = {key[i], i};
  const auto finish = [&](std::size_t k) {
    order.resize(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = item[i].second;
    return k;
  };
  if (n == 0) return finish(0);

  // Narrow [lo, hi) round the first prefix that reaches the target; everything before lo is smaller than
  // everything in the range, which is smaller than everything after hi. `before` is the weight before lo.
  std::size_t lo = 0, hi = n;
  std::uint64_t before = 0;
  while (hi - lo > 32) {
    const std::size_t mid = lo + (hi - lo) / 2;
    std::nth_element(item.begin() + lo, item.begin() + mid, item.begin() + hi);
    std::uint64_t w = 0;
    for (std::size_t i = lo; i < mid; ++i) w += weight[item[i].second];
    if (before + w >= target) {
      hi = mid;
    } else {
      before += w;
      lo = mid;
    }
  }
  std::sort(item.begin() + lo, item.begin() + hi);
  // k: the first prefix length whose weight reaches the target (n if none does). The range always holds
  // that prefix: hi moved only when the prefix up to it reached the target.
  std::size_t k = lo;
  std::uint64_t prefix = before;
  while (k < hi && prefix < target) {
    prefix += weight[item[k].second];
    ++k;
  }
  // Prefer k - 1 when it is nearer the target (or as near).
  if (k > 0 && prefix > target) {
    const std::uint64_t without = prefix - weight[item[k - 1].second];
    if (target - without <= prefix - target) --k;
  }
  const std::size_t low = std::min<std::size_t>(minCount, n / 2), high = n - low;
  const std::size_t clamped = std::clamp(k, low, high);
  if (clamped != k) {
    std::nth_element(item.begin(), item.begin() + clamped, item.end());
    k = clamped;
  }
  return finish(k);
}

}  // namespace harley
