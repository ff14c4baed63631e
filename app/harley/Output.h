#pragma once
// Writing the result: a HARLEY grid, or a .vtu when the name ends so (and VTK is built in).
#include <iosfwd>
#include <string>

#include "io/Grid.h"
#include "mesh/Mesh.h"
#include "refine/Refinement.h"

namespace harley::cli {

/// A real as the screen output prints it (16 significant digits).
std::string real(double v);
/// "Just made another pass  points  cells  worst" (or "the final pass"), flushed.
void printPass(std::ostream& out, const RefinementPass& p);

bool wantsVtu(const std::string& path);
/// Writes `grid` (or the mesh as .vtu) atomically; throws OutputError.
void writeMeshOutput(const std::string& path, const Mesh& mesh, const Grid& grid);

}  // namespace harley::cli
