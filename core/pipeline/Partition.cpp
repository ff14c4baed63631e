#include "pipeline/Partition.h"

#include <cassert>
#include <iomanip>
#include <sstream>

#include "mesh/GridConversion.h"
#include "util/Errors.h"

namespace harley::pipeline {

std::optional<PartitionMethod> partitionMethodNamed(const std::string& v) {
  if (v == "1" || v == "coordinate") return PartitionMethod::CoordinateBisection;
  if (v == "2" || v == "cuthill-mckee") return PartitionMethod::CuthillMcKee;
  if (v == "3" || v == "spectral") return PartitionMethod::Spectral;
  if (v == "4" || v == "metis") return PartitionMethod::Metis;
  return std::nullopt;
}

const char* partitionMethodTitle(PartitionMethod method) {
  switch (method) {
    case PartitionMethod::CoordinateBisection:
      return "Coordinate bisection";
    case PartitionMethod::CuthillMcKee:
      return "Cuthill-McKee";
    case PartitionMethod::Spectral:
      return "Spectral";
    case PartitionMethod::Metis:
      return "METIS";
  }
  return "";
}

std::optional<std::string> partitionRefusal(std::size_t count, const PartitionRequest& request,
                                            const char* one, const char* many) {
  if (request.dimension < 0 || request.dimension > kMaxPartitionDimension)
    return "the dimension of coloring is a whole number from 0 to " + std::to_string(kMaxPartitionDimension) +
           ", not " + std::to_string(request.dimension);
  const std::uint64_t parts = std::uint64_t(1) << request.dimension;
  if (parts > count)
    return "cannot split " + std::to_string(count) + " " + (count == 1 ? one : many) + " into " +
           std::to_string(parts) + " parts (dimension of coloring " + std::to_string(request.dimension) + ")";
  return std::nullopt;
}

PartitionOptions partitionOptions(const PartitionRequest& request, ProgressObserver* observer,
                                  bool keepFiedlerVectors) {
  PartitionOptions options;
  options.dimension = request.dimension;
  options.method = request.method;
  options.balance = request.balance;
  options.refineCut = request.refineCut && request.method != PartitionMethod::Metis;
  options.axis = request.axis;
  options.cuthillMcKeeSplit = request.cuthillMcKeeSplit;
  options.metisScheme = request.metisScheme;
  options.spectralSolver = request.spectralSolver;
  options.tolerance = request.tolerance;
  options.keepFiedlerVectors = keepFiedlerVectors;
  options.progress = observer;
  return options;
}

PartitionOutcome partition(const Grid& grid, const PartitionRequest& request, ProgressObserver* observer,
                           bool keepFiedlerVectors) {
  if (const std::optional<std::string> why = partitionRefusal(grid.cellCount, request))
    throw ImpossibleRequest(*why);
  const PartitionOptions options = partitionOptions(request, observer, keepFiedlerVectors);
  PartitionOutcome outcome;
  outcome.result = partitionGrid(grid, options);
  outcome.communication = communicationGraph(gridCellCorners(grid), grid.points.size(), outcome.result.part,
                                             outcome.result.partCount);
  assert(
      checkSchedule(outcome.communication).empty());  // Misra-Gries: proper, at most max degree + 1 colours
  return outcome;
}

std::string partitionSummaryLine(const PartitionResult& r, const CommunicationGraph& comm, const char* unit) {
  std::ostringstream s;
  s << "Partition: " << r.partCount << " parts, cut " << r.cut << " edges, largest part "
    << r.largestPartCells << " " << unit << " (imbalance " << std::fixed << std::setprecision(4)
    << r.imbalance << std::defaultfloat << "), communication graph: " << comm.exchanges.size()
    << " pairs, max degree " << comm.maxDegree << ", colours " << comm.cycleCount;
  return s.str();
}

}  // namespace harley::pipeline
