#pragma once
// The manual's Cases 2 and 3: constrained triangulation of boundary curves with interior points, the
// Steiner refinement question, smoothing, and the grid.
#include <iosfwd>

#include "CommandLine.h"
#include "io/PointFile.h"
#include "refine/Smoothing.h"

namespace harley::cli {

/// The smoothing flags, or the manual's two smoothing questions when none is given (Cases 2 to 4).
SmoothingOptions askSmoothing(const CommandLine& cl, std::istream& in, std::ostream& out);

int runDomainCase(const CommandLine& cl, const PointInput& input, std::istream& in, std::ostream& out);

}  // namespace harley::cli
