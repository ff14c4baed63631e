#include "util/Prefault.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>

#include "util/Parallel.h"

namespace harley {

namespace {

// Below this much memory one thread faults it in as fast as several start.
constexpr std::size_t kParallelBytes = std::size_t{1} << 20;

std::uintptr_t pageSize() {
  static const std::uintptr_t size = [] {
    const long s = ::sysconf(_SC_PAGESIZE);
    return s > 0 ? static_cast<std::uintptr_t>(s) : std::uintptr_t{4096};
  }();
  return size;
}

}  // namespace

void prefaultInParallel(const void* begin, std::size_t bytes, std::size_t parts) {
#ifdef MADV_POPULATE_WRITE
  if (bytes == 0) return;
  // Whole pages round the range: the bytes that share its first and last pages belong to other objects,
  // which the call leaves as they are (it writes nothing).
  const std::uintptr_t page = pageSize();
  const std::uintptr_t first = reinterpret_cast<std::uintptr_t>(begin) / page * page;
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(begin) + bytes + page - 1) / page * page;
  const std::size_t pages = (end - first) / page;
  if (bytes < kParallelBytes || parts < 2) parts = 1;
  runParts(parts, [&](std::size_t k) {
    const std::uintptr_t from = first + partBegin(pages, parts, k) * page;
    const std::uintptr_t to = first + partBegin(pages, parts, k + 1) * page;
    // A failure (an older kernel, memory that is not anonymous) only means the pages come when written.
    if (to > from) (void)::madvise(reinterpret_cast<void*>(from), to - from, MADV_POPULATE_WRITE);
  });
#else
  (void)begin;
  (void)bytes;
  (void)parts;
#endif
}

}  // namespace harley
