#pragma once
// Big meshes live in a few large arrays whose first touch costs one page fault per 4 KiB page; on the
// virtual machines this runs on, those faults cost more than the triangulation itself. glibc (2.35+) can
// ask the kernel for transparent huge pages for its large blocks, but only through the GLIBC_TUNABLES
// environment variable read at start-up. So a program that wants it sets the variable and starts itself
// again, once; if that is not possible it simply runs on with ordinary pages. (The studio does; harley takes
// its large blocks from a pool of its own instead, LargeBlockPool.h, and starts once.)
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace harley::app {

inline void useHugePagesForLargeBlocks(char** argv) {
  const char* current = std::getenv("GLIBC_TUNABLES");
  if (current && std::strstr(current, "glibc.malloc.hugetlb")) return;  // already set (or by the user)
  std::string tunables = "glibc.malloc.hugetlb=1";
  if (current && *current) tunables = std::string(current) + ":" + tunables;
  if (::setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
  ::execv("/proc/self/exe", argv);
  // execv returned: it failed (no /proc, ...). Run on as we are.
}

}  // namespace harley::app
