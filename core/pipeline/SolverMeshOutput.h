#pragma once
/// \file SolverMeshOutput.h
/// The mesh the solver formats write (io/SolverMesh.h), made from the grid a run writes (GridOutput.h): the
/// grid's points in its numbering, its cells counter-clockwise in its order, its boundary edges curve by
/// curve in boundary order with their curve's marker. Exact: the same numbers as the HARLEY grid file.

#include <span>
#include <vector>

#include "io/Grid.h"
#include "io/Markers.h"
#include "io/SolverMesh.h"
#include "mesh/Mesh.h"
#include "pipeline/MeshFormats.h"

namespace harley::pipeline {

/// `markers` per curve (missing ones default). Throws GeometryError for a grid whose cells do not close.
SolverMesh solverMeshOf(const Grid& grid, std::span<const Marker> markers = {});

/// The solver mesh of what a format writes to `path`: solverMeshOf(grid, markers). Throws OutputError
/// naming the path when the output has no grid.
SolverMesh solverMeshOfOutput(const std::string& path, const MeshOutput& output);

/// The mesh vertex of each grid point: `given` when it has one entry per grid point (gridOf's
/// meshVertexOfGridPoint), else found by the points' coordinates, which are the mesh vertices' own (a mesh
/// never holds two vertices at one place). Throws std::logic_error for a grid point that is no mesh vertex.
std::vector<VertexId> meshVertexOfGridPoints(const Mesh& mesh, const Grid& grid,
                                             std::span<const VertexId> given);

}  // namespace harley::pipeline
