#pragma once
// The manual's Case 4: a grid and its flow solution in (-ig, -is), the refinement measure's questions, the
// passes, smoothing, and the adapted grid and its interpolated solution out (-og, -os).
#include <iosfwd>

#include "CommandLine.h"

namespace harley::cli {

int runAdaptCase(const CommandLine& cl, std::istream& in, std::ostream& out);

}  // namespace harley::cli
