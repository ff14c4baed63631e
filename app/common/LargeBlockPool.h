#pragma once
/// \file LargeBlockPool.h
/// Large blocks (a mesh's arrays, a file's text) kept for reuse within one process (issue 20 item 5).
///
/// On the virtual machines harley runs on, the first touch of fresh memory costs more than anything the
/// engine does with it: every page the kernel hands over is cleared, at about 1 ms a megabyte, and a run on
/// 10^6 points touches some 200 MB. glibc gives blocks above 32 MiB back to the kernel when they are freed
/// and maps fresh pages for the next, so a pipeline whose steps free arrays that the next steps allocate
/// again pays for its memory several times. This pool keeps freed blocks, their pages already touched, and
/// serves the next large allocation from them.
///
/// The pool reserves one range of address space up front (no memory: pages come when touched, as huge pages
/// where the kernel can, MADV_HUGEPAGE) and carves blocks from it in whole pages, side by side, so that
/// neighbours share huge pages rather than each rounding up to its own: a freed block whose
/// pages are still there first (the smallest that fits, its front part), then a freed block without pages,
/// then the last freed block grown into the fresh space after it, then fresh space. Freed blocks are merged
/// with free neighbours in the same state. The memory held (blocks in use and freed blocks with their
/// pages) never exceeds the most in use at once by more than 32 MiB: beyond that, freed blocks' pages go
/// back to the kernel (MADV_DONTNEED), largest first.
/// Whether a pointer is the pool's is decided by its address alone (owns()), so the pool can stand under a
/// global operator new. When the range is used up, or could not be reserved, allocate() says so and the
/// caller takes memory elsewhere.

#include <array>
#include <cstddef>
#include <mutex>

namespace harley::app {

class LargeBlockPool {
 public:
  static constexpr std::size_t kGranule = 4096;                   // one page: blocks are whole pages
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;  // where the range starts

  /// Reserves `reserveBytes` (rounded up to the granule) of address space; on failure the pool is empty
  /// and every allocate() returns nullptr.
  explicit LargeBlockPool(std::size_t reserveBytes);
  ~LargeBlockPool();
  LargeBlockPool(const LargeBlockPool&) = delete;
  LargeBlockPool& operator=(const LargeBlockPool&) = delete;

  /// A granule-aligned block of at least `bytes`; `granted` is its size (a multiple of the granule), to
  /// be given back to release(). nullptr when the pool cannot serve it.
  void* allocate(std::size_t bytes, std::size_t& granted);
  /// Takes back a block from allocate() with the size it granted; its pages stay for the next block.
  void release(void* block, std::size_t granted);
  /// Whether `p` lies in the pool's range (a block of the pool's, or a place in one).
  bool owns(const void* p) const {
    const char* c = static_cast<const char*>(p);
    return base_ != nullptr && c >= base_ && c < base_ + size_;
  }

  /// Bytes in freed blocks, and those of them whose pages are kept for reuse.
  std::size_t freeBytes() const;
  std::size_t keptBytes() const;
  /// Bytes of the range handed out so far (blocks in use and freed ones): the fresh memory taken.
  std::size_t usedBytes() const;
  bool reserved() const { return base_ != nullptr; }

 private:
  struct Span {
    std::size_t offset = 0, bytes = 0;
    bool kept = false;  // its pages are there (touched, not given back)
  };
  // Freed spans, sorted by offset, never touching each other (merged). A fixed array: the pool may not
  // allocate (it stands under operator new).
  static constexpr std::size_t kMaxSpans = 512;

  /// How much more than the most in use at once the pool may hold.
  static constexpr std::size_t kSlack = std::size_t{32} << 20;

  /// Books a block of `bytes` handed out, `newBytes` of them without pages yet, and gives back what the
  /// slack does not allow.
  void handedOut(std::size_t bytes, std::size_t newBytes);
  void removeSpan(std::size_t k);
  void insertSpan(std::size_t k, Span span);
  /// Takes `need` bytes from the front of span k.
  void* takeFront(std::size_t k, std::size_t need);
  /// Gives back the pages of kept spans, largest first, until `bytes` have gone (or none is left).
  void giveBack(std::size_t bytes);
  /// Merges span k with its neighbours where they touch it and are in its state.
  void mergeAround(std::size_t k);

  char* base_ = nullptr;
  std::size_t size_ = 0;
  std::size_t used_ = 0;  // [0, used_) has been handed out; the rest is fresh
  mutable std::mutex mutex_;
  std::array<Span, kMaxSpans> free_{};
  std::size_t spans_ = 0;
  std::size_t inUse_ = 0, mostInUse_ = 0, kept_ = 0;
};

}  // namespace harley::app
