// Fuzz target: the Gmsh .msh reader (core/io/GmshFile), both versions, and the grid made of what it reads
// (pipeline/SolverMeshInput); a file is written back in the version it came in. The checks are
// SolverMeshFuzz.h's.
#include <cstddef>
#include <cstdint>

#include "SolverMeshFuzz.h"
#include "io/GmshFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return -1;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const harley::MshVersion version =
      text.find("\n4.1 ") != std::string::npos ? harley::MshVersion::V41 : harley::MshVersion::V22;
  return harley::fuzz::checkSolverMeshReader(
      text, [](const std::string& t) { return harley::parseMshText(t, "fuzz.msh"); },
      [version](const harley::SolverMesh& m) { return harley::formatMsh(m, version); });
}
