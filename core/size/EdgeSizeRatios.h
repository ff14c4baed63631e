#pragma once
/// \file EdgeSizeRatios.h
/// How well a mesh follows a size field (issue 19's measure): every edge of its cells, once, with its length
/// over h at its midpoint; the share of edges within [0.7, 1.4] of their size, which harley prints after a
/// size refinement and the studio's quality report shows with the ratios' histogram.

#include <atomic>
#include <cstddef>
#include <optional>
#include <vector>

#include "mesh/Mesh.h"
#include "size/SizeField.h"

namespace harley {

inline constexpr double kSizeWindowLow = 0.7;
inline constexpr double kSizeWindowHigh = 1.4;

struct EdgeSizeRatios {
  std::vector<double> ratios;  ///< length / h(midpoint), one per edge of the cells (each edge once)
  std::size_t within = 0;      ///< how many ratios lie in [kSizeWindowLow, kSizeWindowHigh]
  /// within / edges (0 for no edge).
  double share() const { return ratios.empty() ? 0.0 : double(within) / double(ratios.size()); }
};

/// The ratios of every edge of `mesh`'s cells: an edge between two cells counts once, an edge of one cell
/// (on a curve) once.
EdgeSizeRatios edgeSizeRatios(const Mesh& mesh, const SizeField& field);

/// The same on a worker that may be told to stop: `stop` is polled every few thousand cells, and nothing is
/// returned once it is set (a 10^6-cell mesh takes most of a second, which an edit waiting for the worker
/// to end would otherwise wait for).
std::optional<EdgeSizeRatios> edgeSizeRatios(const Mesh& mesh, const SizeField& field,
                                             const std::atomic<bool>& stop);

}  // namespace harley
