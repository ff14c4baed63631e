// harley-formats-vtk.so: VTK's formats for harley (common/FormatModule.h), the same code the studio links
// (harley_vtk): the .vtu mesh, the .vtu/.vtk point-data solutions, and the partitioned .vtu and .pvtu.
#include "common/FormatModule.h"
#include "vtk/VtkFormats.h"
#include "vtk/VtkSolutionFormats.h"

extern "C" __attribute__((visibility("default"))) bool harley_format_module_add(
    harley::formatmodule::Tables* tables) {
  using namespace harley;
  if (tables->contractVersion != formatmodule::kContractVersion) return false;
  vtkio::addVtkMeshFormats(*tables->meshFormats);
  vtkio::addVtkSolutionFormats(*tables->solutionFormats);
  tables->writePartitionedVtu = &vtkio::writePartitionedVtu;
  tables->writePvtu = &vtkio::writePvtu;
  return true;
}
