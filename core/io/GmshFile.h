#pragma once
/// \file GmshFile.h
/// Gmsh's mesh file (`.msh`, ASCII), versions 4.1 (Gmsh's default) and 2.2 (the legacy one many codes
/// read), for a 2-D triangle mesh and its boundary markers.
///
/// Written: `$MeshFormat`; `$PhysicalNames` with one physical curve per marker (dimension 1, tag K =
/// marker K from 1, its name) and the physical surface `domain` (dimension 2, tag 1). In 4.1, `$Entities`
/// with one curve entity per marker (tag K, physical tag K, its bounding box) and one surface (tag 1,
/// physical tag 1, bounded by every curve), then `$Nodes` and `$Elements` by entity: each boundary point on
/// the curve of its first edge, the others on the surface; node tags are the points' numbers from 1, line
/// elements (type 1) curve by curve, then the triangles (type 2). In 2.2, `$Nodes` and `$Elements` with two
/// tags per element, physical then elementary (the same numbers).
///
/// Read: both versions (2.x as 2.2); the points in increasing node-tag order; triangles (type 2) and lines
/// (type 1); points (type 15) ignored; lines grouped into markers by their physical curve (by their
/// elementary curve when they have none), in increasing tag order, named by `$PhysicalNames` (white space in
/// a name becomes '_') or `curve_K`.

#include <string>

#include "io/SolverMesh.h"
#include "io/SolverMeshRead.h"

namespace harley {

enum class MshVersion { V41, V22 };

std::string formatMsh(const SolverMesh& mesh, MshVersion version);
/// Writes atomically. Throws OutputError.
void writeMshFile(const std::string& path, const SolverMesh& mesh, MshVersion version);

/// Reads a .msh file of either version. Throws InputError ("FILE:LINE: what") for a binary file, a version
/// other than 2.x or 4.1, a count the section does not hold, a node tag used but not defined, an element
/// that is neither a triangle, a line nor a point (the message names its type), a point off the plane z = 0,
/// a missing `$Nodes` or `$Elements` or an unterminated section.
SolverMeshRead parseMshText(const std::string& text, const std::string& name);
SolverMeshRead readMshFile(const std::string& path);

}  // namespace harley
