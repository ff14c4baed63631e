#pragma once
// The engine's thread count (util/Parallel.h, setThreadCount) set for a scope and given back to the
// default (the machine's) when it ends, for the tests that run a step on 1, 2, 3 ... threads.
#include "util/Parallel.h"

namespace harley::test {

struct ThreadCountScope {
  explicit ThreadCountScope(unsigned n) { setThreadCount(n); }
  ~ThreadCountScope() { setThreadCount(0); }
  ThreadCountScope(const ThreadCountScope&) = delete;
  ThreadCountScope& operator=(const ThreadCountScope&) = delete;
};

}  // namespace harley::test
