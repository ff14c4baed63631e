#pragma once
// `harley --graph FILE.graph -p ...`: a METIS/Chaco graph partitioned as Case 5 partitions a mesh's cells,
// its parts written to OUT.part.P as gpmetis writes them.
#include <iosfwd>
#include <string>

#include "CommandLine.h"

namespace harley::cli {

/// A usage problem with --graph (empty when there is none): no -p, a mesh input beside it, an option that
/// weighs or places a mesh's cells, a .vtu output.
std::string graphMisuse(const CommandLine& cl);

/// Reads the graph, asks (or takes from the flags) the dimension and the type, partitions, writes the part
/// file and prints the summary line. Coordinate bisection is refused: a graph has no coordinates.
int runGraphPartitionCase(const CommandLine& cl, std::istream& in, std::ostream& out);

}  // namespace harley::cli
