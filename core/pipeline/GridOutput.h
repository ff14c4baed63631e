#pragma once
/// \file GridOutput.h
/// The grid a meshing run writes, as `harley` and the studio's exports make it from a domain: a point cloud's
/// boundary is its convex hull, a domain's its curves (gridFromMesh / gridFromDomain, mesh/GridConversion.h).

#include <cstddef>
#include <vector>

#include "domain/DomainTriangulation.h"
#include "io/Grid.h"

namespace harley::pipeline {

struct GridOutcome {
  Grid grid;
  /// The mesh vertex of each grid point (for a domain with curves; empty for a point cloud), so per-vertex
  /// data such as a solution can be written in grid order.
  std::vector<VertexId> meshVertexOfGridPoint;
  /// Cells no walk across interior edges reaches from the first one (the manual's screen line).
  std::size_t unreachableCells = 0;
  /// One marker per grid curve (the domain's; a point cloud's hull is `curve_1`).
  std::vector<Marker> markers;
};

GridOutcome gridOf(const Domain& domain);

}  // namespace harley::pipeline
