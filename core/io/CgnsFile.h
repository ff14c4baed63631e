#pragma once
/// \file CgnsFile.h
/// The CGNS mesh file (`-o NAME.cgns`, issue 18), through the CGNS library (Debian's libcgns-dev, HDF5
/// files): one base (cell dimension 2, physical dimension 2) named `Base`, one unstructured zone `Zone` of
/// size [points, triangles, 0], CoordinateX and CoordinateY, a TRI_3 section `Triangles` (elements 1..T),
/// then one BAR_2 section per marker named as the marker (its boundary edges, numbered on from T + 1, as
/// SU2 reads them), and under ZoneBC one BC_t per marker named as the marker, typed from its kind, with
/// GridLocation EdgeCenter and the point list of its BAR_2 element numbers. A solution is a FlowSolution at
/// Vertex with Density, MomentumX, MomentumY and EnergyStagnationDensity (the SIDS names).

#include <span>
#include <string>
#include <vector>

#include "io/Solution.h"
#include "io/SolverMesh.h"

namespace harley {

/// CGNS node names have at most 32 characters.
inline constexpr std::size_t kCgnsNameLength = 32;

/// Writes `mesh` (and `solution`, U per point, when not empty) atomically. Throws OutputError naming the
/// path: a marker name CGNS cannot hold (longer than 32 characters, with a `/`, `Triangles`, which the
/// triangle section has, or the name of another marker), a solution of the wrong size, or a failure the
/// library reports.
void writeCgnsFile(const std::string& path, const SolverMesh& mesh, std::span<const Conserved> solution = {});

struct CgnsContents {
  SolverMesh mesh;
  std::vector<Conserved> solution;  ///< empty when the file has none
};

/// Reads a file as writeCgnsFile writes it (one base, one unstructured zone, a TRI_3 section, BAR_2
/// sections, each with a BC_t of the same name at EdgeCenter listing exactly its elements). Throws
/// InputError naming the file for anything else.
CgnsContents readCgnsFile(const std::string& path);

}  // namespace harley
