#include "GraphCase.h"

#include <ostream>

#include "CaseRunner.h"
#include "Output.h"
#include "PartitionCase.h"
#include "io/MetisGraphFile.h"
#include "partition/CutCommunication.h"
#include "partition/Partition.h"
#include "util/Errors.h"

namespace harley::cli {

std::string graphMisuse(const CommandLine& cl) {
  if (cl.inputGraph.empty()) return "";
  if (!cl.partition) return "--graph FILE.graph is for partitioning: give -p";
  if (!cl.inputPoints.empty() || !cl.inputGrid.empty() || cl.adapt || !cl.inputSolution.empty())
    return "--graph partitions the graph file alone: -i, -ig, -a and -is are for meshes";
  if (cl.balance) return "--balance weighs a mesh's cells; a graph's vertices weigh what its file says";
  if (cl.coordinateAxis)
    return "--coordinate-axis is for coordinate bisection, and a graph has no coordinates";
  if (cl.messageCost)
    return "--message-cost prices a mesh's communication schedule; a graph's run prints none";
  if (!cl.moreOutputs.empty()) return "with --graph, -o is given once: OUT, for the part file OUT.part.P";
  if (anyVtuOutput(cl) || wantsPvtu(cl.outputGrid))
    return "with --graph, -o OUT names the part file OUT.part.P; a .vtu needs a mesh";
  return "";
}

int runGraphPartitionCase(const CommandLine& cl, std::istream& in, std::ostream& out) {
  MetisGraph file = readMetisGraph(cl.inputGraph);
  const std::uint32_t n = static_cast<std::uint32_t>(file.weight.size());
  bool weighted = false;
  for (const std::uint32_t w : file.weight) weighted = weighted || w != 1;
  out << "Reading graph " << cl.inputGraph << ": " << n << (n == 1 ? " vertex, " : " vertices, ")
      << file.edges << (file.edges == 1 ? " edge" : " edges") << (weighted ? ", vertex weights" : "") << "\n";
  const pipeline::PartitionRequest request = askPartitionRequest(cl, in, out);
  if (request.method == PartitionMethod::CoordinateBisection)
    throw ImpossibleRequest(
        "coordinate bisection (type 1) sorts the cells by their centroids, and a graph has no coordinates: "
        "choose 2 (cuthill-mckee, which needs only the graph), 3 (spectral) or 4 (metis)");
  const std::uint32_t parts = 1u << request.dimension;
  if (const std::optional<std::string> why = pipeline::partitionRefusal(n, request, "vertex", "vertices"))
    throw ImpossibleRequest(*why);
  out << "number of partitions = " << parts << "\n" << std::flush;
  DualGraph graph;
  graph.offsets = std::move(file.offsets);
  graph.adjacency = std::move(file.adjacency);
  const PartitionResult result =
      partitionGraph(graph, file.weight, {}, pipeline::partitionOptions(request, nullptr));
  printFiedlerValues(request, result, out);
  const CommunicationGraph comm = cutCommunicationGraph(graph, result.part, result.partCount);
  // As gpmetis: FILE.graph.part.P beside the graph unless -o names another base.
  const std::string base = cl.outputGiven ? cl.outputGrid : cl.inputGraph;
  writePartFile(partFileName(base, parts), result.part);
  out << "Partitioning write complete\n";
  out << pipeline::partitionSummaryLine(result, comm, "vertices") << "\n";
  return kExitOk;
}

}  // namespace harley::cli
