// A large file read on several threads (issue 20 item 5): the same bytes as the reading in order for every
// share, and a refusal, so that the reading in order speaks, for what it cannot take.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/inotify.h>
#include <sys/stat.h>
#include <unistd.h>

#include <random>
#include <string>

#include "io/Lexer.h"
#include "io/ParallelFileRead.h"
#include "support/TestData.h"
#include "util/Parallel.h"

namespace harley {
namespace {

std::string randomBytes(std::size_t size, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::string bytes(size, '\0');
  for (char& c : bytes) c = static_cast<char>(rng() & 0xFF);
  return bytes;
}

TEST(ParallelFileRead, GivesTheFilesBytesForEveryShare) {
  const std::string dir = test::scratchDirectory("ParallelFileRead");
  for (const std::size_t size :
       {std::size_t{1}, std::size_t{2}, std::size_t{7}, std::size_t{4096}, std::size_t{1000003}}) {
    const std::string path = dir + "/bytes-" + std::to_string(size);
    const std::string bytes = randomBytes(size, size);
    test::writeFile(path, bytes);
    for (std::size_t parts = 2; parts <= 5; ++parts) {
      FileBytes read;
      ASSERT_TRUE(readFileInParallel(path, parts, 1, read)) << size << " bytes, " << parts << " parts";
      ASSERT_EQ(read.size, size);
      ASSERT_TRUE(read.text() == bytes) << size << " bytes, " << parts << " parts";
      ASSERT_EQ(read.text(), readTextFile(path));
    }
  }
}

TEST(ParallelFileRead, RefusesWhatTheReadingInOrderMustTakeOrExplain) {
  const std::string dir = test::scratchDirectory("ParallelFileReadRefusals");
  const std::string small = dir + "/small", empty = dir + "/empty";
  test::writeFile(small, "0\n3\n0 0\n1 0\n0 1\n");
  test::writeFile(empty, "");
  FileBytes read;
  EXPECT_FALSE(readFileInParallel(small, 2, 1000, read));  // below the size worth threads
  EXPECT_FALSE(readFileInParallel(small, 1, 1, read));     // one thread
  EXPECT_FALSE(readFileInParallel(empty, 2, 0, read));
  EXPECT_FALSE(readFileInParallel(dir, 2, 0, read));  // a directory
  EXPECT_FALSE(readFileInParallel(dir + "/missing", 2, 0, read));
  EXPECT_EQ(read.data, nullptr);
  EXPECT_EQ(read.size, 0u);
  EXPECT_TRUE(readFileInParallel(small, 2, 1, read));
  EXPECT_EQ(read.text(), "0\n3\n0 0\n1 0\n0 1\n");
}

// A FIFO is refused without being opened: opening and closing it would end its writer's connection before
// the reader in order opens it (the studio's open-solution from a pipe got the file renamed over the FIFO,
// or its writer a SIGPIPE). The test holds the FIFO open for reading and writing, so an open by the reader
// would not block, and watches the path for opens.
TEST(ParallelFileRead, RefusesAFifoWithoutOpeningIt) {
  const std::string dir = test::scratchDirectory("ParallelFileReadFifo");
  const std::string fifo = dir + "/pipe";
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int held = ::open(fifo.c_str(), O_RDWR | O_NONBLOCK);
  ASSERT_GE(held, 0);
  const int watch = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  ASSERT_GE(watch, 0);
  ASSERT_GE(::inotify_add_watch(watch, fifo.c_str(), IN_OPEN), 0);
  FileBytes read;
  EXPECT_FALSE(readFileInParallel(fifo, 2, 0, read));
  alignas(inotify_event) char events[4096];
  const ssize_t got = ::read(watch, events, sizeof events);
  EXPECT_LT(got, 0) << "the FIFO was opened";
  ::close(watch);
  ::close(held);
  ::unlink(fifo.c_str());
}

// Through InputText, which every reader of a large file uses: a file above its 8 MB threshold read with
// one and with two threads gives the same text, and a missing file the same message.
TEST(ParallelFileRead, InputTextReadsALargeFileAlikeWithOneAndTwoThreads) {
  const std::string dir = test::scratchDirectory("ParallelFileReadInputText");
  const std::string path = dir + "/large";
  const std::string bytes = randomBytes((std::size_t{8} << 20) + 12345, 5);
  test::writeFile(path, bytes);
  std::string texts[2], messages[2];
  for (unsigned threads : {1u, 2u}) {
    setThreadCount(threads);
    texts[threads - 1] = std::string(InputText(path).text());
    try {
      InputText missing(dir + "/missing");
      ADD_FAILURE() << "no error for a missing file";
    } catch (const std::exception& e) {
      messages[threads - 1] = e.what();
    }
  }
  setThreadCount(0);
  // The file is one the parallel reader takes (so the two-thread text above came from it).
  FileBytes direct;
  ASSERT_TRUE(readFileInParallel(path, 2, std::size_t{8} << 20, direct));
  EXPECT_TRUE(direct.text() == bytes);
  EXPECT_TRUE(texts[0] == bytes);
  EXPECT_TRUE(texts[1] == bytes);
  EXPECT_EQ(messages[1], messages[0]);
  EXPECT_NE(messages[0].find("missing"), std::string::npos) << messages[0];
}

}  // namespace
}  // namespace harley
