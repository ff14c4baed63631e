#pragma once
// The check both solver-mesh fuzz targets run (Su2FileFuzz.cpp, MshFileFuzz.cpp): any text is read or
// refused with an InputError; a mesh that is read is written back in its format to text that reads back to
// the same mesh; turning it into a grid (what `harley -i FILE` does) succeeds or is refused with an
// InputError, and a grid made so rebuilds into a valid mesh or is refused with a GeometryError.
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

#include "domain/DomainFromGrid.h"
#include "io/SolverMeshRead.h"
#include "pipeline/SolverMeshInput.h"
#include "util/Errors.h"

namespace harley::fuzz {

[[noreturn]] inline void fail(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "SolverMeshFuzz: %s %s\n", what, detail.c_str());
  std::abort();
}

inline int checkSolverMeshReader(const std::string& text,
                                 const std::function<SolverMeshRead(const std::string&)>& parse,
                                 const std::function<std::string(const SolverMesh&)>& format) {
  SolverMeshRead read;
  try {
    read = parse(text);
  } catch (const InputError&) {
    return 0;  // refused with a message: fine
  }
  SolverMeshRead again;
  try {
    again = parse(format(read.mesh));
  } catch (const InputError& e) {
    fail("the writer's output is refused by the reader:", e.what());
  }
  const SolverMesh &a = read.mesh, &b = again.mesh;
  if (a.points != b.points || a.triangles != b.triangles || a.boundary != b.boundary ||
      a.markers.size() != b.markers.size())
    fail("the mesh differs after a write/read round trip");
  if (a.points.size() > 2000) return 0;  // keep each run short
  pipeline::GridRead grid;
  try {
    grid = pipeline::gridFromSolverMesh(read);
  } catch (const InputError&) {
    return 0;
  }
  if (grid.markers.size() != grid.grid.curveCount()) fail("a grid's markers are not one per curve");
  try {
    const Domain domain = domainFromGrid(grid.grid);
    std::string why;
    if (!domain.mesh.isValid(&why)) fail("domainFromGrid made an invalid mesh:", why);
  } catch (const GeometryError&) {
  }
  return 0;
}

}  // namespace harley::fuzz
