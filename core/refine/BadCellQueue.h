#pragma once
/// \file BadCellQueue.h
/// The refinement's priority structure: bad cells in buckets by their badness on a logarithmic scale (64
/// buckets per doubling, so cells within about 1% of each other share a bucket), popped from the worst
/// non-empty bucket. The buckets span the whole range of positive doubles, since solution measures (Case 4)
/// may sit at any scale. Triangle's experience, which we share: buckets beat a binary heap here, since a push
/// is an append and a pop an index walk, with none of the heap's cache misses. Entries remember their
/// cell's corners; the caller drops the ones whose cell has changed since (lazy deletion).
///
/// The order it keeps: with k buckets per doubling, an entry of priority p lies in bucket
/// floor(k (log2 p + 1080)), so every entry that comes out has a priority of at least the largest one left in
/// the queue divided by 2^(1/k) (to the rounding of log2 at a bucket's edge): within 1.09% for k = 64, 9.05%
/// for k = 8. Tests check it with an oracle of their own (AdaptationOrderTest).

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "mesh/Mesh.h"

namespace harley {

class BadCellQueue {
 public:
  /// `perDoubling` buckets for each doubling of the badness: cells within a bucket come out most recent
  /// first, which keeps consecutive refinements near each other (and the memory they touch in cache).
  explicit BadCellQueue(int perDoubling = 64)
      : perDoubling_(perDoubling),
        buckets_(static_cast<std::size_t>(kHighestExponent - kLowestExponent) * perDoubling + 1) {}

  struct Entry {
    double priority;  ///< the measure's order (RefinementMeasure::priority): larger comes out first
    TriangleId triangle;
    std::array<VertexId, 3> v;
  };

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }

  void push(const Entry& e) {
    const std::size_t b = bucketOf(e.priority);
    buckets_[b].push_back(e);
    if (b > top_ || size_ == 0) top_ = b;
    ++size_;
  }

  /// The entry of the worst bucket (the most recently pushed of it); the queue must not be empty.
  const Entry& top() {
    while (buckets_[top_].empty()) --top_;
    return buckets_[top_].back();
  }
  /// The entry that top() would give after one pop() if its bucket still has one, else nullptr (for
  /// prefetching the next cell while this one is refined).
  const Entry* peekNext() const {
    const std::vector<Entry>& b = buckets_[top_];
    return b.size() >= 2 ? &b[b.size() - 2] : nullptr;
  }
  void pop() {
    top();
    buckets_[top_].pop_back();
    --size_;
  }

 private:
  static constexpr int kLowestExponent = -1080;  // below the smallest double: zero shares the lowest bucket
  static constexpr int kHighestExponent = 1030;  // 2^1030 is infinite: only infinity takes the highest

  std::size_t bucketOf(double priority) const {
    if (!(priority < std::ldexp(1.0, kHighestExponent))) return buckets_.size() - 1;
    const double scaled = (std::log2(priority > 0 ? priority : 1e-300) - kLowestExponent) * perDoubling_;
    if (scaled < 0) return 0;
    return static_cast<std::size_t>(scaled);
  }

  int perDoubling_;
  std::vector<std::vector<Entry>> buckets_;
  std::size_t top_ = 0;
  std::size_t size_ = 0;
};

}  // namespace harley
