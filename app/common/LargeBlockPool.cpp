#include "common/LargeBlockPool.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>

namespace harley::app {

namespace {

std::size_t roundUp(std::size_t bytes, std::size_t granule) {
  return (bytes + granule - 1) / granule * granule;
}

}  // namespace

LargeBlockPool::LargeBlockPool(std::size_t reserveBytes) {
  const std::size_t size = roundUp(reserveBytes, kGranule);
  if (size == 0) return;
  // One huge page more, to start on a huge page's boundary; the spare ends are unmapped.
  const std::size_t span = size + kHugePage;
  void* start =
      ::mmap(nullptr, span, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (start == MAP_FAILED) return;
  char* const raw = static_cast<char*>(start);
  const auto address = reinterpret_cast<std::uintptr_t>(raw);
  char* const aligned = raw + (roundUp(address, kHugePage) - address);
  if (aligned > raw) ::munmap(raw, static_cast<std::size_t>(aligned - raw));
  if (char* const end = aligned + size; end < raw + span)
    ::munmap(end, static_cast<std::size_t>(raw + span - end));
  ::madvise(aligned, size, MADV_HUGEPAGE);  // a hint: without it (or without THP) pages are small
  base_ = aligned;
  size_ = size;
}

LargeBlockPool::~LargeBlockPool() {
  if (base_ != nullptr) ::munmap(base_, size_);
}

void LargeBlockPool::removeSpan(std::size_t k) {
  for (std::size_t j = k + 1; j < spans_; ++j) free_[j - 1] = free_[j];
  --spans_;
}

void LargeBlockPool::insertSpan(std::size_t k, Span span) {
  for (std::size_t j = spans_; j > k; --j) free_[j] = free_[j - 1];
  free_[k] = span;
  ++spans_;
}

void* LargeBlockPool::takeFront(std::size_t k, std::size_t need) {
  Span& s = free_[k];
  const std::size_t offset = s.offset;
  s.offset += need;
  s.bytes -= need;
  if (s.bytes == 0) removeSpan(k);
  return base_ + offset;
}

void LargeBlockPool::mergeAround(std::size_t k) {
  if (k + 1 < spans_ && free_[k].kept == free_[k + 1].kept &&
      free_[k].offset + free_[k].bytes == free_[k + 1].offset) {
    free_[k].bytes += free_[k + 1].bytes;
    removeSpan(k + 1);
  }
  if (k > 0 && free_[k - 1].kept == free_[k].kept &&
      free_[k - 1].offset + free_[k - 1].bytes == free_[k].offset) {
    free_[k - 1].bytes += free_[k].bytes;
    removeSpan(k);
  }
}

void LargeBlockPool::giveBack(std::size_t bytes) {
  while (bytes > 0) {
    std::size_t largest = spans_;
    for (std::size_t k = 0; k < spans_; ++k)
      if (free_[k].kept && (largest == spans_ || free_[k].bytes > free_[largest].bytes)) largest = k;
    if (largest == spans_) return;
    Span& s = free_[largest];
    ::madvise(base_ + s.offset, s.bytes, MADV_DONTNEED);
    s.kept = false;
    kept_ -= s.bytes;
    bytes -= std::min(bytes, s.bytes);
    mergeAround(largest);
  }
}

void LargeBlockPool::handedOut(std::size_t bytes, std::size_t newBytes) {
  inUse_ += bytes;
  mostInUse_ = std::max(mostInUse_, inUse_);
  kept_ -= bytes - newBytes;  // the block's pages that were kept are in use now
  const std::size_t allowed = mostInUse_ + kSlack;
  if (inUse_ + kept_ > allowed) giveBack(inUse_ + kept_ - allowed);
}

void* LargeBlockPool::allocate(std::size_t bytes, std::size_t& granted) {
  granted = 0;
  if (base_ == nullptr || bytes == 0 || bytes > size_) return nullptr;
  const std::size_t need = roundUp(bytes, kGranule);
  const std::lock_guard lock(mutex_);
  // The smallest freed span that holds the block, one with its pages first.
  for (const bool kept : {true, false}) {
    std::size_t best = spans_;
    for (std::size_t k = 0; k < spans_; ++k)
      if (free_[k].kept == kept && free_[k].bytes >= need &&
          (best == spans_ || free_[k].bytes < free_[best].bytes))
        best = k;
    if (best == spans_) continue;
    void* const block = takeFront(best, need);
    granted = need;
    handedOut(need, kept ? 0 : need);
    return block;
  }
  // The last freed span grows into the fresh space after it when it ends where that begins; else fresh space.
  std::size_t offset = used_, newBytes = need;
  const bool grows = spans_ > 0 && free_[spans_ - 1].offset + free_[spans_ - 1].bytes == used_;
  if (grows) {
    offset = free_[spans_ - 1].offset;
    if (!free_[spans_ - 1].kept)
      newBytes = need;
    else
      newBytes = need - free_[spans_ - 1].bytes;
  }
  if (offset + need > size_) return nullptr;
  if (grows) removeSpan(spans_ - 1);
  used_ = offset + need;
  granted = need;
  handedOut(need, newBytes);
  return base_ + offset;
}

void LargeBlockPool::release(void* block, std::size_t granted) {
  if (block == nullptr || granted == 0) return;
  const auto offset = static_cast<std::size_t>(static_cast<char*>(block) - base_);
  const std::lock_guard lock(mutex_);
  std::size_t k = 0;  // the first span after the block
  while (k < spans_ && free_[k].offset < offset) ++k;
  inUse_ -= granted;
  if (spans_ < kMaxSpans) {
    insertSpan(k, {offset, granted, true});
    kept_ += granted;
    mergeAround(k);
  } else {
    // No room to remember it: its pages go back to the kernel, and its addresses are not used again.
    ::madvise(block, granted, MADV_DONTNEED);
  }
}

std::size_t LargeBlockPool::freeBytes() const {
  const std::lock_guard lock(mutex_);
  std::size_t total = 0;
  for (std::size_t k = 0; k < spans_; ++k) total += free_[k].bytes;
  return total;
}

std::size_t LargeBlockPool::keptBytes() const {
  const std::lock_guard lock(mutex_);
  return kept_;
}

std::size_t LargeBlockPool::usedBytes() const {
  const std::lock_guard lock(mutex_);
  return used_;
}

}  // namespace harley::app
