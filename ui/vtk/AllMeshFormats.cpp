// vtkio::allMeshFormats (vtk/VtkFormats.h), apart from the .vtu format: harley's VTK module
// (app/format-modules) links VtkFormats.cpp and so neither CGNS nor the engine's registry.
#include "pipeline/CgnsFormat.h"
#include "vtk/VtkFormats.h"

namespace harley::vtkio {

pipeline::MeshFormatRegistry allMeshFormats() {
  pipeline::MeshFormatRegistry r = pipeline::coreMeshFormatsWithCgns();
  addVtkMeshFormats(r);
  return r;
}

}  // namespace harley::vtkio
