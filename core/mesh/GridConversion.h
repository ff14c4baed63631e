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

}  // namespace harley
