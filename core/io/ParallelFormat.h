#pragma once
/// \file ParallelFormat.h
/// A long run of records formatted on several threads and written in order (issue 20 item 5): a window of
/// records is cut into one range per thread, each range formatted into a string of its own, and the strings
/// written to the file's writer one after the other, so the bytes are those of the loop in order. Windows
/// keep the memory held to a few megabytes whatever the file's size.

#include <algorithm>
#include <cstddef>
#include <string>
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
  std::vector<std::string> texts(parts);
  for (std::size_t start = 0; start < count; start += parts * kRecordsPerPart) {
    const std::size_t window = std::min(count - start, parts * kRecordsPerPart);
    runParts(parts, [&](std::size_t k) {
      StringWriter text(kRecordsPerPart * 48);
      for (std::size_t i = partBegin(window, parts, k), end = partBegin(window, parts, k + 1); i < end; ++i)
        emit(text, start + i);
      texts[k] = text.take();
    });
    for (const std::string& text : texts) out.write(text);
  }
}

}  // namespace harley
