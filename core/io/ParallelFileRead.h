#pragma once
/// \file ParallelFileRead.h
/// A large regular file read into memory by several threads at once (issue 20 item 5): each reads its
/// share with pread into one buffer that is never zeroed first, so the buffer's first-touch page faults
/// and the copy out of the page cache are shared between the threads. Anything unusual (not a regular
/// file, an error, a file that changes size while read) makes it give up, and the caller reads the file
/// in order, which says what went wrong.

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace harley {

/// A file's bytes in a buffer of their own.
struct FileBytes {
  std::unique_ptr<char[]> data;
  std::size_t size = 0;
  std::string_view text() const { return {data.get(), size}; }
};

/// Reads `path` on `parts` threads when it is a regular file of at least `minBytes` bytes and parts > 1;
/// false (and `out` empty) otherwise, or when any read fails or the file's size changes.
bool readFileInParallel(const std::string& path, std::size_t parts, std::size_t minBytes, FileBytes& out);

}  // namespace harley
