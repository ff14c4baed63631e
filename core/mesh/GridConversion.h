#pragma once
/// \file GridConversion.h
/// From the engine's Mesh to the file's Grid: vertices renumbered with the boundary first, edges enumerated
/// and oriented, boundary edges listed curve by curve with the domain on their left.

#include "io/Grid.h"
#include "mesh/Mesh.h"

namespace harley {

/// Builds the grid of a triangulated point cloud: the convex hull becomes the one boundary curve (hull
/// vertices first, counter-clockwise, collinear hull points included), interior vertices follow in mesh
/// order. Boundary edges come first in the edge list, in boundary order; then interior edges.
Grid gridFromMesh(const Mesh& mesh);

/// Builds the grid of a domain bounded by curves: `curves[k]` lists curve k's vertices in boundary order
/// with the domain on the left (outer curve counter-clockwise, inner ones clockwise), the outer one last.
/// Vertices are numbered curve by curve, then the interior ones in mesh order (vertices of no cell are left
/// out); the boundary edges come
/// first, curve by curve in boundary order; cells are the mesh's cells (real, not outside) in slot order.
Grid gridFromDomain(const Mesh& mesh, const std::vector<std::vector<VertexId>>& curves);

/// Rebuilds a Mesh from a grid (as read from a file): the grid's vertices keep their numbers, its cells
/// become the real triangles (in cell order), and a ghost triangle is put outside each boundary edge. This
/// version accepts grids whose boundary is one convex curve (what a point-cloud triangulation writes); a
/// grid with holes or a concave boundary gives a GeometryError saying so. The grid must already satisfy
/// the file rules (readGridFile checks them).
Mesh meshFromGrid(const Grid& grid);

}  // namespace harley
