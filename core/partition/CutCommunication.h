#pragma once
/// \file CutCommunication.h
/// The communication graph of a partition of a graph without a mesh (`harley --graph`): two parts exchange
/// when an edge joins them, and the length of their message is the number of such edges (a mesh's
/// communication graph, CommunicationGraph.h, counts the mesh vertices two parts share instead, which a bare
/// graph does not have). Coloured by the same Misra-Gries scheduling.

#include <cstdint>
#include <span>

#include "partition/CommunicationGraph.h"
#include "partition/DualGraph.h"

namespace harley {

/// The exchanges between parts joined by an edge of `graph` (part[v] < partCount for every vertex), each
/// with the number of edges between the two parts, coloured (colourExchanges).
CommunicationGraph cutCommunicationGraph(const DualGraph& graph, std::span<const std::uint32_t> part,
                                         std::uint32_t partCount);

}  // namespace harley
