#pragma once
/// \file AtomicFile.h
/// Writing an output file so that the target path holds either its old content or the complete new one:
/// the data go to a temporary file in the same directory, which is renamed over the target on commit().

#include <cstdio>
#include <string>
#include <string_view>

namespace harley {

class AtomicFileWriter {
 public:
  /// Creates the temporary file. Throws OutputError if the directory is not writable.
  explicit AtomicFileWriter(std::string path);
  /// Without commit(), the temporary file is removed and the target left untouched.
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void write(std::string_view text);
  /// Appends a real with 17 significant digits (shortest form that `%.17g` gives), no separator.
  void writeReal(double value);
  void writeInt(long long value);
  /// Flushes, closes and renames over the target. Throws OutputError on any I/O failure (disk full, ...).
  void commit();

 private:
  void flushBuffer();
  std::string path_;
  std::string tempPath_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
  bool failed_ = false;
  bool committed_ = false;
};

}  // namespace harley
