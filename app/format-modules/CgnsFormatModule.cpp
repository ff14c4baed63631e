// harley-formats-cgns.so: the CGNS mesh format for harley (common/FormatModule.h), the same code the studio
// links (harley_cgns), with libcgns and HDF5 behind it.
#include "common/FormatModule.h"
#include "pipeline/CgnsFormat.h"

extern "C" __attribute__((visibility("default"))) bool harley_format_module_add(
    harley::formatmodule::Tables* tables) {
  using namespace harley;
  if (tables->contractVersion != formatmodule::kContractVersion) return false;
  pipeline::addCgnsFormat(*tables->meshFormats);
  return true;
}
