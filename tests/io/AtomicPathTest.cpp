// AtomicPath (io/AtomicFile.h), the temporary file beside a target for writers that take a file name: the
// target changes only on commit(), a temporary file never outlives its AtomicPath, and a folder that cannot
// take the temporary file is an OutputError naming the target.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/AtomicFile.h"
#include "support/TestData.h"
#include "util/Errors.h"

namespace harley {
namespace {

namespace fs = std::filesystem;

std::size_t filesIn(const std::string& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicPath, TheTargetChangesOnlyOnCommit) {
  const std::string dir = test::scratchDirectory("atomic_path_commit");
  const std::string target = dir + "/out.txt";
  test::writeFile(target, "old\n");
  {
    AtomicPath p(target);
    EXPECT_NE(p.temporaryPath(), target);
    EXPECT_EQ(fs::path(p.temporaryPath()).parent_path(), fs::path(target).parent_path());
    p.writeText("new\n");
    EXPECT_EQ(test::readFile(target), "old\n");
    EXPECT_EQ(test::readFile(p.temporaryPath()), "new\n");
    p.commit();
    EXPECT_EQ(test::readFile(target), "new\n");
  }
  EXPECT_EQ(filesIn(dir), 1u);
}

TEST(AtomicPath, WithoutCommitNothingIsLeftAndTheTargetIsKept) {
  const std::string dir = test::scratchDirectory("atomic_path_abandon");
  const std::string target = dir + "/out.txt";
  test::writeFile(target, "old\n");
  std::string temporary;
  {
    AtomicPath p(target);
    temporary = p.temporaryPath();
    p.writeText("half");
  }
  EXPECT_FALSE(fs::exists(temporary));
  EXPECT_EQ(test::readFile(target), "old\n");
  EXPECT_EQ(filesIn(dir), 1u);
}

TEST(AtomicPath, AMissingFolderIsAnOutputErrorNamingTheTarget) {
  const std::string dir = test::scratchDirectory("atomic_path_missing");
  try {
    AtomicPath p(dir + "/no/such/out.txt");
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/no/such/out.txt"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace harley
