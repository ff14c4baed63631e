#pragma once
/// \file SolutionCheck.h
/// Whether a solution read from a file fits the grid it is for and is a physical state: the check between
/// reading a solution (io/SolutionFile.h, which knows records, not physics) and adapting to it.

#include <cstddef>
#include <string>

#include "io/Solution.h"

namespace harley {

/// Checks a solution against the grid it is for: as many values as the grid has points, density and
/// pressure (with this gamma) positive everywhere. Throws InputError naming the file and the first
/// offending point (1-based, as in the grid file).
void checkSolution(const Solution& solution, std::size_t gridPoints, double gamma, const std::string& name);

}  // namespace harley
