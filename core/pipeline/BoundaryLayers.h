#pragma once
/// \file BoundaryLayers.h
/// Boundary layers on chosen wall curves (issue 19), as `harley --layers` and the studio run them: a
/// request with the user's values (the first height given or from y+), checked with messages that name
/// the option and the curve; the layer planned (layers/LayerPlanning.h) and put into the domain's mesh
/// (layers/LayerMesh.h); an outcome with the height used, what each wall grew and where its fronts
/// stopped, and the layer's cells, which RefineRequest::layerCells keeps out of the outer refinement.

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "domain/DomainTriangulation.h"
#include "layers/LayerMesh.h"
#include "layers/LayerPlan.h"
#include "layers/LayerStatistics.h"
#include "size/SizeField.h"
#include "triangulate/SwapCriterion.h"
#include "util/Progress.h"

namespace harley::pipeline {

/// The first height from y+ (the flat-plate estimate, layers/FirstHeight.h).
struct YPlusRequest {
  double yplus = 1.0;
  double reynolds = 0.0;
  double length = 1.0;  ///< the reference length, in the mesh's units
};

struct BoundaryLayerRequest {
  /// The wall curves, numbered from 1 as the user gives them (`--layers 1,2`).
  std::vector<std::size_t> walls;
  /// `--first-height`, or else `yplus` (exactly one of the two).
  std::optional<double> firstHeight;
  std::optional<YPlusRequest> yplus;
  double growth = 1.2;        ///< `--growth`, >= 1
  std::size_t maxLayers = 0;  ///< `--max-layers` (0: not given)
  double thickness = 0.0;     ///< `--layer-thickness` (0: not given)
  bool thicknessGiven = false;
  bool maxLayersGiven = false;
  int fanPerPi = 12;  ///< `--fan`, fan cells per pi at convex corners (0: none)
  /// The criterion the outer mesh keeps (the edges the layer's recovery made outside it are handed back).
  SwapCriterion outerCriterion = SwapCriterion::MaxMin;
};

/// One wall's summary, for the screen and the studio.
struct WallLayerSummary {
  std::size_t curve = 0;  ///< numbered from 1
  std::size_t columns = 0;
  std::size_t fewestLayers = 0, mostLayers = 0;
  std::size_t points = 0;  ///< layer points inserted on this wall
  /// Columns by the reason their front stopped, indexed by LayerStop.
  std::array<std::size_t, 6> stopped{};
};

struct BoundaryLayerOutcome {
  double firstHeight = 0.0;  ///< the height used (given, or from y+)
  LayerPlan plan;
  std::shared_ptr<const LayerCells> cells;
  /// vertexOf[w][c][j]: the mesh vertex of wall w's column c at level j (LayerMesh.h).
  std::vector<std::vector<std::vector<VertexId>>> vertexOf;
  std::vector<WallLayerSummary> walls;
  /// Measured from the mesh after the layer went in (refinement outside leaves it so).
  LayerStatistics statistics;
};

/// The first height the request asks for. Throws ImpossibleRequest naming the option for a bad value.
double firstLayerHeight(const BoundaryLayerRequest& request);

/// Checks the request's values other than the first height (firstLayerHeight checks those), throwing
/// ImpossibleRequest naming the option (and the curve): the walls against a domain of `curveCount` curves
/// (at least one, each a curve it has, named once), the options (the growth, the thickness, the layer
/// count and the fan), and both.
void checkLayerWalls(const BoundaryLayerRequest& request, std::size_t curveCount);
void checkLayerOptions(const BoundaryLayerRequest& request);
void checkLayerValues(const BoundaryLayerRequest& request, std::size_t curveCount);

/// Checks the request against `domain` (ImpossibleRequest naming the option, and the curve, for a bad
/// value, a curve the domain does not have, or layers that cannot fit), then grows the layers into it.
/// `size`: the outer size field, or null (then the fronts stop at the wall's own spacing). `observer` is
/// told of the planning's rounds and of the points and cells put in (layers/LayerPlanning.h's stages) and
/// polled for Cancel: OperationCancelled (or any other failure) leaves `domain` as it was, since the layer
/// goes into a copy that replaces it only when complete.
BoundaryLayerOutcome growBoundaryLayers(Domain& domain, const BoundaryLayerRequest& request,
                                        const SizeField* size, ProgressObserver* observer = nullptr);

}  // namespace harley::pipeline
