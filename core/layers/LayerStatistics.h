#pragma once
/// \file LayerStatistics.h
/// What a grown boundary layer measures (issue 19), for the screen and the studio's statistics: its cells,
/// the first cell's height and the growth between consecutive layers as measured from the points, and the
/// largest angle of its cells (max and 99th percentile).

#include <cstddef>
#include <vector>

#include "layers/LayerMesh.h"
#include "mesh/Mesh.h"

namespace harley {

struct LayerStatistics {
  std::size_t cells = 0;
  double firstHeightMin = 0.0, firstHeightMax = 0.0;  ///< wall to first layer point, over the columns
  double growthMin = 0.0, growthMax = 0.0;            ///< height of layer j + 1 over layer j's
  double largestAngle = 0.0;                          ///< degrees, over the layer's cells
  double largestAngle99 = 0.0;                        ///< its 99th percentile
};

/// The statistics of the layer whose columns are `vertexOf` (LayerMeshResult::vertexOf) and cells `cells`.
LayerStatistics layerStatistics(const Mesh& mesh,
                                const std::vector<std::vector<std::vector<VertexId>>>& vertexOf,
                                const LayerCells& cells);

}  // namespace harley
