// Fuzz target: the SU2 mesh reader (core/io/Su2File) and the grid made of what it reads
// (pipeline/SolverMeshInput); the checks are SolverMeshFuzz.h's.
#include <cstddef>
#include <cstdint>

#include "SolverMeshFuzz.h"
#include "io/Su2File.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return -1;
  return harley::fuzz::checkSolverMeshReader(
      std::string(reinterpret_cast<const char*>(data), size),
      [](const std::string& t) { return harley::parseSu2Text(t, "fuzz.su2"); },
      [](const harley::SolverMesh& m) { return harley::formatSu2(m); });
}
