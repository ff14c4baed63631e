#pragma once
/// \file Prefault.h
/// Fresh memory faulted in on several threads at once (issue 20 item 5).
///
/// On the virtual machines harley runs on, the first touch of a page costs far more than what the engine
/// then does with it (about 1.5 ms a megabyte when the host must back it, docs/performance.md), and the
/// thread that touches it first pays. A step that runs on one thread and writes memory no one has touched
/// yet (the merge filling the left half's spare capacity, a vector resized before a parallel fill) leaves
/// the other cores idle while it waits for the kernel; faulting those pages in first, on every thread,
/// shares the wait.

#include <cstddef>
#include <vector>

namespace harley {

/// Makes the pages of [begin, begin + bytes) present, as a first write to each would, on `parts` threads
/// (runParts), and changes no byte: a page already there is left as it is, and a page not there yet is
/// anonymous memory that reads as zeros either way. Does nothing where the kernel cannot (Linux before
/// 5.14: MADV_POPULATE_WRITE), so it only ever saves time.
void prefaultInParallel(const void* begin, std::size_t bytes, std::size_t parts);

/// The same for `v`'s spare capacity, from its end to element `upTo` (at most its capacity): the elements
/// a resize or an insert within the capacity is about to write.
template <class T>
void prefaultSpareCapacity(const std::vector<T>& v, std::size_t upTo, std::size_t parts) {
  if (upTo > v.capacity()) upTo = v.capacity();
  if (upTo <= v.size()) return;
  prefaultInParallel(v.data() + v.size(), (upTo - v.size()) * sizeof(T), parts);
}

}  // namespace harley
