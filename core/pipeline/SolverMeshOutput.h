#pragma once
/// \file SolverMeshOutput.h
/// The solver formats' mesh (io/SolverMesh.h) made from a run's grid: the points in grid numbering, one
/// counter-clockwise triangle per grid cell in cell order (gridCellCorners), and the boundary edges curve by
/// curve in boundary order with the domain on their left, marker = curve index. A point cloud's grid has
/// one curve, its hull.

#include <span>

#include "io/Grid.h"
#include "io/Markers.h"
#include "io/SolverMesh.h"

namespace harley::pipeline {

/// The solver mesh of `grid` with `markers` (grown with the default `curve_K` ones, or cut, to the grid's
/// curves). Throws GeometryError for a grid cell that is not a triangle (a grid the engine never makes).
SolverMesh solverMeshOf(const Grid& grid, std::span<const Marker> markers = {});

}  // namespace harley::pipeline
