#pragma once
/// \file SolverMeshText.h
/// What the solver-format writers share: a real in its shortest exact form, and the checks a SolverMesh
/// must pass before anything is written.

#include <string>

#include "io/AtomicFile.h"
#include "io/SolverMesh.h"

namespace harley {

/// The shortest text that strtod reads back as exactly `value` ("0.5", "1e-07", "0.10000000000000001"
/// only when needed).
void writeShortestReal(TextWriter& out, double value);

/// Throws std::invalid_argument when a triangle or boundary edge names a point or marker the mesh does not
/// have (a writer's caller's mistake, never a user's).
void checkSolverMesh(const SolverMesh& mesh);

}  // namespace harley
