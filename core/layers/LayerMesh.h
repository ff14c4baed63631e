#pragma once
/// \file LayerMesh.h
/// A planned boundary layer (LayerPlan.h) put into a domain's mesh (issue 19): its points inserted, every
/// edge of its cells but the quadrilaterals' diagonals recovered and constrained (so the outer refinement
/// can neither cross nor split them: refinement splits only curve segments), then each diagonal chosen by
/// the exact MinMax swap decision (no near-180-degree angle in a stretched cell where the other diagonal
/// avoids it). The edges the recovery's swaps made outside the layer are handed back to the outer
/// criterion.

#include <array>
#include <cstddef>
#include <vector>

#include "domain/DomainTriangulation.h"
#include "layers/LayerPlan.h"
#include "triangulate/SwapCriterion.h"
#include "util/Progress.h"

namespace harley {

/// The layer's cells by their corners (each sorted ascending), sorted: they never change afterwards, since
/// constrained edges close them.
struct LayerCells {
  std::vector<std::array<VertexId, 3>> cells;
  bool contains(VertexId a, VertexId b, VertexId c) const;
};

struct LayerMeshResult {
  LayerCells cells;
  /// vertexOf[w][c][j]: the mesh vertex of wall w's column c at level j (level 0: the wall vertex).
  std::vector<std::vector<std::vector<VertexId>>> vertexOf;
  std::size_t pointsInserted = 0;
};

/// Inserts `plan` into `domain` (the plan made over this domain). Throws std::logic_error if a planned
/// point falls outside the domain or on a curve, which the plan's exact checks rule out. `observer` is
/// told of the points inserted and the cells' sides recovered (stage kLayerInsertStage, of their sum) and
/// polled for Cancel: OperationCancelled leaves `domain` valid but part-layered, so a caller that must keep
/// its domain gives a copy (pipeline::growBoundaryLayers does).
LayerMeshResult insertLayers(Domain& domain, const LayerPlan& plan, SwapCriterion outerCriterion,
                             ProgressObserver* observer = nullptr);

}  // namespace harley
