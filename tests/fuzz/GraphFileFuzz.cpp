// Fuzz target: the METIS/Chaco .graph reader (core/io/MetisGraphFile). Any text is either read or rejected
// with an InputError; a graph that is read is what the partitioners need (rows ascending, no self-loops or
// repeats, every edge from both ends, as many as the header's m, weights >= 1), and a small one is
// partitioned into two parts by Cuthill-McKee with cut refinement, every vertex in part 0 or 1.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "io/MetisGraphFile.h"
#include "partition/Partition.h"
#include "util/Errors.h"

namespace {

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "GraphFileFuzz: %s\n", what);
  std::abort();
}

void check(const harley::MetisGraph& g) {
  const std::size_t n = g.weight.size();
  if (g.offsets.size() != n + 1 || g.offsets.front() != 0 || g.offsets.back() != g.adjacency.size())
    fail("rows do not match the vertices");
  if (g.adjacency.size() != 2 * g.edges) fail("edge count differs from the header's");
  for (std::size_t v = 0; v < n; ++v) {
    if (g.weight[v] == 0) fail("a zero weight");
    for (std::uint32_t k = g.offsets[v]; k < g.offsets[v + 1]; ++k) {
      const std::uint32_t u = g.adjacency[k];
      if (u >= n || u == v) fail("a neighbour out of range or a self-loop");
      if (k > g.offsets[v] && g.adjacency[k - 1] >= u) fail("a row not strictly ascending");
      if (!std::binary_search(g.adjacency.begin() + g.offsets[u], g.adjacency.begin() + g.offsets[u + 1],
                              static_cast<std::uint32_t>(v)))
        fail("an edge from one end only");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return -1;
  const std::string text(reinterpret_cast<const char*>(data), size);
  harley::MetisGraph g;
  try {
    g = harley::parseMetisGraph(text, "fuzz.graph");
  } catch (const harley::InputError&) {
    return 0;  // rejected with a message: fine
  }
  check(g);
  if (g.weight.size() >= 2 && g.weight.size() <= 2000) {
    harley::DualGraph graph;
    graph.offsets = g.offsets;
    graph.adjacency = g.adjacency;
    harley::PartitionOptions options;
    options.dimension = 1;
    options.method = harley::PartitionMethod::CuthillMcKee;
    options.refineCut = true;
    const harley::PartitionResult r = harley::partitionGraph(graph, g.weight, {}, options);
    if (r.part.size() != g.weight.size()) fail("a part per vertex");
    for (const std::uint32_t p : r.part)
      if (p > 1) fail("a part out of range");
  }
  return 0;
}
