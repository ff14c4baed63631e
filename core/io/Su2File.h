#pragma once
/// \file Su2File.h
/// SU2's native mesh file (`.su2`, ASCII; su2code.github.io docs_v7 "Mesh File"), for a 2-D triangle mesh:
///
///     NDIME= 2
///     NELEM= m          then m lines "5 i j k" (VTK's triangle, 0-based points, counter-clockwise)
///     NPOIN= n          then n lines "x y" (shortest exact reals)
///     NMARK= b          then per marker "MARKER_TAG= name", "MARKER_ELEMS= e" and e lines "3 i j"
///
/// The reader takes the sections in any order, `%` comments, a legacy index after a point or an element,
/// and `NPOIN= n m` (the second number ignored); it refuses anything but triangles and lines.

#include <cstddef>
#include <string>
#include <vector>

#include "io/SolverMesh.h"
#include "io/SolverMeshRead.h"

namespace harley {

/// The text of `mesh` as an .su2 file (markers in order, each with its edges in order).
std::string formatSu2(const SolverMesh& mesh);
/// Writes it atomically. Throws OutputError.
void writeSu2File(const std::string& path, const SolverMesh& mesh);

/// Reads an .su2 file: triangles as given (their orientation is the caller's to check), boundary edges in
/// file order grouped by marker. Throws InputError ("FILE:LINE: what") for a missing or repeated section,
/// a count the lines do not match, a point index out of range, an element that is not a triangle (or, in a
/// marker, not a line; the message names its type), NDIME other than 2, a non-finite coordinate.
SolverMeshRead parseSu2Text(const std::string& text, const std::string& name);
SolverMeshRead readSu2File(const std::string& path);

}  // namespace harley
