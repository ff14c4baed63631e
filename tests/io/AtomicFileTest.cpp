// Outputs are all or nothing: a temporary file beside the target, renamed over it on commit().
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "io/AtomicFile.h"
#include "support/TestData.h"
#include "util/Errors.h"

namespace harley {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> filesIn(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(AtomicFile, WithoutCommitTheTargetKeepsItsOldContent) {
  const std::string dir = test::scratchDirectory("AtomicNoCommit");
  const std::string path = dir + "/grid.dat";
  test::writeFile(path, "old content\n");
  {
    AtomicFileWriter writer(path);
    EXPECT_TRUE(fs::exists(writer.temporaryPath()));
    EXPECT_EQ(fs::path(writer.temporaryPath()).parent_path(), fs::path(path).parent_path());
    EXPECT_EQ(writer.temporaryPath().rfind(path + ".tmp", 0), 0u);
    for (int i = 0; i < 200000; ++i)
      writer.write("new content that is never committed\n");  // > 1 MiB flushed
    EXPECT_EQ(test::readFile(path), "old content\n");
  }
  EXPECT_EQ(test::readFile(path), "old content\n");
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"grid.dat"});
}

TEST(AtomicFile, WithoutCommitNoFileAppearsAtANewTarget) {
  const std::string dir = test::scratchDirectory("AtomicNoCommitNew");
  {
    AtomicFileWriter writer(dir + "/new.dat");
    writer.write("abc");
  }
  EXPECT_TRUE(filesIn(dir).empty());
}

TEST(AtomicFile, AfterCommitTheContentIsCompleteAndNoTemporaryRemains) {
  const std::string dir = test::scratchDirectory("AtomicCommit");
  const std::string path = dir + "/grid.dat";
  test::writeFile(path, "old content\n");
  std::string expected;
  {
    AtomicFileWriter writer(path);
    for (int i = 0; i < 300000; ++i) {
      writer.writeInt(i);
      writer.write(" ");
      writer.writeReal(i * 0.1);
      writer.write("\n");
      expected += std::to_string(i) + " ";
      char digits[32];
      std::snprintf(digits, sizeof digits, "%.17g", i * 0.1);
      expected += std::string(digits) + "\n";
    }
    writer.commit();
  }
  EXPECT_GT(expected.size(), 3u << 20);
  EXPECT_EQ(test::readFile(path), expected);
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"grid.dat"});
}

TEST(AtomicFile, CommitTwiceIsHarmless) {
  const std::string dir = test::scratchDirectory("AtomicCommitTwice");
  AtomicFileWriter writer(dir + "/out.dat");
  writer.write("x");
  writer.commit();
  writer.commit();
  EXPECT_EQ(test::readFile(dir + "/out.dat"), "x");
}

TEST(AtomicFile, MissingDirectoryThrowsOutputErrorNamingThePath) {
  const std::string path = test::scratchDirectory("AtomicMissingDir") + "/no/such/dir/grid.dat";
  try {
    AtomicFileWriter writer(path);
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
}

TEST(AtomicFile, UnwritableDirectoryThrowsOutputErrorNamingThePath) {
  // The target's directory is a regular file, so the temporary cannot be created beside the target. A
  // read-only directory would do for other users, but root writes into those, and CI runs as root; nobody
  // can create a file inside a regular file.
  const std::string dir = test::scratchDirectory("AtomicUnwritableDir");
  const std::string notADirectory = dir + "/somefile";
  test::writeFile(notADirectory, "a file, not a directory\n");
  const std::string path = notADirectory + "/out.grid";
  try {
    AtomicFileWriter writer(path);
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("Not a directory"), std::string::npos) << what;
  }
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"somefile"});
  EXPECT_EQ(test::readFile(notADirectory), "a file, not a directory\n");
}

TEST(AtomicFile, FailedRenameThrowsAndRemovesTheTemporary) {
  // The target is a non-empty directory: everything works up to the rename, which must fail.
  const std::string dir = test::scratchDirectory("AtomicFailedRename");
  const std::string target = dir + "/taken";
  fs::create_directory(target);
  test::writeFile(target + "/inside", "keep");
  AtomicFileWriter writer(target);
  writer.write("data");
  try {
    writer.commit();
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& error) {
    EXPECT_NE(std::string(error.what()).find(target), std::string::npos) << error.what();
  }
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"taken"});
  EXPECT_EQ(test::readFile(target + "/inside"), "keep");
}

TEST(AtomicFile, AFailedWriteThrowsOutputErrorAndLeavesTheTargetAlone) {
  // A file size limit makes the writes fail the way a full disk does (EFBIG instead of ENOSPC).
  const std::string dir = test::scratchDirectory("AtomicWriteFails");
  const std::string path = dir + "/grid.dat";
  test::writeFile(path, "old content\n");
  rlimit previous{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &previous), 0);
  rlimit limited = previous;
  limited.rlim_cur = 256 * 1024;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
  const auto previousHandler = std::signal(SIGXFSZ, SIG_IGN);
  bool thrown = false;
  try {
    AtomicFileWriter writer(path);
    for (int i = 0; i < 100000; ++i) writer.write("more data than the limit allows\n");
    writer.commit();
  } catch (const OutputError& error) {
    thrown = true;
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
  std::signal(SIGXFSZ, previousHandler);
  ::setrlimit(RLIMIT_FSIZE, &previous);
  EXPECT_TRUE(thrown);
  EXPECT_EQ(test::readFile(path), "old content\n");
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"grid.dat"});
}

TEST(AtomicFile, OutputGetsTheUsualPermissions) {
  const std::string dir = test::scratchDirectory("AtomicPermissions");
  const mode_t previous = ::umask(022);
  {
    AtomicFileWriter writer(dir + "/out.dat");
    writer.write("x");
    writer.commit();
  }
  ::umask(previous);
  struct stat status {};
  ASSERT_EQ(::stat((dir + "/out.dat").c_str(), &status), 0);
  EXPECT_EQ(status.st_mode & 0777, 0644u);
}

TEST(AtomicFile, WriteRealPrintsSeventeenDigitsThatRoundTripExactly) {
  std::mt19937_64 random(99);
  std::vector<double> values = {0.0,
                                -0.0,
                                0.1,
                                1.0,
                                -1.5,
                                1e300,
                                1e-300,
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::min() / 7};
  while (values.size() < 20000) {
    const double value = std::bit_cast<double>(random());
    if (std::isfinite(value)) values.push_back(value);
  }
  for (int i = 0; i < 1000; ++i) values.push_back(std::uniform_real_distribution<double>(-1, 1)(random));
  for (const double value : values) {
    std::string text;
    appendReal(text, value);
    char reference[40];
    std::snprintf(reference, sizeof reference, "%.17g", value);
    ASSERT_EQ(text, reference);
    const double back = std::strtod(text.c_str(), nullptr);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(value)) << text;
  }
  const std::string dir = test::scratchDirectory("AtomicWriteReal");
  {
    AtomicFileWriter writer(dir + "/reals.txt");
    for (const double value : values) {
      writer.writeReal(value);
      writer.write("\n");
    }
    writer.commit();
  }
  const std::string text = test::readFile(dir + "/reals.txt");
  const char* p = text.c_str();
  for (const double value : values) {
    char* end = nullptr;
    const double back = std::strtod(p, &end);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(value));
    p = end;
  }
}

TEST(AtomicFile, WriteIntPrintsPlainDecimals) {
  std::string text;
  for (long long value :
       {0LL, 7LL, -12LL, std::numeric_limits<long long>::max(), std::numeric_limits<long long>::min()}) {
    appendInt(text, value);
    text += ' ';
  }
  EXPECT_EQ(text, "0 7 -12 9223372036854775807 -9223372036854775808 ");
}

}  // namespace
}  // namespace harley
