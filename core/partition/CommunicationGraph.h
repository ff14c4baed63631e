#pragma once
/// \file CommunicationGraph.h
/// The processors' data exchange after partitioning (manual 2.2): the communication graph has the parts as
/// vertices, two parts joined when they share a mesh vertex, the message length of a pair being the number
/// of vertices they share. Its edges are coloured (Misra and Gries: at most max degree + 1 colours, Vizing's
/// bound) so that no part has two exchanges in one cycle; colour k is communication cycle k + 1.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "mesh/Mesh.h"

namespace harley {

/// One bidirectional exchange: parts a < b, the vertices they share, and its cycle (0-based colour).
struct Exchange {
  std::uint32_t a = 0, b = 0;
  std::uint32_t sharedVertices = 0;
  std::uint32_t cycle = 0;
};

struct CommunicationGraph {
  std::uint32_t partCount = 0;
  /// Sorted by cycle, then a, then b.
  std::vector<Exchange> exchanges;
  /// Exchanges of each part.
  std::vector<std::uint32_t> degree;
  std::uint32_t maxDegree = 0;
  /// Number of cycles (colours) used.
  std::uint32_t cycleCount = 0;
};

/// Builds and colours the communication graph of a partition of cells given by their corners (grid vertex
/// ids below vertexCount) and their parts (below partCount).
CommunicationGraph communicationGraph(std::span<const std::array<VertexId, 3>> corners,
                                      std::size_t vertexCount, std::span<const std::uint32_t> part,
                                      std::uint32_t partCount);

/// Misra and Gries' edge colouring of the exchanges (their cycle fields are overwritten): a proper colouring
/// with at most maxDegree + 1 colours; then sorts them by cycle. Used by communicationGraph.
void colourExchanges(CommunicationGraph& graph);

/// Empty when every exchange has a cycle below cycleCount, no part has two exchanges in one cycle and
/// cycleCount <= maxDegree + 1; otherwise what is wrong.
std::string checkSchedule(const CommunicationGraph& graph);

/// The manual's cost model, cost = sum over messages of (alpha + beta m). The cycles run one after another
/// and the exchanges of a cycle at the same time, so a cycle costs alpha + beta m for its longest message m
/// and the whole exchange the sum over the cycles.
struct CommunicationCost {
  std::vector<double> perCycle;
  double total = 0.0;
};
CommunicationCost communicationCost(const CommunicationGraph& graph, double alpha, double beta);

/// `base`.part.P and `base`.comm.P (formats.md section 4; docs/formats.md).
std::string partFileName(const std::string& base, std::uint32_t parts);
std::string scheduleFileName(const std::string& base, std::uint32_t parts);

/// The part file: one line per cell, its part 0..P-1, in grid cell order (METIS's .part convention).
/// Atomic; throws OutputError.
void writePartFile(const std::string& path, std::span<const std::uint32_t> part);

/// The schedule: one line per exchange, "cycle part_a part_b shared_vertices", cycles from 1, parts 0-based
/// as in the part file, sorted by cycle then parts. Atomic; throws OutputError.
void writeScheduleFile(const std::string& path, const CommunicationGraph& graph);

}  // namespace harley
