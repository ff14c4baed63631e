#pragma once
/// \file Partition.h
/// Partitioning as every caller runs it (manual Case 5: `harley -p`, the studio's Partition panel, its
/// console and command files): the request checked, the grid's cells split, and the processors'
/// communication graph with its schedule. The caller prints or shows the outcome; the summary line is
/// made here once.

#include <optional>
#include <string>

#include "io/Grid.h"
#include "partition/CommunicationGraph.h"
#include "partition/Partition.h"
#include "util/Progress.h"

namespace harley::pipeline {

/// What the user asks of a partitioning.
struct PartitionRequest {
  int dimension = 2;  ///< 2^dimension parts, 0..kMaxPartitionDimension
  PartitionMethod method = PartitionMethod::CoordinateBisection;
  PartitionBalance balance = PartitionBalance::Cells;
  bool refineCut = false;  ///< ignored by METIS, which refines its own cuts
  /// The method's own choices (--coordinate-axis, --cm-split, --metis-scheme): each is used by its method
  /// only.
  CoordinateAxis axis = CoordinateAxis::Alternate;
  CuthillMcKeeSplit cuthillMcKeeSplit = CuthillMcKeeSplit::Median;
  MetisScheme metisScheme = MetisScheme::RecursiveBisection;
  SpectralSolver spectralSolver = SpectralSolver::Multilevel;  ///< --spectral multilevel|exact
  double tolerance = PartitionOptions{}.tolerance;             ///< --imbalance: the parts' allowed excess
  bool operator==(const PartitionRequest&) const = default;
};

struct PartitionOutcome {
  /// Parts in grid cell order, the bisections (with their Fiedler vectors when asked), cut and balance.
  PartitionResult result;
  CommunicationGraph communication;
};

/// The method as the CLI and the commands name it: 1|coordinate, 2|cuthill-mckee, 3|spectral, 4|metis.
std::optional<PartitionMethod> partitionMethodNamed(const std::string& name);
/// The method's title ("Spectral"), as the manual's menu of types lists it.
const char* partitionMethodTitle(PartitionMethod method);

/// Why `request` cannot split `count` cells (or a graph's vertices: `one` and `many` name the unit) into
/// its parts (a dimension outside 0..12, more parts than there are), or nothing when it can. The text is
/// the one partition() throws.
std::optional<std::string> partitionRefusal(std::size_t count, const PartitionRequest& request,
                                            const char* one = "cell", const char* many = "cells");

/// The engine's options for `request` (what partition() runs; a graph's partitioning too).
PartitionOptions partitionOptions(const PartitionRequest& request, ProgressObserver* observer,
                                  bool keepFiedlerVectors = false);

/// Partitions the grid's cells and builds the communication graph and its schedule. Throws
/// ImpossibleRequest with partitionRefusal's text, OperationCancelled when the observer asks.
PartitionOutcome partition(const Grid& grid, const PartitionRequest& request, ProgressObserver* observer,
                           bool keepFiedlerVectors = false);

/// "Partition: P parts, cut C edges, largest part L cells (imbalance 1.0000), communication graph: E pairs,
/// max degree D, colours K", the line `harley -p` prints after the files (without a newline); a graph's
/// says "vertices" for `unit`.
std::string partitionSummaryLine(const PartitionResult& result, const CommunicationGraph& communication,
                                 const char* unit = "cells");

}  // namespace harley::pipeline
