#pragma once
/// \file Partition.h
/// Mesh partitioning (manual 1.3.5 and 2.2, Case 5): the cells split into 2^dim parts of equal load with
/// short interfaces. One recursive bisection driver with three bisection policies (coordinate bisection,
/// Cuthill-McKee, spectral), an optional cut refinement after each bisection, and METIS 5.1 as a fourth
/// method. The communication graph and its schedule are in CommunicationGraph.h.

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "geometry/Point.h"
#include "io/Grid.h"
#include "partition/DualGraph.h"
#include "util/Progress.h"

namespace harley {

/// The partitioning types of the manual's menu, numbered as it numbers them (METIS is ours).
enum class PartitionMethod {
  CoordinateBisection = 1,
  CuthillMcKee = 2,
  Spectral = 3,
  Metis = 4,
};

/// Which coordinate coordinate bisection sorts the centroids by.
enum class CoordinateAxis {
  /// x at even levels of the recursion (the whole mesh first), y at odd ones: the manual's rule.
  Alternate,
  /// Across the longer side of the sub-mesh's centroid bounding box (x when the box is at least as wide as
  /// it is tall).
  LongerExtent,
};

/// Where Cuthill-McKee puts the separator in its ordering.
enum class CuthillMcKeeSplit {
  /// At the weighted median of the ordering: balanced.
  Median,
  /// At the boundary between two level sets nearest the median: less balanced, but fewer disconnected
  /// sub-graphs (manual 2.2.2).
  LevelSet,
};

enum class MetisScheme { RecursiveBisection, KWay };

/// How the spectral type finds each Fiedler vector.
enum class SpectralSolver {
  /// Coarsen, solve the coarsest graph, interpolate and refine level by level (Barnard and Simon;
  /// multilevelFiedler): the default. Its Fiedler value is the Rayleigh quotient of the vector found.
  Multilevel,
  /// Shift-invert Lanczos with a sparse LDLT factorisation of the whole sub-graph (fiedlerPair): lambda_2
  /// to 1e-9, as the manual prints it.
  Exact,
};

/// The largest dimension: 2^12 = 4096 parts.
inline constexpr int kMaxPartitionDimension = 12;

struct PartitionOptions {
  /// The hypercube dimension: 2^dimension parts, 0..kMaxPartitionDimension.
  int dimension = 3;
  PartitionMethod method = PartitionMethod::CoordinateBisection;
  PartitionBalance balance = PartitionBalance::Cells;
  CoordinateAxis axis = CoordinateAxis::Alternate;
  CuthillMcKeeSplit cuthillMcKeeSplit = CuthillMcKeeSplit::Median;
  MetisScheme metisScheme = MetisScheme::RecursiveBisection;
  SpectralSolver spectralSolver = SpectralSolver::Multilevel;
  /// Fiduccia-Mattheyses refinement of the cut after every bisection (the first three methods).
  bool refineCut = false;
  /// The cut refinement's effort: this many other bisections grown on coarsened copies of each sub-graph,
  /// the best of them refined as the policy's own, and the smallest cut of all kept (InitialBisection.h);
  /// all of them on sub-graphs of up to 20,000 cells, proportionally fewer up to 100,000, none above, and
  /// none on a graph of more than 200,000 cells (grownStartsFor). 0: only the policy's bisection is refined.
  int refinementStarts = 48;
  /// The load imbalance the cut refinement and METIS may use: every part's weight stays within
  /// (1 + tolerance) of the average, save for the granularity of single cells (each bisection may miss its
  /// own bound by one cell's weight). The tolerance is a budget carried down the recursion: a bisection
  /// whose 2^k parts may each weigh (1 + tolerance) of the average lets its halves be up to the k-th root
  /// of what is left over half its weight, so what one bisection leaves unused its halves may use.
  /// METIS gets it as its ufactor, as gpmetis passes it, and may exceed it: its recursive bisection of a
  /// spiky polygon into 16 parts left 1.037 for 0.03, gpmetis the same (docs/performance.md, "Held-out").
  double tolerance = 0.03;
  /// Keep each spectral bisection's Fiedler vector in its BisectionRecord (for a view of it).
  bool keepFiedlerVectors = false;
  /// Progress ("partition" stage: cells placed at the current level) and cancellation; may be null.
  ProgressObserver* progress = nullptr;
};

/// One bisection of the recursion. Bisections are numbered breadth-first: node 0 splits the whole mesh,
/// node k's halves are split by nodes 2k+1 and 2k+2, and node k is at level floor(log2(k+1)).
struct BisectionRecord {
  std::uint32_t node = 0;
  int level = 0;
  std::uint32_t cells = 0;
  /// Cells and weight of the two halves (the first half takes the lower part numbers).
  std::uint32_t firstCells = 0, secondCells = 0;
  std::uint64_t firstWeight = 0, secondWeight = 0;
  /// Connected components of the sub-graph (0: not counted, which coordinate bisection without cut
  /// refinement skips, as it never looks at the graph).
  std::uint32_t components = 0;
  /// Edges of the sub-graph cut by this bisection, before and after cut refinement.
  std::size_t cutBefore = 0, cutAfter = 0;
  /// Spectral only: lambda_2 of the Laplacian D - A (so >= 0) of the component whose Fiedler vector was
  /// split: the sub-graph's own when it is connected, the straddling component's otherwise; 0 when its
  /// components alone gave the split; NaN for the other methods. The manual prints -lambda_2 (L = -D + A).
  double fiedlerValue = std::numeric_limits<double>::quiet_NaN();
  /// With keepFiedlerVectors: the cells of that component (grid ids, ascending), their Fiedler vector
  /// entries (unit length, sign normalised) and the split value (cells below it went to the first half).
  std::vector<std::uint32_t> fiedlerCells;
  std::vector<double> fiedlerVector;
  double fiedlerSplit = 0.0;
};

struct PartitionResult {
  std::uint32_t partCount = 1;
  /// The part (0 .. partCount-1) of every cell in grid cell order. Part p's binary digits, from the most
  /// significant, are the halves it fell in at levels 0, 1, ... (0 = first half).
  std::vector<std::uint32_t> part;
  /// The bisections in breadth-first order (partCount - 1 of them; none for METIS).
  std::vector<BisectionRecord> bisections;
  /// Dual graph edges (interior mesh edges) between different parts.
  std::size_t cut = 0;
  std::vector<std::uint32_t> partCells;
  std::vector<std::uint64_t> partWeight;
  std::uint64_t totalWeight = 0;
  std::uint32_t largestPartCells = 0;
  /// The heaviest part's weight over the average weight (1 = perfect balance).
  double imbalance = 1.0;
  /// Spectral bisections whose eigen-solve did not converge and fell back to Cuthill-McKee.
  std::uint32_t spectralFallbacks = 0;

  /// lambda_2 of each bisection in breadth-first order (spectral only; see BisectionRecord::fiedlerValue).
  std::vector<double> fiedlerValues() const;
};

/// Partitions the grid's cells: dual graph, weights and centroids from the grid, then partitionGraph.
/// Throws std::invalid_argument for a dimension outside 0..12 or more parts than cells, GeometryError for a
/// grid whose cells do not close, OperationCancelled when the observer asks.
PartitionResult partitionGrid(const Grid& grid, const PartitionOptions& options);

/// The same on a given graph: `weights` one per vertex (all positive), `centroids` one per vertex
/// (coordinate bisection only; may be empty for the other methods).
PartitionResult partitionGraph(const DualGraph& graph, std::span<const std::uint32_t> weights,
                               std::span<const Point2> centroids, const PartitionOptions& options);

/// Fills cut, partCells, partWeight, totalWeight, largestPartCells and imbalance from `part`.
void summarisePartition(const DualGraph& graph, std::span<const std::uint32_t> weights, PartitionResult& r);

}  // namespace harley
