#pragma once
/// \file ParallelFormat.h
/// A long run of records formatted on several threads and written in order (issue 20 item 5): a window of
/// records is cut into one range per thread, each range formatted into a string of its own, and the strings
/// written to the file's writer one after the other, so the bytes are those of the loop in order; a
/// window's strings are written while the next window is formatted. Windows keep the memory held to a few
/// megabytes whatever the file's size.

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "io/AtomicFile.h"
#include "util/Parallel.h"

namespace harley {

/// Calls emit(writer, i) for i in [0, count), the output going to `out` in order of i. With one thread, or
/// fewer records than make a window worth cutting, the records go to `out` directly.
template <class Emit>
void emitRecordsInParallel(TextWriter& out, std::size_t count, const Emit& emit) {
  constexpr std::size_t kRecordsPerPart = 1u << 16;
  const std::size_t parts = threadCount();
  if (parts < 2 || count < 2 * kRecordsPerPart) {
    for (std::size_t i = 0; i < count; ++i) emit(out, i);
    return;
  }
  // Two sets of texts: while the threads format one window, the calling thread writes the window before
  // (its part 0 of the run), so the copy into the file overlaps the formatting instead of following it.
  std::vector<std::string> texts(parts), previous(parts);
  for (std::size_t start = 0; start < count; start += parts * kRecordsPerPart) {
    const std::size_t window = std::min(count - start, parts * kRecordsPerPart);
    runParts(parts + 1, [&](std::size_t part) {
      if (part == 0) {
        for (const std::string& text : previous) out.write(text);
        return;
      }
      const std::size_t k = part - 1;
      StringWriter text(kRecordsPerPart * 48);
      for (std::size_t i = partBegin(window, parts, k), end = partBegin(window, parts, k + 1); i < end; ++i)
        emit(text, start + i);
      texts[k] = text.take();
    });
    std::swap(texts, previous);
  }
  for (const std::string& text : previous) out.write(text);
}

}  // namespace harley
