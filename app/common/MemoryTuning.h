#pragma once
// Big meshes live in a few large arrays whose first touch costs one page fault per 4 KiB page; on the
// virtual machines this runs on, those faults cost more than the triangulation itself. glibc (2.35+) can
// ask the kernel for transparent huge pages for its large blocks, but only through the GLIBC_TUNABLES
// environment variable read at start-up. So a program that wants it sets the variable and starts itself
// again, once; if that is not possible it simply runs on with ordinary pages. A variable that already names
// glibc.malloc.hugetlb (set by the user, or by the first start) is left as it is.
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace harley::app {

inline void restartWithMallocTunables(char** argv, const char* tunables) {
  const char* current = std::getenv("GLIBC_TUNABLES");
  if (current && std::strstr(current, "glibc.malloc.hugetlb")) return;  // already set (or by the user)
  std::string value = tunables;
  if (current && *current) value = std::string(current) + ":" + value;
  if (::setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  ::execv("/proc/self/exe", argv);
  // execv returned: it failed (no /proc, ...). Run on as we are.
}

// Huge pages for large blocks, freed memory given back as glibc does by default (the studio: a long-lived
// process whose meshes come and go, with many threads of its own and of Qt and VTK).
inline void useHugePagesForLargeBlocks(char** argv) { restartWithMallocTunables(argv, "glibc.malloc.hugetlb=1"); }

// Huge pages, and freed memory kept for the next allocation rather than handed back to the kernel, whose
// fresh pages must be faulted and cleared again (the command-line program: one run, one pipeline whose
// steps free arrays that the next ones allocate again). One arena for every thread, so that an array
// freed by one thread serves the next allocation of another; blocks up to 32 MiB (glibc's largest
// threshold) come from it rather than from mmap; the top of the heap is never trimmed. On 10^6 points
// (`harley -i`, two threads) this took the run from 0.65 to 0.57 s and its peak from 220 to 209 MB; on
// 10^7 from 7.5 to 6.1 s, the peak from 1701 to 1771 MB (docs/performance.md, issue 20 item 5).
inline void useHugePagesAndKeepFreedMemory(char** argv) {
  restartWithMallocTunables(argv,
                            "glibc.malloc.hugetlb=1:glibc.malloc.arena_max=1:glibc.malloc.mmap_threshold=33554432:"
                            "glibc.malloc.trim_threshold=4294967295");
}

}  // namespace harley::app
