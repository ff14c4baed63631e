#pragma once
/// \file MeditFile.h
/// Medit's mesh file (`.mesh`, ASCII, as MMG and refine read it), for a 2-D triangle mesh:
///
///     MeshVersionFormatted 2
///     Dimension 2
///     Vertices n     then n lines "x y ref" (ref: the curve number of a boundary point, 0 inside)
///     Edges b        then b lines "i j ref" (ref: the curve number, 1-based: the marker's index + 1)
///     Triangles t    then t lines "i j k 1" (counter-clockwise)
///     End
///
/// Points are numbered from 1. A solution goes beside it in a `.sol` file: `SolAtVertices`, n, then
/// "4 1 1 1 1" (four scalars per point: the conserved rho, rho u, rho v, E of the HARLEY solution file) and
/// one line of four values per point, in the mesh's order.

#include <span>
#include <string>

#include "io/Solution.h"
#include "io/SolverMesh.h"

namespace harley {

std::string formatMedit(const SolverMesh& mesh);
/// Writes atomically. Throws OutputError.
void writeMeditFile(const std::string& path, const SolverMesh& mesh);

/// The `.sol` of `values` (one per mesh point).
std::string formatMeditSolution(std::span<const Conserved> values);
void writeMeditSolution(const std::string& path, std::span<const Conserved> values);

/// `path` with its `.mesh` extension replaced by `.sol` (appended when there is none).
std::string meditSolutionPath(const std::string& meshPath);

}  // namespace harley
