#pragma once
/// \file GridOutput.h
/// The grid a meshing run writes, as `harley` and the studio's exports make it from a domain: a point cloud's
/// boundary is its convex hull, a domain's its curves (gridFromMesh / gridFromDomain, mesh/GridConversion.h).

#include <cstddef>
#include <vector>

#include "domain/DomainTriangulation.h"
#include "io/Grid.h"
#include "mesh/GridNumbering.h"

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

/// The grid's numbering alone (mesh/GridNumbering.h), for a run whose outputs all write from it
/// (MeshFormat::writesFromNumbering: the HARLEY grid, straight from the mesh): the counts the screen
/// prints, and what the writer needs, without the grid's points and edges.
struct GridNumberingOutcome {
  GridNumbering numbering;
  std::size_t unreachableCells = 0;
  std::vector<Marker> markers;
};

GridNumberingOutcome gridNumberingOf(const Domain& domain);

}  // namespace harley::pipeline
