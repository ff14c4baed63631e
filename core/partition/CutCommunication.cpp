#include "partition/CutCommunication.h"

#include <algorithm>
#include <map>
#include <utility>

namespace harley {

CommunicationGraph cutCommunicationGraph(const DualGraph& graph, std::span<const std::uint32_t> part,
                                         std::uint32_t partCount) {
  // Ordered by (a, b): the exchanges come out in the order colourExchanges' tie-breaks expect of a mesh's.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> between;
  for (std::uint32_t v = 0; v < graph.vertexCount(); ++v)
    for (const std::uint32_t u : graph.neighbours(v))
      if (u > v && part[u] != part[v]) ++between[std::minmax(part[u], part[v])];
  CommunicationGraph g;
  g.partCount = partCount;
  g.degree.assign(partCount, 0);
  for (const auto& [pair, edges] : between) {
    Exchange e;
    e.a = pair.first;
    e.b = pair.second;
    e.sharedVertices = edges;
    g.exchanges.push_back(e);
    ++g.degree[e.a];
    ++g.degree[e.b];
  }
  g.maxDegree = g.degree.empty() ? 0 : *std::max_element(g.degree.begin(), g.degree.end());
  colourExchanges(g);
  return g;
}

}  // namespace harley
