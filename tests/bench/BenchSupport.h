#pragma once
// What the benchmarks share: the random square domain (the editing benchmarks EditBench and
// StudioEditMemoryBench edit it, the studio's ViewFrameBench and ResponsivenessBench open it as a grid),
// the resident-set reader, the peak of a piece of work (RefinementBench, PartitionBench: bytes per cell)
// and the bit-for-bit comparison of the undone mesh's cells.
#include <cstddef>
#include <random>
#include <string>

#include "domain/DomainTriangulation.h"

namespace harley::bench {

/// The unit square with cells / 2 interior points drawn uniformly from [0, 1)^2 by `rng` (which goes on
/// from there for the edits), triangulated with `options`: about `cells` cells. `seconds`, when given,
/// receives the triangulation's time alone (not the drawing of the points).
Domain randomSquareDomain(std::size_t cells, std::mt19937_64& rng, const DomainOptions& options = {},
                          double* seconds = nullptr);

/// Writes the domain as a HARLEY grid named `fileName` in the system's temporary folder (TMPDIR); returns
/// its path.
std::string writeTemporaryGrid(const Domain& domain, const std::string& fileName);

/// The resident set after giving free heap back to the system (glibc keeps freed blocks, such as a region
/// refinement's temporary arrays, mapped otherwise): what the process holds live, in MB.
double residentMegabytes();

/// The peak resident set of a piece of work, from Linux's high-water mark: start() gives free heap back,
/// resets VmHWM to the resident set (writing 5 to /proc/self/clear_refs) and notes that resident set;
/// growthMegabytes() is VmHWM less it, the most the work added at any moment (its temporaries included),
/// and heldMegabytes() VmRSS less it, what is still resident. Needs a kernel that allows the reset (4.0 on);
/// start() says false when it could not.
class PeakResident {
 public:
  bool start();
  double growthMegabytes() const;
  double heldMegabytes() const;

 private:
  double base_ = 0.0;
};

/// Megabytes over a count as bytes per item (0 for no items).
double bytesPer(double megabytes, std::size_t count);

/// The process's CPU time in seconds (CLOCK_PROCESS_CPUTIME_ID): what a loaded machine does not inflate.
double processCpuSeconds();

/// Whether `a` and `b` hold the same points and the same triangle slots (corners, neighbours, flags), bit
/// for bit.
bool samePointsAndSlots(const Mesh& a, const Mesh& b);

}  // namespace harley::bench
