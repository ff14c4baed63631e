#pragma once
/// \file LayerSpec.h
/// What a boundary layer is asked to be (issue 19): the wall curves, the first height, the growth ratio,
/// the number of layers or the total thickness, the fan at convex corners. Checked by the pipeline
/// (pipeline/BoundaryLayers.h), which names the option a bad value came from.

#include <cstddef>
#include <vector>

namespace harley {

struct LayerSpec {
  /// The wall curves, as indices into the domain's curves (0-based), each once.
  std::vector<std::size_t> walls;
  /// y0, the height of the first layer (the wall to the first layer point), > 0.
  double firstHeight = 0.0;
  /// r >= 1: layer j (0-based) is y0 r^j high, so layer point j + 1 lies y0 (1 + r + ... + r^j) from the
  /// wall.
  double growth = 1.2;
  /// At most this many layers per wall point (0: no limit of its own).
  std::size_t maxLayers = 0;
  /// At most this total thickness per wall point (0: no limit of its own).
  double thickness = 0.0;
  /// Fan cells per pi of turning at a convex corner (the trailing edge); 0: no fans, one bisector normal.
  int fanPerPi = 12;
  /// Passes of normal smoothing along each wall (each normal averaged with its two neighbours 1:2:1).
  int smoothingPasses = 3;
};

/// The most layers any point grows when neither maxLayers nor thickness bounds them (the outer size does).
inline constexpr std::size_t kLayerCountCeiling = 1000;

}  // namespace harley
