#include "io/ParallelFileRead.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>

#include "util/Parallel.h"

namespace harley {

namespace {

// Closes the descriptor on every way out.
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

// Reads [begin, end) of the file into data + begin; false on an error or an early end of file.
bool readRange(int fd, char* data, std::size_t begin, std::size_t end) {
  while (begin < end) {
    const ssize_t got = ::pread(fd, data + begin, end - begin, static_cast<off_t>(begin));
    if (got <= 0) return false;
    begin += static_cast<std::size_t>(got);
  }
  return true;
}

}  // namespace

bool readFileInParallel(const std::string& path, std::size_t parts, std::size_t minBytes, FileBytes& out) {
  out = {};
  if (parts < 2) return false;
  // Only a regular file is opened here: opening a FIFO and closing it again would end its writer's
  // connection before the fallback reader opens it (and could hand that reader another file).
  struct stat named {};
  if (::stat(path.c_str(), &named) != 0 || !S_ISREG(named.st_mode)) return false;
  // Non-blocking, so that a FIFO renamed over the path since is not waited for (fstat refuses it below).
  Descriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (file.fd < 0) return false;
  struct stat status {};
  if (::fstat(file.fd, &status) != 0 || !S_ISREG(status.st_mode) || status.st_size <= 0) return false;
  const auto size = static_cast<std::size_t>(status.st_size);
  if (size < minBytes) return false;
  // Not value-initialised: every byte is written by a read before anything looks at it.
  std::unique_ptr<char[]> data(new char[size]);
  std::atomic<bool> ok = true;
  runParts(parts, [&](std::size_t k) {
    if (!readRange(file.fd, data.get(), partBegin(size, parts, k), partBegin(size, parts, k + 1))) ok = false;
  });
  // A file that grew while read has more to give; one that shrank made a read come up short.
  char extra = 0;
  if (!ok || ::pread(file.fd, &extra, 1, static_cast<off_t>(size)) != 0) return false;
  out.data = std::move(data);
  out.size = size;
  return true;
}

}  // namespace harley
