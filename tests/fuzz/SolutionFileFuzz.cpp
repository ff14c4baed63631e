// Fuzz target: the solution reader (core/io/SolutionFile). Any bytes are either read or rejected with an
// InputError; checkSolution either accepts what was read or rejects it with an InputError. A solution that
// is read is written back in its own encoding: a binary file gives back exactly the bytes read, an ASCII
// one text that reads back to the same values, bit for bit. Written in each of the other encodings it reads
// back bit for bit too (REAL*4: each value rounded to float), or the writer refuses a value REAL*4 cannot
// hold with an OutputError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

#include "io/SolutionFile.h"
#include "solution/FlowState.h"
#include "solution/SolutionCheck.h"
#include "util/Errors.h"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "SolutionFileFuzz: %s %s\n", what, detail.c_str());
  std::abort();
}

std::uint64_t bits(double value) {
  std::uint64_t b = 0;
  std::memcpy(&b, &value, sizeof b);
  return b;
}

/// `value` as REAL*4 keeps it: the nearest float, as a double.
double asFloat(double value) {
  if (std::fabs(value) > std::numeric_limits<float>::max()) {
    return value > 0 ? std::numeric_limits<float>::max() : -std::numeric_limits<float>::max();
  }
  return static_cast<float>(value);
}

/// Whether `b` holds `a`'s values exactly (after rounding to float when `single`).
bool sameValues(const harley::Solution& a, const harley::Solution& b, bool single) {
  const auto same = [&](double x, double y) { return bits(single ? asFloat(x) : x) == bits(y); };
  if (!same(a.fsmach, b.fsmach) || !same(a.alpha, b.alpha) || !same(a.re, b.re) || !same(a.time, b.time))
    return false;
  if (a.values.size() != b.values.size()) return false;
  for (std::size_t j = 0; j < a.values.size(); ++j) {
    const harley::Conserved &u = a.values[j], &v = b.values[j];
    if (!same(u.rho, v.rho) || !same(u.rhoU, v.rhoU) || !same(u.rhoV, v.rhoV) || !same(u.E, v.E))
      return false;
  }
  return true;
}

harley::Solution reparse(const std::string& bytes, const char* what) {
  try {
    return harley::parseSolution(bytes, "written.soln");
  } catch (const harley::InputError& e) {
    fail(what, e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return -1;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  harley::Solution solution;
  try {
    solution = harley::parseSolution(bytes, "fuzz.soln");
  } catch (const harley::InputError&) {
    return 0;  // rejected with a message: fine
  }
  if (solution.values.empty()) fail("a solution of no points was read");
  try {
    harley::checkSolution(solution, solution.values.size(), harley::kDefaultGamma, "fuzz.soln");
  } catch (const harley::InputError&) {
    // a density or pressure <= 0: refused with a message
  }
  try {
    harley::checkSolution(solution, solution.values.size() + 1, harley::kDefaultGamma, "fuzz.soln");
    fail("checkSolution accepted a solution for a grid of another size");
  } catch (const harley::InputError&) {
  }

  using Kind = harley::SolutionEncoding::Kind;
  const harley::SolutionEncoding own = solution.encoding;
  const std::string written = harley::formatSolution(solution, own);
  if (own.kind == Kind::Binary && written != bytes)
    fail("a binary file written back differs from the file read");
  const harley::Solution again = reparse(written, "the writer's output is rejected by the reader:");
  if (!(again.encoding == own)) fail("the encoding changed in a write/read round trip");
  if (!sameValues(solution, again, false)) fail("the values differ after a write/read round trip");
  if (harley::formatSolution(again, own) != written) fail("writing the solution read back gives other bytes");

  if (solution.values.size() > 4000) return 0;  // keep each run short
  const harley::SolutionEncoding others[] = {
      {Kind::Binary, 8, false}, {Kind::Binary, 8, true}, {Kind::Binary, 4, false},
      {Kind::Binary, 4, true},  {Kind::Ascii, 8, false},
  };
  for (const harley::SolutionEncoding& encoding : others) {
    const bool single = encoding.kind == Kind::Binary && encoding.realBytes == 4;
    std::string converted;
    try {
      converted = harley::formatSolution(solution, encoding);
    } catch (const harley::OutputError& e) {
      if (!single) fail("the writer refused a solution that was read:", e.what());
      continue;  // a value beyond REAL*4's range
    }
    const harley::Solution back = reparse(converted, "a converted solution is rejected by the reader:");
    if (!(back.encoding == encoding)) fail("a converted solution reads back in another encoding");
    if (!sameValues(solution, back, single)) fail("a converted solution reads back with other values");
  }
  return 0;
}
