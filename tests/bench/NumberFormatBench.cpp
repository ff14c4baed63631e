// The writers' number formatting (issue 20 item 5): io/NumberFormat's formatReal17 and formatInt against
// std::to_chars (general, 17 / integers) in the same run, in ns per number and as a ratio, over the values
// a grid file holds (uniform coordinates, ids up to 3 10^6) and harder sets. Each loop formats into a
// buffer at the end of the previous number, as TextWriter does, so a formatter's latency counts too.
// The formatters' bytes are compared on every value timed.
//
// With --grid FILE, the numbers of a HARLEY grid file in the file's order are timed too (its reals and
// its integers: what writing that grid formats). With --exhaustive-int, formatUnsigned is also checked
// against std::to_chars on every 32-bit value (a minute or so; the test suite checks every value below
// 10^7 and the ranges round each power of ten).
//
//   harley_bench_number_format [--grid FILE] [--exhaustive-int] [N = 4000000]

#include <algorithm>
#include <bit>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "io/NumberFormat.h"

namespace {

using harley::kNumberRoom;

constexpr int kRepeats = 5;  // the best of these is reported

/// Formats every value with `format(out, value) -> end` into a 1 MiB ring; the best time per value.
template <class T, class Format>
double nanosecondsPerValue(const std::vector<T>& values, const Format& format) {
  static std::vector<char> ring((1u << 20) + 2 * kNumberRoom);
  double best = 1e30;
  for (int r = 0; r < kRepeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    std::size_t at = 0;
    for (const T v : values) {
      at = static_cast<std::size_t>(format(ring.data() + at, v) - ring.data());
      ring[at++] = ' ';
      if (at >= (1u << 20)) at = 0;
    }
    const auto stop = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::nano>(stop - start).count() / values.size());
  }
  return best;
}

// Lambdas, so that both sides are inlined into the timing loop as TextWriter inlines them.
constexpr auto libraryReal = [](char* out, double v) {
  return std::to_chars(out, out + kNumberRoom, v, std::chars_format::general, 17).ptr;
};
constexpr auto libraryInt = [](char* out, long long v) {
  return std::to_chars(out, out + kNumberRoom, v).ptr;
};
constexpr auto ourReal = [](char* out, double v) { return harley::formatReal17(out, v); };
constexpr auto ourInt = [](char* out, long long v) { return harley::formatInt(out, v); };

template <class T, class Ours, class Library>
bool sameBytes(const std::vector<T>& values, const Ours& ours, const Library& library) {
  for (const T v : values) {
    char a[kNumberRoom], b[kNumberRoom];
    const char* ea = ours(a, v);
    const char* eb = library(b, v);
    if (ea - a != eb - b || std::memcmp(a, b, static_cast<std::size_t>(ea - a)) != 0) return false;
  }
  return true;
}

template <class T, class Ours, class Library>
bool report(const char* name, const std::vector<T>& values, const Ours& ours, const Library& library) {
  const double theirs = nanosecondsPerValue(values, library);
  const double mine = nanosecondsPerValue(values, ours);
  const bool same = sameBytes(values, ours, library);
  std::printf("%-40s  to_chars %6.2f ns  ours %6.2f ns  ratio %5.2fx  %s\n", name, theirs, mine,
              theirs / mine, same ? "bytes identical" : "BYTES DIFFER");
  return same;
}

bool exhaustiveUnsigned() {
  std::uint32_t n = 0;
  do {
    char a[kNumberRoom], b[16];
    const char* ea = harley::formatUnsigned(a, n);
    const char* eb = std::to_chars(b, b + sizeof b, n).ptr;
    if (ea - a != eb - b || std::memcmp(a, b, static_cast<std::size_t>(ea - a)) != 0) {
      std::printf("formatUnsigned(%u) differs from std::to_chars\n", n);
      return false;
    }
  } while (++n != 0);
  std::printf("formatUnsigned: every 32-bit value is std::to_chars's bytes\n");
  return true;
}

/// Every token of a text file, in order: those with a point or an exponent as reals, the rest as integers.
bool readNumbers(const char* path, std::vector<double>& reals, std::vector<long long>& integers) {
  std::FILE* f = std::fopen(path, "rb");
  if (!f) return false;
  std::string text;
  char block[1 << 16];
  for (std::size_t got; (got = std::fread(block, 1, sizeof block, f)) > 0;) text.append(block, got);
  std::fclose(f);
  const char* p = text.data();
  const char* const end = p + text.size();
  while (p < end) {
    while (p < end && (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t')) ++p;
    const char* q = p;
    bool real = false;
    while (q < end && *q != ' ' && *q != '\n' && *q != '\r' && *q != '\t') {
      real = real || *q == '.' || *q == 'e' || *q == 'E';
      ++q;
    }
    if (q == p) break;
    if (real) {
      double v = 0;
      std::from_chars(p, q, v);
      reals.push_back(v);
    } else {
      long long v = 0;
      std::from_chars(p, q, v);
      integers.push_back(v);
    }
    p = q;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  bool exhaustive = false;
  const char* grid = nullptr;
  std::size_t n = 4'000'000;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--exhaustive-int") == 0)
      exhaustive = true;
    else if (std::strcmp(argv[i], "--grid") == 0 && i + 1 < argc)
      grid = argv[++i];
    else
      n = std::strtoull(argv[i], nullptr, 10);
  }
  std::mt19937_64 random(2026);
  std::vector<double> unit(n), logUniform(n), bits(n), integers(n);
  std::uniform_real_distribution<double> u(0.0, 1.0), decade(-300.0, 300.0);
  for (double& v : unit) v = u(random);
  for (double& v : logUniform) v = ((random() & 1) ? -1.0 : 1.0) * std::pow(10.0, decade(random));
  for (double& v : bits) {
    do v = std::bit_cast<double>(random());
    while (!std::isfinite(v));
  }
  for (double& v : integers) v = static_cast<double>(random() % 100'000);
  std::vector<long long> ids(n), sequential(n), wide(n);
  for (long long& v : ids) v = static_cast<long long>(random() % 3'000'000) + 1;
  for (std::size_t i = 0; i < n; ++i) sequential[i] = static_cast<long long>(i) + 1;
  for (long long& v : wide) v = static_cast<long long>(random()) >> (random() % 64);

  std::printf("%zu values per set, best of %d\n", n, kRepeats);
  bool ok = true;
  ok &= report("reals: uniform [0, 1) (grid coordinates)", unit, ourReal, libraryReal);
  ok &= report("reals: log-uniform [1e-300, 1e300], +-", logUniform, ourReal, libraryReal);
  ok &= report("reals: random finite bit patterns", bits, ourReal, libraryReal);
  ok &= report("reals: integers below 10^5", integers, ourReal, libraryReal);
  ok &= report("ints: random ids 1 ... 3 10^6", ids, ourInt, libraryInt);
  ok &= report("ints: 1 ... N in order", sequential, ourInt, libraryInt);
  ok &= report("ints: random 64-bit, every length", wide, ourInt, libraryInt);
  if (grid) {
    std::vector<double> gridReals;
    std::vector<long long> gridIntegers;
    if (!readNumbers(grid, gridReals, gridIntegers)) {
      std::fprintf(stderr, "cannot read %s\n", grid);
      return 2;
    }
    std::printf("%s: %zu reals, %zu integers\n", grid, gridReals.size(), gridIntegers.size());
    ok &= report("grid file: its reals in order", gridReals, ourReal, libraryReal);
    ok &= report("grid file: its integers in order", gridIntegers, ourInt, libraryInt);
    const double before = nanosecondsPerValue(gridReals, libraryReal) * gridReals.size() +
                          nanosecondsPerValue(gridIntegers, libraryInt) * gridIntegers.size();
    const double after = nanosecondsPerValue(gridReals, ourReal) * gridReals.size() +
                         nanosecondsPerValue(gridIntegers, ourInt) * gridIntegers.size();
    std::printf("grid file: all its numbers on one thread  to_chars %.1f ms  ours %.1f ms  ratio %.2fx\n",
                before * 1e-6, after * 1e-6, before / after);
  }
  if (exhaustive) ok &= exhaustiveUnsigned();
  return ok ? 0 : 1;
}
