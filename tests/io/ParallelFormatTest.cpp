// Long sections formatted on several threads and written in order (io/ParallelFormat.h): the bytes are the
// loop in order's, for any thread count, at window edges and for a whole grid file.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "io/AtomicFile.h"
#include "io/GridFile.h"
#include "io/ParallelFormat.h"
#include "support/ThreadCountScope.h"
#include "util/Errors.h"
#include "util/Parallel.h"

namespace harley {
namespace {

using test::ThreadCountScope;

std::string formatted(std::size_t count, unsigned threads) {
  ThreadCountScope scope(threads);
  StringWriter out;
  out.write("head\n");
  emitRecordsInParallel(out, count, [](TextWriter& text, std::size_t i) {
    text.writeInt(static_cast<long long>(i));
    text.write(' ');
    text.writeReal(1.0 / double(i + 3));
    text.write('\n');
  });
  out.write("tail\n");
  return out.take();
}

TEST(ParallelFormat, RecordsComeOutInOrderForEveryThreadCount) {
  // Below a window, exactly at its edges and across several windows.
  for (std::size_t count : {0u, 5u, 131071u, 131072u, 131073u, 400000u}) {
    const std::string inOrder = formatted(count, 1);
    for (unsigned threads : {2u, 3u, 5u})
      EXPECT_EQ(formatted(count, threads), inOrder) << count << " " << threads;
  }
}

// A writer that fails once it has taken `limit` bytes (a disk filling up), and counts what it is handed
// after that.
class FillingDisk : public TextWriter {
 public:
  explicit FillingDisk(std::size_t limit) : limit_(limit) {}
  std::size_t taken = 0;
  int handedAfterFailure = 0;

 protected:
  void flushBlock(std::string_view block) override {
    if (failed_) ++handedAfterFailure;
    if (taken + block.size() > limit_) {
      failed_ = true;
      throw OutputError("cannot write out.grd: No space left on device");
    }
    taken += block.size();
  }

 private:
  std::size_t limit_;
  bool failed_ = false;
};

TEST(ParallelFormat, AWriterErrorIsThrownOnceAndNothingIsWrittenAfterIt) {
  for (unsigned threads : {1u, 2u, 3u}) {
    ThreadCountScope scope(threads);
    FillingDisk out(5u << 20);
    EXPECT_THROW(emitRecordsInParallel(out, 1000000,
                                       [](TextWriter& text, std::size_t i) {
                                         text.writeInt(static_cast<long long>(i));
                                         text.write(" 0.25\n");
                                       }),
                 OutputError)
        << threads << " threads";
    EXPECT_EQ(out.handedAfterFailure, 0) << threads << " threads";
    EXPECT_LE(out.taken, 5u << 20);
  }
}

TEST(ParallelFormat, AGridFileIsByteIdenticalWithOneAndTwoThreads) {
  Grid grid;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::uint32_t points = 200000, edges = 300000;
  for (std::uint32_t k = 0; k < points; ++k) grid.points.push_back({u(rng), u(rng)});
  for (std::uint32_t e = 0; e < edges; ++e) {
    grid.edgeVertices.push_back({e % points, (e * 7 + 1) % points});
    grid.edgeCells.push_back({e / 2, e % 3 == 0 ? kNoId : e / 2 + 1});
  }
  grid.cellCount = edges / 2 + 1;
  grid.boundaryEdges = {0, 1, 2};
  grid.boundaryCurve = {1, 1, 1};
  grid.curveStart = {0, 3};
  std::string one, two;
  {
    ThreadCountScope scope(1);
    one = formatGrid(grid);
  }
  {
    ThreadCountScope scope(2);
    two = formatGrid(grid);
  }
  EXPECT_GT(one.size(), 10000000u);
  EXPECT_TRUE(one == two);
}

}  // namespace
}  // namespace harley
