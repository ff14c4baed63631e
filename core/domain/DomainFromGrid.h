#pragma once
/// \file DomainFromGrid.h
/// Rebuilding a domain (mesh and curves) from a grid file: the grid's cells exactly as they are, its
/// vertices with their numbers, and the outside (holes, concavities, the box round the curves) filled by a
/// constrained triangulation of the boundary curves alone, so the result is a complete Mesh that can be
/// refined, smoothed and written again.

#include "domain/DomainTriangulation.h"
#include "io/Grid.h"

namespace harley {

/// Its markers are the defaults of its curve numbers (b_bc K: `curve_K`); the caller names them (a sidecar,
/// io/MarkerFile.h). The grid must satisfy the file rules (readGridFile checks them). Throws GeometryError
/// when its cells do not form a valid triangulation together with the outside.
Domain domainFromGrid(const Grid& grid);

}  // namespace harley
