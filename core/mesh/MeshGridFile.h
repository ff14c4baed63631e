#pragma once
/// \file MeshGridFile.h
/// The HARLEY grid file of a mesh written straight from its numbering (mesh/GridNumbering.h): the bytes
/// writeGridFile(path, gridFromNumbering(mesh, numbering)) writes, without the grid's points and edges in
/// memory (at 10^6 points, 64 MB less at the run's peak and the arrays' filling saved, issue 20 item 5).
/// The edges' records are made where they are formatted, on every thread (io/ParallelFormat.h).

#include <string>

#include "mesh/GridNumbering.h"

namespace harley {

/// Writes atomically; throws OutputError.
void writeGridFileOfMesh(const std::string& path, const Mesh& mesh, const GridNumbering& numbering);
/// The text writeGridFileOfMesh would write (for tests).
std::string formatGridOfMesh(const Mesh& mesh, const GridNumbering& numbering);

}  // namespace harley
