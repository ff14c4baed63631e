// harley's global operator new and delete: blocks of 1 MiB and more come from a LargeBlockPool, which keeps
// them for reuse when they are freed (app/common/LargeBlockPool.h says why); smaller ones from malloc, as
// the library's operators do. Only the plain forms are replaced: the aligned ones (align_val_t) stay the
// library's, a pair of their own (aligned_alloc and free). Under AddressSanitizer this file is empty, so
// that the sanitizer's own operators track every block.
#if !defined(__SANITIZE_ADDRESS__)

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <new>

#include "common/LargeBlockPool.h"

namespace {

constexpr std::size_t kLargeBlock = std::size_t{1} << 20;
// The block's granted size is kept in front of it; 64 bytes keep the memory handed out 64-byte aligned.
constexpr std::size_t kHeader = 64;

// The machine's memory of address space (none of it memory until touched), at most 1 TiB. No more: the
// pool's range is reserved without the kernel's accounting (MAP_NORESERVE), so a block larger than the
// machine could hold must go to malloc, whose mapping the kernel refuses outright (std::bad_alloc, and
// harley's "out of memory") rather than grant it and kill the process when it is touched.
std::size_t reserveBytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || pageSize <= 0) return 0;
  return std::min<std::size_t>(static_cast<std::size_t>(pages) * static_cast<std::size_t>(pageSize),
                               std::size_t{1} << 40);
}

// Made on first use (operator new may be called before main, from any library's start-up) and never
// destroyed: a block freed by another library's clean-up at exit still finds it.
harley::app::LargeBlockPool& pool() {
  alignas(harley::app::LargeBlockPool) static unsigned char storage[sizeof(harley::app::LargeBlockPool)];
  static harley::app::LargeBlockPool* const made = new (storage) harley::app::LargeBlockPool(reserveBytes());
  return *made;
}

void* allocate(std::size_t bytes) {
  if (bytes >= kLargeBlock && bytes <= SIZE_MAX - kHeader) {
    std::size_t granted = 0;
    if (void* block = pool().allocate(bytes + kHeader, granted)) {
      *static_cast<std::size_t*>(block) = granted;
      return static_cast<char*>(block) + kHeader;
    }
  }
  for (;;) {
    if (void* p = std::malloc(bytes == 0 ? 1 : bytes)) return p;
    const std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

void release(void* p) noexcept {
  if (p == nullptr) return;
  if (pool().owns(p)) {
    char* const block = static_cast<char*>(p) - kHeader;
    pool().release(block, *reinterpret_cast<std::size_t*>(block));
    return;
  }
  std::free(p);
}

}  // namespace

void* operator new(std::size_t bytes) { return allocate(bytes); }
void* operator new[](std::size_t bytes) { return allocate(bytes); }
void* operator new(std::size_t bytes, const std::nothrow_t&) noexcept {
  try {
    return allocate(bytes);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t bytes, const std::nothrow_t&) noexcept {
  try {
    return allocate(bytes);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }

#endif  // !__SANITIZE_ADDRESS__
