#pragma once
/// \file AtomicFile.h
/// Writing an output file so that the target path holds either its old content or the complete new one:
/// the data go to a temporary file in the same directory, which is renamed over the target on commit().

#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

#include "io/NumberFormat.h"

namespace harley {

/// Appends `value` with 17 significant digits, exactly as `%.17g` prints it ("0.10000000000000001", "1",
/// "1e+300", "-0"): enough for strtod to give back the identical double.
void appendReal(std::string& out, double value);
void appendInt(std::string& out, long long value);

/// Formats text straight into a 1 MiB block and hands each full block to flushBlock(): millions of numbers
/// are written without a function call or a capacity check per character.
class TextWriter {
 public:
  TextWriter();
  virtual ~TextWriter() = default;
  TextWriter(const TextWriter&) = delete;
  TextWriter& operator=(const TextWriter&) = delete;

  void write(std::string_view text) {
    if (text.size() > kRecordRoom) return writeLarge(text);
    makeRoom(text.size());
    std::memcpy(block_.get() + used_, text.data(), text.size());
    used_ += text.size();
  }
  void write(char c) {
    makeRoom(1);
    block_[used_++] = c;
  }
  /// Appends a real with 17 significant digits, exactly as `%.17g` prints it (io/NumberFormat.h), no
  /// separator.
  void writeReal(double value) {
    makeRoom(kRecordRoom);
    char* const first = block_.get() + used_;
    used_ += formatReal17(first, value) - first;
  }
  /// Appends an integer as std::to_chars prints it (io/NumberFormat.h), no separator.
  void writeInt(long long value) {
    makeRoom(kRecordRoom);
    char* const first = block_.get() + used_;
    used_ += formatInt(first, value) - first;
  }

 protected:
  /// Receives the formatted text in order, block by block.
  virtual void flushBlock(std::string_view block) = 0;
  /// Hands the current block on, however full.
  void flushBuffer();

 private:
  static constexpr std::size_t kBlockSize = 1 << 20;
  /// Room enough for any one number ("-2.2250738585072014e-308" is 24 characters, and the formatters
  /// want kNumberRoom) or short text.
  static constexpr std::size_t kRecordRoom = 64;
  static_assert(kRecordRoom >= kNumberRoom);
  void makeRoom(std::size_t bytes) {
    if (kBlockSize - used_ < bytes) flushBuffer();
  }
  void writeLarge(std::string_view text);

  std::unique_ptr<char[]> block_;
  std::size_t used_ = 0;
};

/// A TextWriter collecting everything in a string.
class StringWriter : public TextWriter {
 public:
  /// `expectedSize` is reserved up front (a guess is fine: it only saves reallocations).
  explicit StringWriter(std::size_t expectedSize = 0) { text_.reserve(expectedSize); }
  /// The text written so far; the writer is left empty.
  std::string take();

 protected:
  void flushBlock(std::string_view block) override { text_.append(block); }

 private:
  std::string text_;
};

class AtomicFileWriter : public TextWriter {
 public:
  /// Creates the temporary file. Throws OutputError if the directory is not writable.
  explicit AtomicFileWriter(std::string path);
  /// Without commit(), the temporary file is removed and the target left untouched.
  ~AtomicFileWriter() override;
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  /// Flushes, closes and renames over the target. Throws OutputError on any I/O failure (disk full, ...).
  void commit();

  const std::string& path() const { return path_; }
  /// The temporary file the data go to until commit() (for tests).
  const std::string& temporaryPath() const { return tempPath_; }

 protected:
  void flushBlock(std::string_view block) override;

 private:
  /// Closes and removes the temporary file, then throws OutputError naming the target and `reason`.
  [[noreturn]] void abandon(const std::string& reason);
  void discard() noexcept;

  std::string path_;
  std::string tempPath_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

/// A temporary file beside `path` for writers that take a file name (a library's, or several files that
/// must appear together): whatever is written to temporaryPath() replaces `path` on commit(), by rename.
/// Without commit() the temporary file is removed and the target left untouched.
class AtomicPath {
 public:
  /// Creates the (empty) temporary file. Throws OutputError if the directory is not writable.
  explicit AtomicPath(std::string path);
  ~AtomicPath();
  AtomicPath(const AtomicPath&) = delete;
  AtomicPath& operator=(const AtomicPath&) = delete;

  const std::string& path() const { return path_; }
  const std::string& temporaryPath() const { return tempPath_; }
  /// Writes `text` to the temporary file, replacing what it held. Throws OutputError naming the target.
  void writeText(std::string_view text);
  /// Renames the temporary file over the target. Throws OutputError.
  void commit();

 private:
  std::string path_;
  std::string tempPath_;
};

}  // namespace harley
