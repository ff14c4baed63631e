#pragma once
/// \file InitialBisection.h
/// Bisections of a whole graph grown on a coarsened copy of it (Karypis and Kumar's multiple initial
/// partitions): starts for cut refinement other than the bisection policy's own, so that a cheaper cut
/// elsewhere in the graph can be found (CutRefinement.cpp keeps the best of all).

#include <cstdint>
#include <span>
#include <vector>

#include "partition/DualGraph.h"

namespace harley {

/// One grown bisection and its cut (edges of the graph between the sides).
struct GrownBisection {
  std::vector<std::uint8_t> side;
  std::uint64_t cut = 0;
};

/// The graph coarsened by heavy-edge matching (coarse vertices of at most half the slack maxWeight leaves
/// over half the total weight, so that they can still move) to about a hundred vertices, once for every
/// eight starts, each time in another visiting order; on each such hierarchy's coarsest graph, eight
/// bisections grown greedily (the frontier vertex that adds the fewest cut edges first) from seeds drawn by a
/// fixed pseudo-random sequence, each refined by FM and projected back level by level with FM at each.
/// `starts` in all; the same on every run.
/// Returns the `keep` ones of least cut, best first, every one with both sides within maxWeight and at
/// least minCount vertices; fewer (or none) when the weights leave no room or the graph does not coarsen.
std::vector<GrownBisection> grownBisections(const DualGraph& graph, std::span<const std::uint32_t> weight,
                                            std::uint64_t maxWeight, std::uint32_t minCount, int starts,
                                            int keep, int maxPasses);

}  // namespace harley
