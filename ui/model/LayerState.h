#pragma once
/// \file LayerState.h
/// A boundary layer grown in the document's mesh (issue 19), kept in its DocumentState: the layer's cells,
/// which the studio's later refinements keep out of (pipeline::RefineRequest::layerCells, as harley's
/// refinement after --layers), and what growing it reported (the height used, each wall's summary, the
/// statistics measured from the mesh), which the Boundary layer panel shows. Refinement and smoothing keep
/// it (they leave the layer's cells and points as they are); an edit, an adaptation and a new mesh drop it.

#include <memory>
#include <vector>

#include "pipeline/BoundaryLayers.h"

namespace harley::ui {

struct LayerState {
  std::shared_ptr<const LayerCells> cells;
  double firstHeight = 0.0;
  std::vector<pipeline::WallLayerSummary> walls;
  LayerStatistics statistics;
};

}  // namespace harley::ui
