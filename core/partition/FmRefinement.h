#pragma once
/// \file FmRefinement.h
/// Fiduccia-Mattheyses refinement of a two-way split of one weighted level (GraphCoarsening.h's
/// WeightedLevel), the pass every two-way refinement of the partitioners runs.

#include <cstdint>
#include <vector>

#include "partition/GraphCoarsening.h"

namespace harley {

/// FM passes on the boundary vertices of `side` (0 or 1 per vertex of `g`): the vertices move best gain
/// first (gain buckets), each at most once a pass, negative gains allowed, while no side's weight passes
/// maxWeight and no side keeps fewer than minCount cells (WeightedLevel::count); fixed vertices never move.
/// Each pass is rolled back to its best point (smallest cut, then the smaller weight spread); the passes stop
/// after maxPasses or at the first that gains nothing. `side` must start within the bound. Returns the cut
/// (the summed weight of the edges between the sides), never more than before.
std::uint64_t fmRefine(const WeightedLevel& g, std::vector<std::uint8_t>& side, std::uint64_t maxWeight,
                       std::uint32_t minCount, int maxPasses);

}  // namespace harley
