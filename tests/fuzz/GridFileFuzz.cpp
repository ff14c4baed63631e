// Fuzz target: the grid reader (core/io/GridFile). Any text is either read or rejected with an InputError;
// a grid that is read is written back (formatGrid) to text that reads back to the same grid, and rebuilding
// its domain (domainFromGrid, what the studio does on opening a grid) either succeeds with a valid mesh or
// is refused with a GeometryError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "domain/DomainFromGrid.h"
#include "io/GridFile.h"
#include "util/Errors.h"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "GridFileFuzz: %s %s\n", what, detail.c_str());
  std::abort();
}

bool sameGrid(const harley::Grid& a, const harley::Grid& b) {
  return a.cellCount == b.cellCount && a.points == b.points && a.edgeVertices == b.edgeVertices &&
         a.edgeCells == b.edgeCells && a.boundaryEdges == b.boundaryEdges &&
         a.boundaryCurve == b.boundaryCurve && a.curveStart == b.curveStart;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return -1;
  const std::string text(reinterpret_cast<const char*>(data), size);
  harley::Grid grid;
  try {
    grid = harley::parseGridText(text, "fuzz.grid");
  } catch (const harley::InputError&) {
    return 0;  // rejected with a message: fine
  }
  const std::string written = harley::formatGrid(grid);
  harley::Grid again;
  try {
    again = harley::parseGridText(written, "written.grid");
  } catch (const harley::InputError& e) {
    fail("the writer's output is rejected by the reader:", e.what());
  }
  if (!sameGrid(grid, again)) fail("the grid differs after a write/read round trip");

  if (grid.points.size() > 2000) return 0;  // keep each run short
  try {
    const harley::Domain domain = harley::domainFromGrid(grid);
    std::string why;
    if (!domain.mesh.isValid(&why)) fail("domainFromGrid made an invalid mesh:", why);
  } catch (const harley::GeometryError&) {
    // cells that do not form a triangulation with the outside: refused with a message
  }
  return 0;
}
