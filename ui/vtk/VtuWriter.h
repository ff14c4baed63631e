#pragma once
/// \file VtuWriter.h
/// Writing a mesh as a VTK XML unstructured grid (.vtu) that ParaView and VTK's own reader open.

#include <string>

#include "mesh/Mesh.h"

namespace harley::vtkio {

/// Writes the mesh's cells with the cell-quality measures as cell data, through VTK's XML writer (binary,
/// zlib-compressed), atomically: to a temporary file in the same directory, renamed on success. Throws
/// OutputError naming the path.
void writeVtu(const std::string& path, const Mesh& mesh);

}  // namespace harley::vtkio
