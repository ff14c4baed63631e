// Fuzz target: the point/curve reader (core/io/PointFile). Any text is either read or rejected with an
// InputError; what is read obeys the reader's contract and survives a write/read round trip unchanged.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "io/PointFile.h"
#include "util/Errors.h"

namespace {

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "PointFileFuzz: %s\n", what);
  std::abort();
}

bool samePoints(const std::vector<harley::Point2>& a, const std::vector<harley::Point2>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].x != b[k].x || a[k].y != b[k].y) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return -1;
  const std::string text(reinterpret_cast<const char*>(data), size);
  harley::PointInput input;
  try {
    input = harley::parsePointText(text, "fuzz.input");
  } catch (const harley::InputError&) {
    return 0;  // rejected with a message: fine
  }
  // The contract: every coordinate finite, one line per point.
  if (input.interior.size() != input.interiorLines.size()) fail("interior lines do not match points");
  for (const harley::Point2& p : input.interior)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) fail("non-finite interior point accepted");
  for (const harley::InputCurve& c : input.curves) {
    if (c.points.size() != c.lines.size()) fail("curve lines do not match points");
    for (const harley::Point2& p : c.points)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) fail("non-finite curve point accepted");
  }
  // A point cloud has no curves; a domain keeps its curves. Whatever was read reads back identically from
  // what the writer writes (17 significant digits).
  // In memory (tmpfs) when the machine has it: a disk's rename per input would dominate the run time.
  static const std::string path = std::string(access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") +
                                  "/harley-fuzz-" + std::to_string(getpid()) + ".input";
  try {
    harley::writePointFile(path, input);
  } catch (const harley::OutputError&) {
    return 0;  // the disk, not the data
  }
  harley::PointInput again;
  try {
    again = harley::readPointFile(path);
  } catch (const harley::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    fail("the writer's output is rejected by the reader");
  }
  std::remove(path.c_str());
  if (!samePoints(input.interior, again.interior)) fail("interior points differ after a round trip");
  if (input.curves.size() != again.curves.size()) fail("curve count differs after a round trip");
  for (std::size_t k = 0; k < input.curves.size(); ++k) {
    const std::vector<harley::Point2>& points = input.curves[k].points;
    if (!samePoints(points, again.curves[k].points)) fail("curve differs after a round trip");
  }
  return 0;
}
