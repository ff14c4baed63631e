#pragma once
/// \file SolverMeshInput.h
/// A mesh made elsewhere (an .su2 or .msh file, io/Su2File.h, io/GmshFile.h) as a HARLEY grid, so it can
/// be adapted, partitioned, refined or written again as `-ig` reads a grid: its triangles turned
/// counter-clockwise, points no triangle uses dropped, each marker's edges oriented with the domain on the
/// left and chained into closed curves in boundary order (a curve per chain: a marker of one chain keeps
/// its name, a marker of several gives NAME, NAME_2, ...), the outer curve last, the curves' points first
/// in chain order and then the others in file order, as the grid file has them.

#include <string>
#include <vector>

#include "io/Grid.h"
#include "io/Markers.h"
#include "io/SolverMeshRead.h"

namespace harley::pipeline {

struct GridRead {
  Grid grid;
  std::vector<Marker> markers;  ///< one per grid curve
};

/// Throws InputError naming the file and the line of the element or marker at fault: a triangle with no
/// area, an edge shared by more than two triangles or twice in one direction (overlapping triangles), a
/// marker edge that is not on the mesh's boundary or is listed twice, a boundary edge in no marker, a
/// marker whose edges do not close (its chain runs into another marker's edges), a boundary that touches
/// itself, not exactly one outer boundary.
GridRead gridFromSolverMesh(const SolverMeshRead& read);

/// Reads an .su2 or .msh file (by extension, case-insensitive) as a grid. Throws InputError as the
/// readers and gridFromSolverMesh do, and for a name with neither extension.
GridRead readSolverMeshGrid(const std::string& path);
/// True when `path` names a mesh this reads (.su2, .msh).
bool isSolverMeshPath(const std::string& path);

}  // namespace harley::pipeline
