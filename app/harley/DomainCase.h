#pragma once
// The manual's Cases 2 and 3: constrained triangulation of boundary curves with interior points, the
// Steiner refinement question, smoothing, and the grid.
#include <iosfwd>

#include "CommandLine.h"
#include "io/Markers.h"
#include "io/PointFile.h"
#include "refine/Smoothing.h"

namespace harley::cli {

/// The smoothing flags, or the manual's two smoothing questions when none is given (Cases 2 to 4).
SmoothingOptions askSmoothing(const CommandLine& cl, std::istream& in, std::ostream& out);

/// `markers` name the input's curves before the sidecar and --marker (empty: curve_K each): an airfoil's.
int runDomainCase(const CommandLine& cl, const PointInput& input, std::istream& in, std::ostream& out,
                  const std::vector<Marker>& markers = {});

}  // namespace harley::cli
