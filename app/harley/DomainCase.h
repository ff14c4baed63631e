#pragma once
// The manual's Cases 2 and 3: constrained triangulation of boundary curves with interior points, the
// Steiner refinement question, smoothing, and the grid.
#include <iosfwd>

#include "CommandLine.h"
#include "io/PointFile.h"

namespace harley::cli {

int runDomainCase(const CommandLine& cl, const PointInput& input, std::istream& in, std::ostream& out);

}  // namespace harley::cli
