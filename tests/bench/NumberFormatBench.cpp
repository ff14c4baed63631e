// The writers' number formatting (issue 20 item 5): io/NumberFormat's formatReal17 and formatInt against
// std::to_chars (general, 17 / integers) in the same run, in ns per number and as a ratio, over the values
// a grid file holds (uniform coordinates, ids up to 3 10^6) and harder sets. Each loop formats into a
// buffer at the end of the previous number, as TextWriter does, so a formatter's latency counts too.
// The formatters' bytes are compared on every value timed.
//
// With --exhaustive-int, formatUnsigned is also checked against std::to_chars on every 32-bit value (a
// minute or so; the test suite checks every value below 10^7 and the ranges round each power of ten).
//
//   harley_bench_number_format [--exhaustive-int] [N = 4000000]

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

char* libraryReal(char* out, double v) {
  return std::to_chars(out, out + kNumberRoom, v, std::chars_format::general, 17).ptr;
}
char* libraryInt(char* out, long long v) { return std::to_chars(out, out + kNumberRoom, v).ptr; }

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

}  // namespace

int main(int argc, char** argv) {
  bool exhaustive = false;
  std::size_t n = 4'000'000;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--exhaustive-int") == 0)
      exhaustive = true;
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
  ok &= report("reals: uniform [0, 1) (grid coordinates)", unit, harley::formatReal17, libraryReal);
  ok &= report("reals: log-uniform [1e-300, 1e300], +-", logUniform, harley::formatReal17, libraryReal);
  ok &= report("reals: random finite bit patterns", bits, harley::formatReal17, libraryReal);
  ok &= report("reals: integers below 10^5", integers, harley::formatReal17, libraryReal);
  ok &= report("ints: random ids 1 ... 3 10^6", ids, harley::formatInt, libraryInt);
  ok &= report("ints: 1 ... N in order", sequential, harley::formatInt, libraryInt);
  ok &= report("ints: random 64-bit, every length", wide, harley::formatInt, libraryInt);
  if (exhaustive) ok &= exhaustiveUnsigned();
  return ok ? 0 : 1;
}
