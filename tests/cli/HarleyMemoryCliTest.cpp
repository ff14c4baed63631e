// harley's memory (app/harley/LargeBlockNew.cpp, app/common/LargeBlockPool.h): a request larger than the
// machine can hold is refused with "harley: out of memory" and exit 1, leaving no output, rather than
// granted from the pool's range and the process killed when it touches it. (Runs whose large blocks are
// freed and reused are HarleyThreadsCliTest's and every other CLI test's.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "support/RunProgram.h"
#include "support/TestData.h"

namespace harley {
namespace {

TEST(HarleyMemoryCli, ARequestBeyondTheMachineIsOutOfMemoryNotAKill) {
#if defined(__SANITIZE_ADDRESS__)
  // The sanitizer build has no pool (LargeBlockNew.cpp is empty there), and AddressSanitizer's own
  // operator new ends the process on a refused allocation instead of throwing std::bad_alloc.
  GTEST_SKIP() << "harley's large-block pool is not built under AddressSanitizer";
#endif
  const std::string dir = test::scratchDirectory("cli_memory_too_much");
  // The refinement reserves its arrays for --max-cells up front: its triangle slots, 24 bytes a cell, in
  // one block of 1.25 times the machine's memory (more than it could hold: malloc, which the pool must
  // send it to, refuses it), all its arrays together under twice the machine's memory (a pool whose range
  // were that large would grant them all, and the refinement would run until the kernel killed it: the
  // timeout's exit 124).
  const double memory = double(::sysconf(_SC_PHYS_PAGES)) * double(::sysconf(_SC_PAGESIZE));
  ASSERT_GT(memory, 0.0);
  const double cells = std::min(std::floor(1.25 * memory / 24.0), 4e9);
  const auto run = test::runProgram(
      dir, "timeout",
      "120 " + std::string(HARLEY_EXE) + " " + test::case3InputFlag() + " --max-ar 0 --max-cells " +
          std::to_string(static_cast<long long>(cells)) + " --smooth 0 -o huge.grid");
  EXPECT_EQ(run.exitCode, 1) << run.out;
  EXPECT_NE(run.out.find("harley: out of memory"), std::string::npos) << run.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/huge.grid"));
}

}  // namespace
}  // namespace harley
