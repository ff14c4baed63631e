#pragma once
/// \file MetisGraphFile.h
/// The METIS/Chaco graph format (`.graph`, METIS 5 manual section 4.1.1), read for `harley --graph`: a
/// header "n m [fmt [ncon]]", then one line per vertex (1-based) listing its neighbours, each edge from both
/// ends; lines starting with '%' are comments, and an empty line is a vertex without neighbours. fmt's digits
/// say what a vertex line holds before and among its neighbours: vertex sizes (hundreds), vertex weights
/// (tens), edge weights (units). Only one weight per vertex (ncon 1) is read, and no edge weights: the
/// partitioners balance vertex weights and count cut edges. Vertex sizes are read and ignored (they weigh
/// only in METIS's communication-volume objective, which no type here uses).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace harley {

/// A graph as read: compressed rows with 0-based ids, each row ascending, every edge stored from both ends
/// (the form of partition/DualGraph), and one weight (>= 1) per vertex (all 1 when the file gives none).
struct MetisGraph {
  std::vector<std::uint32_t> offsets{0};
  std::vector<std::uint32_t> adjacency;
  std::vector<std::uint32_t> weight;
  /// The header's edge count (each edge once).
  std::uint64_t edges = 0;
};

/// Parses a .graph file's text; `name` is the file name in messages. Throws InputError "NAME:LINE: ..." for
/// a bad header, a number that is not a whole number in range, a neighbour out of 1..n, a vertex listed as
/// its own neighbour or twice, an edge given from one end only (the line of the end that lists it), fewer or
/// more vertex lines than the header's n, or a total that is not twice the header's m.
MetisGraph parseMetisGraph(std::string_view text, const std::string& name);

/// Reads and parses a file (InputError "FILE: cannot ..." when it cannot be read).
MetisGraph readMetisGraph(const std::string& path);

}  // namespace harley
