#include "util/Parallel.h"

#include <atomic>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace harley {

namespace {

std::atomic<unsigned> chosenThreads{0};

}  // namespace

unsigned threadCountFromEnvironment() {
  const char* value = std::getenv("HARLEY_THREADS");
  if (!value || !*value) return 0;
  char* end = nullptr;
  const unsigned long n = std::strtoul(value, &end, 10);
  if (*end != '\0' || n == 0 || n > 1024 || value[0] == '-' || value[0] == '+')
    throw std::invalid_argument("HARLEY_THREADS=" + std::string(value) +
                                ": the thread count must be a positive integer (at most 1024)");
  return static_cast<unsigned>(n);
}

unsigned threadCount() {
  if (const unsigned chosen = chosenThreads.load()) return chosen;
  unsigned fromEnvironment = 0;
  try {
    fromEnvironment = threadCountFromEnvironment();
  } catch (const std::invalid_argument&) {
    fromEnvironment = 1;  // the programs refuse a bad value at their start; here the safe choice
  }
  if (fromEnvironment) return fromEnvironment;
  const unsigned cores = std::thread::hardware_concurrency();
  return cores == 0 ? 1 : cores;
}

void setThreadCount(unsigned threads) { chosenThreads.store(threads); }

void runParts(std::size_t parts, const std::function<void(std::size_t part)>& work) {
  if (parts == 0) return;
  std::vector<std::exception_ptr> failures(parts);
  const auto guarded = [&](std::size_t part) {
    try {
      work(part);
    } catch (...) {
      failures[part] = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(parts - 1);
  for (std::size_t part = 1; part < parts; ++part) {
    try {
      threads.emplace_back(guarded, part);
    } catch (const std::system_error&) {
      guarded(part);  // no thread to be had: the part runs here, the result is the same
    }
  }
  guarded(0);
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
}

}  // namespace harley
