#pragma once
/// \file GraphCoarsening.h
/// Heavy-edge matching, the one coarsening of the partitioners: cut refinement's multilevel FM
/// (CutRefinement.cpp) coarsens the band round a cut within each side, the multilevel spectral solve
/// (MultilevelFiedler.cpp) the whole graph.

#include <cstdint>
#include <vector>

namespace harley {

/// A graph with edge weights (the fine edges a coarse edge stands for), vertex weights and vertex counts
/// (the cells a coarse vertex stands for).
struct WeightedLevel {
  std::vector<std::uint32_t> offsets{0};
  std::vector<std::uint32_t> adjacency;
  std::vector<std::uint32_t> edgeWeight;
  std::vector<std::uint64_t> weight;
  std::vector<std::uint32_t> count;
  /// Vertices that never move (the anchors standing for the cells beyond the band).
  std::vector<std::uint8_t> fixed;
  std::uint32_t size() const { return static_cast<std::uint32_t>(offsets.size() - 1); }
};

/// One round of heavy-edge matching within each side (all vertices on side 0: the whole graph); vertices
/// whose merged weight would pass `cap` stay single, fixed vertices never match. Fills `coarseOf` (fine
/// vertex -> coarse vertex) and returns the coarse level (edge weights summed, no self-loops). `seed`
/// scrambles the visiting order (the same on every run): over the whole level on small levels, within
/// blocks of the vertices' numbering on large ones, whose coarse vertices are numbered in the fine order
/// (GraphCoarsening.cpp).
WeightedLevel coarsenByMatching(const WeightedLevel& g, const std::vector<std::uint8_t>& side,
                                std::uint64_t cap, std::vector<std::uint32_t>& coarseOf, std::uint64_t seed);

}  // namespace harley
