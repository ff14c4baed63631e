// The pool under harley's operator new (app/common/LargeBlockPool.h): freed blocks serve the next ones with
// their pages, neighbours merge, the last freed block grows into fresh space, the memory held never exceeds
// the most in use at once, a used-up range says so, and blocks handed out on two threads never overlap.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <thread>
#include <vector>

#include "common/LargeBlockPool.h"

namespace harley::app {
namespace {

constexpr std::size_t MiB = std::size_t{1} << 20;
constexpr std::size_t G = LargeBlockPool::kGranule;
// What a block of `bytes` is granted: whole granules.
constexpr std::size_t up(std::size_t bytes) { return (bytes + G - 1) / G * G; }

struct Block {
  char* p = nullptr;
  std::size_t granted = 0;
};

Block take(LargeBlockPool& pool, std::size_t bytes) {
  Block b;
  b.p = static_cast<char*>(pool.allocate(bytes, b.granted));
  return b;
}

TEST(LargeBlockPool, AFreedBlockServesTheNextWithItsPages) {
  LargeBlockPool pool(256 * MiB);
  ASSERT_TRUE(pool.reserved());
  const Block a = take(pool, 5 * MiB + 100);
  ASSERT_NE(a.p, nullptr);
  EXPECT_EQ(a.granted, up(5 * MiB + 100));
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a.p) % G, 0u);
  std::memset(a.p, 7, a.granted);
  pool.release(a.p, a.granted);
  EXPECT_EQ(pool.keptBytes(), a.granted);
  const Block b = take(pool, 3 * MiB);  // from the front of a
  EXPECT_EQ(b.p, a.p);
  EXPECT_EQ(b.granted, up(3 * MiB));
  EXPECT_EQ(b.p[0], 7);  // the same pages: not cleared again
  EXPECT_EQ(pool.keptBytes(), a.granted - b.granted);
  EXPECT_EQ(pool.usedBytes(), a.granted);  // nothing fresh taken
}

TEST(LargeBlockPool, FreedNeighboursMerge) {
  LargeBlockPool pool(256 * MiB);
  const Block a = take(pool, MiB), b = take(pool, 2 * MiB), c = take(pool, MiB), d = take(pool, MiB);
  EXPECT_EQ(b.p, a.p + MiB);
  EXPECT_EQ(c.p, b.p + 2 * MiB);
  pool.release(a.p, a.granted);
  pool.release(c.p, c.granted);
  pool.release(b.p, b.granted);
  EXPECT_EQ(pool.freeBytes(), 4 * MiB);
  const Block e = take(pool, 4 * MiB);  // only the merged span holds it
  EXPECT_EQ(e.p, a.p);
  EXPECT_EQ(pool.usedBytes(), 5 * MiB);
  pool.release(d.p, d.granted);
  pool.release(e.p, e.granted);
}

TEST(LargeBlockPool, TheLastFreedBlockGrowsIntoFreshSpace) {
  LargeBlockPool pool(256 * MiB);
  const Block a = take(pool, 2 * MiB);
  pool.release(a.p, a.granted);
  const Block b = take(pool, 5 * MiB);
  EXPECT_EQ(b.p, a.p);
  EXPECT_EQ(pool.usedBytes(), 5 * MiB);
  EXPECT_EQ(pool.freeBytes(), 0u);
}

TEST(LargeBlockPool, AUsedUpRangeSaysSoAndFreedSpaceComesBack) {
  LargeBlockPool pool(8 * MiB);
  const Block a = take(pool, 6 * MiB);
  ASSERT_NE(a.p, nullptr);
  EXPECT_EQ(take(pool, 3 * MiB).p, nullptr);
  EXPECT_EQ(take(pool, 9 * MiB).p, nullptr);  // more than the whole range
  EXPECT_TRUE(pool.owns(a.p));
  EXPECT_TRUE(pool.owns(a.p + 6 * MiB - 1));
  EXPECT_FALSE(pool.owns(a.p + 8 * MiB));
  int outside = 0;
  EXPECT_FALSE(pool.owns(&outside));
  pool.release(a.p, a.granted);
  EXPECT_EQ(take(pool, 8 * MiB).p, a.p);
}

TEST(LargeBlockPool, MemoryHeldNeverExceedsTheMostInUseAtOnceByMoreThanTheSlack) {
  LargeBlockPool pool(4096 * MiB);
  std::mt19937_64 rng(11);
  std::vector<Block> live;
  std::size_t inUse = 0, most = 0;
  for (int step = 0; step < 4000; ++step) {
    if (live.empty() || (rng() % 5 < 3 && inUse < 1024 * MiB)) {
      const Block b = take(pool, MiB + rng() % (24 * MiB));
      ASSERT_NE(b.p, nullptr);
      b.p[0] = 1;
      b.p[b.granted - 1] = 1;
      live.push_back(b);
      inUse += b.granted;
      most = std::max(most, inUse);
    } else {
      const std::size_t k = rng() % live.size();
      pool.release(live[k].p, live[k].granted);
      inUse -= live[k].granted;
      live.erase(live.begin() + static_cast<std::ptrdiff_t>(k));
    }
    // Pages are held by the blocks in use and the kept free ones; the rest of the range holds none.
    ASSERT_LE(inUse + pool.keptBytes(), most + 32 * MiB) << "step " << step;
  }
  // Blocks in use never overlap.
  std::sort(live.begin(), live.end(), [](const Block& x, const Block& y) { return x.p < y.p; });
  for (std::size_t k = 1; k < live.size(); ++k) EXPECT_LE(live[k - 1].p + live[k - 1].granted, live[k].p);
}

TEST(LargeBlockPool, BlocksTakenOnTwoThreadsNeverOverlap) {
  LargeBlockPool pool(2048 * MiB);
  std::vector<std::thread> threads;
  std::vector<int> faults(2, 0);
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      std::mt19937_64 rng(100 + t);
      std::vector<Block> mine;
      for (int step = 0; step < 600; ++step) {
        if (mine.empty() || rng() % 2 == 0) {
          const Block b = take(pool, MiB + rng() % (6 * MiB));
          if (!b.p) continue;
          std::memset(b.p, 'a' + t, b.granted);
          mine.push_back(b);
        } else {
          const std::size_t k = rng() % mine.size();
          const Block b = mine[k];
          for (std::size_t i = 0; i < b.granted; i += 4096) faults[t] += b.p[i] != 'a' + t ? 1 : 0;
          pool.release(b.p, b.granted);
          mine.erase(mine.begin() + static_cast<std::ptrdiff_t>(k));
        }
      }
      for (const Block& b : mine) pool.release(b.p, b.granted);
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(faults[0], 0);
  EXPECT_EQ(faults[1], 0);
  EXPECT_EQ(pool.freeBytes(), pool.usedBytes());  // everything came back
}

}  // namespace
}  // namespace harley::app
