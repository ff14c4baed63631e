#pragma once
// The manual's Case 5: a mesh partitioned into 2^dim parts after Cases 2 and 3 (and, beyond the manual,
// after Cases 1 and 4 and on a grid read with -ig): the questions "Enter dimension of coloring:" and
// "Enter partitioning type:" (or their flags), the Fiedler values, the summary and the communication
// schedule on the screen, and the part file, the schedule file and a .vtu / .pvtu with the parts.
#include <functional>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "CommandLine.h"
#include "io/Grid.h"
#include "mesh/Mesh.h"
#include "partition/CommunicationGraph.h"
#include "partition/Partition.h"
#include "pipeline/Partition.h"
#include "solution/FlowState.h"

namespace harley::cli {

/// Parses one Case 5 option at `arg` (taking its value through `value`, which throws UsageError when it is
/// missing); false when `arg` is no Case 5 option. Throws UsageError for a bad value.
bool parsePartitionOption(const std::string& arg, const std::function<std::string(const char*)>& value,
                          CommandLine& cl);

/// A usage problem with the Case 5 flags (empty when there is none): options without -p, -ig with -p and
/// -i, a .pvtu output without -p.
std::string partitionMisuse(const CommandLine& cl);

bool wantsPvtu(const std::string& path);
/// True when the run partitions and -o names a .vtu or .pvtu: the partition writes that file itself (with the
/// parts), so the case must not write it first.
bool partitionWritesOutput(const CommandLine& cl);

/// The dimension and the type from the flags or the manual's two questions, and the other options from the
/// flags.
pipeline::PartitionRequest askPartitionRequest(const CommandLine& cl, std::istream& in, std::ostream& out);

/// The spectral type's "Fiedler Value = ..." lines (nothing for the other types).
void printFiedlerValues(const pipeline::PartitionRequest& request, const PartitionResult& result,
                        std::ostream& out);

/// What is partitioned and what a .vtu / .pvtu carries beside the cells.
struct PartitionSubject {
  const Grid* grid = nullptr;
  std::span<const Conserved> values;  ///< Case 4: U per grid point (may be empty)
  double gamma = kDefaultGamma;
  std::vector<double> cellMeasure;  ///< Case 4: the refinement measure per grid cell (may be empty)
  std::string measureName;
};

/// The values of per-triangle-slot data at the mesh's cells, in grid cell order (gridFromDomain's).
std::vector<double> inGridCellOrder(const Mesh& mesh, std::span<const double> perSlot);

/// Asks (or takes from the flags) the dimension and the type, partitions, prints, writes the files. The grid
/// file of -o (when it is not a .vtu or .pvtu) has already been written by the case.
int runPartitionCase(const CommandLine& cl, const PartitionSubject& subject, std::istream& in,
                     std::ostream& out);

/// Writes every -o of a grid read (-ig, or -i of an .su2 or .msh mesh) with its markers; the mesh of a
/// .vtu is rebuilt from the grid (domainFromGrid).
void writeReadGrid(const CommandLine& cl, const Grid& grid, const std::vector<Marker>& markers,
                   std::ostream& out);

/// -ig with -p and without -a: the grid read, partitioned and written to -o with its part files.
int runGridPartitionCase(const CommandLine& cl, std::istream& in, std::ostream& out);

}  // namespace harley::cli
