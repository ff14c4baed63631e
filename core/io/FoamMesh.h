#pragma once
/// \file FoamMesh.h
/// The OpenFOAM polyMesh (`-o CASE/constant/polyMesh`, issue 18): OpenFOAM meshes are three-dimensional,
/// so the triangles are extruded one cell thick, from z = 0 to z = the mesh's shortest edge (a prism per
/// triangle, cell k from triangle k; point i at z = 0 and point N + i at the top). The files `points`,
/// `faces`, `owner`, `neighbour` and `boundary`, each with its FoamFile header: the internal faces first in
/// upper-triangular order (by owner, then neighbour), the owner the lower-numbered cell and every face's
/// normal (right-hand rule) out of its owner; then one patch per marker, named as the marker and typed from
/// its kind (wall -> wall, symmetry -> symmetryPlane when its edges lie on one straight line, else
/// symmetry, since OpenFOAM refuses a symmetryPlane that is not planar; any other -> patch), and last
/// `frontAndBack`, of type empty, the triangles at z = 0 and at the top, which makes the mesh
/// two-dimensional for OpenFOAM.

#include <string>

#include "io/SolverMesh.h"

namespace harley {

/// The patch name of the front and back faces.
inline constexpr const char* kFoamFrontAndBack = "frontAndBack";

/// The extrusion thickness writeFoamPolyMesh uses: the mesh's shortest edge (1 for a mesh without edges).
double foamThickness(const SolverMesh& mesh);

/// Writes the polyMesh folder `directory` (made, with its parents, when missing). Every file is written to
/// a temporary file first and all are renamed into place only when all are complete; on failure nothing
/// is left (folders this call made are removed). Throws OutputError naming the folder: a marker name that
/// is not an OpenFOAM word (one of ;{}()/\ or `frontAndBack`), two markers of one name, or a file that
/// cannot be written.
void writeFoamPolyMesh(const std::string& directory, const SolverMesh& mesh);

}  // namespace harley
