#pragma once
/// \file GridConversion.h
/// From the engine's Mesh to the file's Grid: vertices renumbered with the boundary first, edges enumerated
/// and oriented, boundary edges listed curve by curve with the domain on their left.

#include <array>
#include <vector>

#include "io/Grid.h"
#include "mesh/Mesh.h"

namespace harley {

struct GridNumbering;

/// The grid of a mesh numbered as `numbering` says (mesh/GridNumbering.h). Throws std::logic_error if
/// the numbering's interior-edge counts are not the mesh's.
Grid gridFromNumbering(const Mesh& mesh, const GridNumbering& numbering);

/// Builds the grid of a triangulated point cloud: the convex hull becomes the one boundary curve (hull
/// vertices first, counter-clockwise, collinear hull points included), interior vertices follow in mesh
/// order. Boundary edges come first in the edge list, in boundary order; then interior edges.
Grid gridFromMesh(const Mesh& mesh);

/// Builds the grid of a domain bounded by curves: `curves[k]` lists curve k's vertices in boundary order
/// with the domain on the left (outer curve counter-clockwise, inner ones clockwise), the outer one last.
/// Vertices are numbered curve by curve, then the interior ones in mesh order (vertices of no cell are left
/// out); the boundary edges come
/// first, curve by curve in boundary order; cells are the mesh's cells (real, not outside) in slot order.
/// With `meshVertexOfGridPoint`, it receives the mesh vertex of each grid point (so per-vertex data such as a
/// solution can be written in grid order).
Grid gridFromDomain(const Mesh& mesh, const std::vector<std::vector<VertexId>>& curves,
                    std::vector<VertexId>* meshVertexOfGridPoint = nullptr);

/// Each grid cell's corners, counter-clockwise, from its edges (the cell on an edge's left sees it run
/// counter-clockwise). Throws GeometryError for a cell whose edges do not close a triangle. A whole Mesh is
/// rebuilt from a grid by domainFromGrid (domain/DomainFromGrid.h).
std::vector<std::array<VertexId, 3>> gridCellCorners(const Grid& grid);

}  // namespace harley
