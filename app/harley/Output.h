#pragma once
// Writing the result: a HARLEY grid, or a .vtu when the name ends so (and VTK is built in).
#include <string>

#include "io/Grid.h"
#include "mesh/Mesh.h"

namespace harley::cli {

bool wantsVtu(const std::string& path);
/// Writes `grid` (or the mesh as .vtu) atomically; throws OutputError.
void writeMeshOutput(const std::string& path, const Mesh& mesh, const Grid& grid);

}  // namespace harley::cli
