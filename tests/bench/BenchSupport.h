#pragma once
// What the benchmarks share: the random square domain (the editing benchmarks EditBench and
// StudioEditMemoryBench edit it, the studio's ViewFrameBench and ResponsivenessBench open it as a grid),
// the resident-set reader and the bit-for-bit comparison of the undone mesh's cells.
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

/// Whether `a` and `b` hold the same points and the same triangle slots (corners, neighbours, flags), bit
/// for bit.
bool samePointsAndSlots(const Mesh& a, const Mesh& b);

}  // namespace harley::bench
