#pragma once
/// \file SolverMeshOutput.h
/// The solver formats' mesh (io/SolverMesh.h) made from a run's grid: the points in grid numbering, one
/// counter-clockwise triangle per grid cell in cell order, and the boundary edges curve by curve in boundary
/// order with the domain on their left, marker = curve index. A point cloud's grid has one curve, its hull.

#include <span>
#include <vector>

#include "io/Grid.h"
#include "io/Markers.h"
#include "io/Solution.h"
#include "io/SolverMesh.h"
#include "pipeline/GridOutput.h"
#include "util/Ids.h"

namespace harley::pipeline {

/// The solver mesh of `grid` with `markers` (grown with the default `curve_K` ones, or cut, to the grid's
/// curves). Throws std::logic_error for a grid whose cells are not triangles (a grid the engine never makes).
SolverMesh solverMeshOf(const Grid& grid, std::vector<Marker> markers = {});

/// The solver mesh of a domain's grid (gridOf(domain)), every curve with its default marker.
SolverMesh solverMeshOf(const Domain& domain, const GridOutcome& grid);

/// U at each grid point, from U per mesh vertex id and the mesh vertex of each grid point.
std::vector<Conserved> valuesAtGridPoints(std::span<const Conserved> perMeshVertex,
                                          std::span<const VertexId> meshVertexOfGridPoint);

}  // namespace harley::pipeline
