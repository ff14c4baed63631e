#include "io/AtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <random>
#include <stdexcept>

#include "util/Errors.h"

namespace harley {

namespace {

constexpr int kTemporaryNameAttempts = 100;

std::string randomSuffix(std::mt19937_64& random) {
  static constexpr char kAlphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::string suffix(6, 'x');
  for (char& c : suffix) c = kAlphabet[random() % (sizeof kAlphabet - 1)];
  return suffix;
}

// Like mkstemp on `path + ".tmpXXXXXX"`, but created with mode 0666 so that the umask, not mkstemp's fixed
// 0600, decides the permissions the renamed output ends up with.
int createTemporary(const std::string& path, std::string& tempPath) {
  std::random_device seed;
  std::mt19937_64 random((static_cast<std::uint64_t>(seed()) << 32) ^ seed() ^
                         static_cast<std::uint64_t>(::getpid()));
  for (int attempt = 0; attempt < kTemporaryNameAttempts; ++attempt) {
    tempPath = path + ".tmp" + randomSuffix(random);
    const int fd = ::open(tempPath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  return -1;
}

}  // namespace

void appendReal(std::string& out, double value) {
  char digits[kNumberRoom];
  out.append(digits, formatReal17(digits, value));
}

void appendInt(std::string& out, long long value) {
  char digits[kNumberRoom];
  out.append(digits, formatInt(digits, value));
}

TextWriter::TextWriter() : block_(new char[kBlockSize]) {}

void TextWriter::flushBuffer() {
  if (used_ == 0) return;
  // Reset first: a flushBlock that throws must not see the same block again from a later flush.
  const std::size_t used = used_;
  used_ = 0;
  flushBlock(std::string_view(block_.get(), used));
}

void TextWriter::writeLarge(std::string_view text) {
  flushBuffer();
  flushBlock(text);
}

std::string StringWriter::take() {
  flushBuffer();
  return std::move(text_);
}

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
  const int fd = createTemporary(path_, tempPath_);
  if (fd < 0) {
    const std::string reason = std::strerror(errno);
    tempPath_.clear();
    throw OutputError("cannot write " + path_ + ": " + reason);
  }
  file_ = ::fdopen(fd, "wb");
  if (file_ == nullptr) {
    const std::string reason = std::strerror(errno);
    ::close(fd);
    std::remove(tempPath_.c_str());
    tempPath_.clear();
    throw OutputError("cannot write " + path_ + ": " + reason);
  }
  // The data arrive in large blocks; a second buffer in stdio would only copy them again.
  std::setvbuf(file_, nullptr, _IONBF, 0);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (!committed_) discard();
}

void AtomicFileWriter::discard() noexcept {
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
  if (!tempPath_.empty()) std::remove(tempPath_.c_str());
  tempPath_.clear();
}

void AtomicFileWriter::abandon(const std::string& reason) {
  discard();
  throw OutputError("cannot write " + path_ + ": " + reason);
}

void AtomicFileWriter::flushBlock(std::string_view block) {
  if (file_ == nullptr) {
    throw std::logic_error("AtomicFileWriter: writing to " + path_ + " after commit() or a failure");
  }
  errno = 0;
  if (std::fwrite(block.data(), 1, block.size(), file_) != block.size()) {
    abandon(errno != 0 ? std::strerror(errno) : "short write");
  }
}

void AtomicFileWriter::commit() {
  if (committed_) return;
  flushBuffer();
  if (file_ == nullptr) {
    throw std::logic_error("AtomicFileWriter: commit() of " + path_ + " after a failure");
  }
  errno = 0;
  if (std::fflush(file_) != 0 || std::ferror(file_))
    abandon(errno != 0 ? std::strerror(errno) : "write error");
  std::FILE* file = file_;
  file_ = nullptr;
  // fclose reports the errors of delayed writes (NFS, quotas), so its result matters as much as fwrite's.
  if (std::fclose(file) != 0) abandon(std::strerror(errno));
  if (std::rename(tempPath_.c_str(), path_.c_str()) != 0) abandon(std::strerror(errno));
  tempPath_.clear();
  committed_ = true;
}

AtomicPath::AtomicPath(std::string path) : path_(std::move(path)) {
  const int fd = createTemporary(path_, tempPath_);
  if (fd < 0) {
    const std::string reason = std::strerror(errno);
    tempPath_.clear();
    throw OutputError("cannot write " + path_ + ": " + reason);
  }
  ::close(fd);
}

AtomicPath::~AtomicPath() {
  if (!tempPath_.empty()) std::remove(tempPath_.c_str());
}

void AtomicPath::writeText(std::string_view text) {
  if (tempPath_.empty()) throw std::logic_error("AtomicPath: writing to " + path_ + " after commit()");
  std::FILE* file = std::fopen(tempPath_.c_str(), "wb");
  if (file == nullptr) throw OutputError("cannot write " + path_ + ": " + std::strerror(errno));
  errno = 0;
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  const int writeErrno = errno;
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed)
    throw OutputError("cannot write " + path_ + ": " +
                      (writeErrno != 0 ? std::strerror(writeErrno) : std::strerror(errno)));
}

void AtomicPath::commit() {
  if (tempPath_.empty()) return;
  if (std::rename(tempPath_.c_str(), path_.c_str()) != 0)
    throw OutputError("cannot write " + path_ + ": " + std::strerror(errno));
  tempPath_.clear();
}

}  // namespace harley
