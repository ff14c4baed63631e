#pragma once
/// \file CellCorners.h
/// Which corner each cell of a mesh starts at, kept across a grid file. A grid stores edges, so a cell read
/// back starts at a corner of the reader's choosing; refinement computes a cell's Steiner point from its
/// corners in their order, so a cell turned round gives a point one rounding away and the meshes part from
/// there. The autosave writes each cell's corners (as grid points) beside its grid, and the recovery turns
/// the cells it reads back to start where they did, so a restored mesh refines exactly as the saved one.

#include <QString>
#include <array>
#include <cstdint>
#include <vector>

#include "mesh/Mesh.h"

namespace harley::ui {

using CellCorners = std::vector<std::array<std::uint32_t, 3>>;

/// Each cell of `mesh` in slot order: its corners v[0], v[1], v[2] as grid points (`meshVertexOfGridPoint`
/// as gridFromDomain gives it).
CellCorners cellCornersAsGridPoints(const Mesh& mesh, const std::vector<VertexId>& meshVertexOfGridPoint);

/// Writes them to `path` (binary: the count, then three 32-bit numbers per cell); the error, or empty.
QString writeCellCorners(const QString& path, const CellCorners& corners);
/// Reads what writeCellCorners wrote; empty when the file is missing or malformed.
CellCorners readCellCorners(const QString& path);

/// Turns each cell of `mesh` (read from the grid: mesh vertex i is grid point i) to start at the corner
/// `corners` lists first for its three corners. Cells it does not list stay as they are.
void turnCellsToCorners(Mesh& mesh, const CellCorners& corners);

}  // namespace harley::ui
