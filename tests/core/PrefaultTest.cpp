// util/Prefault.h: fresh pages faulted in on several threads, no byte changed.
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <vector>

#include "util/Prefault.h"

namespace harley {
namespace {

TEST(Prefault, ChangesNoByteOfWhatIsThereAndNoneAfterIt) {
  std::vector<std::uint8_t> v(3u << 20);
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = static_cast<std::uint8_t>(k * 131 + 7);
  v.reserve(9u << 20);
  const std::uint8_t* const data = v.data();
  // A range that starts and ends inside pages of live bytes, and the spare capacity after them.
  prefaultInParallel(v.data() + 12345, v.size() - 23456, 2);
  prefaultSpareCapacity(v, v.capacity(), 2);
  prefaultSpareCapacity(v, 10, 2);  // below the size: nothing to do
  ASSERT_EQ(v.data(), data);
  for (std::size_t k = 0; k < v.size(); ++k) ASSERT_EQ(v[k], static_cast<std::uint8_t>(k * 131 + 7)) << k;
  v.resize(v.capacity());
  for (std::size_t k = 3u << 20; k < v.size(); ++k) ASSERT_EQ(v[k], 0) << k;
}

TEST(Prefault, MakesFreshAnonymousPagesPresent) {
  const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  const std::size_t bytes = 256 * page;
  void* const region = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(region, MAP_FAILED);
  const auto resident = [&] {
    std::vector<unsigned char> in(bytes / page);
    EXPECT_EQ(::mincore(region, bytes, in.data()), 0);
    std::size_t count = 0;
    for (unsigned char c : in) count += c & 1u;
    return count;
  };
  ASSERT_EQ(resident(), 0u);
  // From the second page to part-way into the last: every page the range touches, and no other.
  prefaultInParallel(static_cast<char*>(region) + page, bytes - page - page / 2, 2);
  const std::size_t present = resident();
  if (present == 0) {
    // The one case it does nothing: a kernel without MADV_POPULATE_WRITE (before Linux 5.14).
    const int supported = ::madvise(region, page, MADV_POPULATE_WRITE);
    ASSERT_NE(supported, 0) << "the kernel populates, but prefaultInParallel did not";
    ::munmap(region, bytes);
    GTEST_SKIP() << "this kernel has no MADV_POPULATE_WRITE";
  }
  EXPECT_EQ(present, bytes / page - 1);
  for (std::size_t k = 0; k < bytes; ++k) ASSERT_EQ(static_cast<const char*>(region)[k], 0) << k;
  ::munmap(region, bytes);
}

}  // namespace
}  // namespace harley
