#pragma once
/// \file ParallelFormat.h
/// A long run of records formatted on several threads and written in order (issue 20 item 5). The records
/// are cut into windows (of kRecordsPerWindow records, or as the caller cuts them: a mesh's triangle slots
/// in blocks); thread k formats windows k, k + P, k + 2P, ... (P threads),
/// each into a string of its own, and writes it to the file's writer when its turn comes (every window
/// before it written), then goes on to its next. So the bytes are those of the loop in order, one thread's
/// writing (the kernel's copy into the page cache) overlaps the others' formatting, and the memory held is
/// a window per thread whatever the file's size.

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <string>

#include "io/AtomicFile.h"
#include "util/Parallel.h"

namespace harley {

/// Calls emitWindow(writer, w) for w in [0, windows), the output going to `out` in order of w: thread k
/// formats windows k, k + P, ... each into a string of its own (about `bytesPerWindow`), and writes it when
/// every window before it is written. With one thread, or fewer than two windows, the windows go to `out`
/// directly. An error of `out` (an OutputError: disk full) is rethrown once every thread has stopped;
/// nothing is written after it.
template <class EmitWindow>
void emitWindowsInParallel(TextWriter& out, std::size_t windows, std::size_t bytesPerWindow,
                           const EmitWindow& emitWindow) {
  const std::size_t parts = std::min<std::size_t>(threadCount(), windows);
  if (parts < 2) {
    for (std::size_t w = 0; w < windows; ++w) emitWindow(out, w);
    return;
  }
  std::mutex mutex;
  std::condition_variable turnChanged;
  std::size_t turn = 0;  // the window to be written next
  std::exception_ptr error;
  runParts(parts, [&](std::size_t k) {
    for (std::size_t w = k; w < windows; w += parts) {
      StringWriter text(bytesPerWindow);
      emitWindow(text, w);
      const std::string formatted = text.take();
      std::unique_lock lock(mutex);
      turnChanged.wait(lock, [&] { return turn == w; });
      if (!error) {
        try {
          out.write(formatted);
        } catch (...) {
          error = std::current_exception();
        }
      }
      ++turn;
      turnChanged.notify_all();
    }
  });
  if (error) std::rethrow_exception(error);
}

/// Calls emit(writer, i) for i in [0, count), the output going to `out` in order of i, in windows of
/// kRecordsPerWindow records (emitWindowsInParallel).
template <class Emit>
void emitRecordsInParallel(TextWriter& out, std::size_t count, const Emit& emit) {
  constexpr std::size_t kRecordsPerWindow = 1u << 16;
  const std::size_t windows = (count + kRecordsPerWindow - 1) / kRecordsPerWindow;
  emitWindowsInParallel(out, windows, kRecordsPerWindow * 48, [&](TextWriter& text, std::size_t w) {
    for (std::size_t i = w * kRecordsPerWindow, end = std::min(count, i + kRecordsPerWindow); i < end; ++i)
      emit(text, i);
  });
}

}  // namespace harley
