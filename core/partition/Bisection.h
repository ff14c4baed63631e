#pragma once
/// \file Bisection.h
/// The pieces of one bisection, public so that tests can check each against its own oracle: the weighted
/// split of an ordering, the Cuthill-McKee ordering from a pseudo-peripheral vertex, the Fiedler pair of a
/// connected graph (Spectra, shift-invert with a sparse LDLT), Fiduccia-Mattheyses cut refinement, and the
/// METIS call. Graphs here are DualGraphs with local ids (a sub-graph of the cells' dual graph).

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "partition/DualGraph.h"
#include "partition/Partition.h"
#include "util/Progress.h"

namespace harley {

/// Orders the vertices 0..key.size()-1 by (key, index) far enough to split them: on return the first k
/// entries of `order` are the k smallest, where k is the prefix whose weight is nearest `target` (the
/// smaller one on a tie), clamped to [minCount, n - minCount]. Linear time on average (repeated
/// nth_element), not a full sort. Returns k.
std::size_t weightedSplit(std::span<const double> key, std::span<const std::uint32_t> weight,
                          std::uint64_t target, std::uint32_t minCount, std::vector<std::uint32_t>& order);

/// A pseudo-peripheral vertex of the component of `start` (George and Liu: repeated breadth-first searches
/// from a least-degree vertex of the last level while the eccentricity grows).
std::uint32_t pseudoPeripheralVertex(const DualGraph& graph, std::uint32_t start);

/// The Cuthill-McKee ordering of every component (in the order of its smallest vertex), each from a
/// pseudo-peripheral vertex, neighbours visited by increasing degree (then id). `level` receives each
/// vertex's breadth-first level, counted on across components (so a level set never spans two).
std::vector<std::uint32_t> cuthillMcKeeOrder(const DualGraph& graph,
                                             std::vector<std::uint32_t>* level = nullptr);

/// lambda_2 and the Fiedler vector of a graph's Laplacian D - A.
struct FiedlerPair {
  double value = 0.0;
  /// Unit length, orthogonal to the constant vector; its sign is normalised: the first vertex whose entry
  /// is at least half the largest in magnitude has a positive entry.
  std::vector<double> vector;
  /// lambda_3 and its eigenvector (unit, orthogonal to the constant vector and to `vector`, sign normalised
  /// the same way): when lambda_3 is close to lambda_2, their combinations are Fiedler vectors too (exactly
  /// so when lambda_2 is repeated). Infinity and empty for a graph of two vertices.
  double nextValue = std::numeric_limits<double>::infinity();
  std::vector<double> next;
  bool converged = true;
  /// Solves (operator applications) the eigen-solver made; 0 for the dense path.
  std::size_t operations = 0;
};

/// Graphs of at most this many vertices are solved densely (Eigen::SelfAdjointEigenSolver).
inline constexpr std::uint32_t kDenseFiedlerLimit = 24;

/// The Fiedler pair of a CONNECTED graph of at least 2 vertices: Spectra's SymEigsShiftSolver on
/// (L - sigma I)^-1 with a small negative shift sigma, factorised once by Eigen::SimplicialLDLT, the
/// constant vector deflated (projected out before and after every solve), the two lowest pairs asked for and
/// returned in ascending order.
/// Small graphs go to the dense solver. Polls `progress` for cancellation at every solve.
/// The matrix is factorised in `eliminationOrder` (order[k]: the vertex eliminated k-th), or in
/// minimumDegreeOrder's when none is given.
FiedlerPair fiedlerPair(const DualGraph& graph, ProgressObserver* progress = nullptr,
                        std::span<const std::uint32_t> eliminationOrder = {});

/// Graphs of more vertices than this are coarsened by the multilevel solve; this many or fewer are solved
/// exactly (fiedlerPair), and the coarsest level is solved densely.
inline constexpr std::uint32_t kMultilevelCoarsest = 100;

/// The multilevel Fiedler vector of a CONNECTED graph (Barnard and Simon; MultilevelFiedler.cpp): heavy-edge
/// coarsening to at most kMultilevelCoarsest vertices, the coarse generalized problem solved densely, then
/// interpolation and a few LOBPCG steps (Jacobi preconditioned) at every level. `value` is the finest
/// vector's Rayleigh quotient (an upper bound for lambda_2), `vector` unit, mean zero, sign normalised as
/// fiedlerPair's; `next` is empty. Small graphs, and graphs that do not coarsen, go to fiedlerPair.
/// Polls `progress` for cancellation at every step.
FiedlerPair multilevelFiedler(const DualGraph& graph, ProgressObserver* progress = nullptr);

/// The sign rule of the Fiedler vectors: the first entry at least half the largest in magnitude is made
/// positive (the vector is negated otherwise).
void normaliseSign(std::vector<double>& x);

/// A fill-reducing elimination order of the graph's Laplacian: Eigen's approximate minimum degree.
/// order[k] is the vertex eliminated k-th. The partition driver computes it once for the whole mesh and
/// factorises every sub-graph in its restriction, which is nearly as good and saves an ordering per
/// bisection.
std::vector<std::uint32_t> minimumDegreeOrder(const DualGraph& graph);

/// Cut refinement of the bisection `side` (0 or 1 per vertex) by Fiduccia-Mattheyses on the boundary
/// vertices: boundary vertices move, best gain first (gain buckets), each at most once a pass, while no
/// side's weight passes maxWeight and no side keeps fewer than minCount vertices; every pass is rolled back
/// to its best point (smallest cut, then the better balance). It works on the vertices within 64 steps of the
/// cut, over a hierarchy of coarsened copies of them (multilevel), for as many V-cycles as pay; a graph of at
/// most 100,000 vertices is refined whole as well and the smaller cut kept; `grownStarts` other bisections
/// are grown on coarsened copies (InitialBisection.h), the best eighth of them refined the same way, and the
/// smallest cut of all kept; see CutRefinement.cpp. `side` must start within the bound. Returns the cut
/// afterwards (never more than before).
std::size_t refineBisection(const DualGraph& graph, std::span<const std::uint32_t> weight,
                            std::vector<std::uint8_t>& side, std::uint64_t maxWeight, std::uint32_t minCount,
                            int grownStarts = 0, int maxPasses = 12);

/// How many grown starts the partition driver gives refineBisection for a sub-graph of `subGraphVertices`
/// of a graph of `graphVertices`, when PartitionOptions::refinementStarts is `starts`: all of them on a graph
/// of up to 20,000 vertices; on a larger graph `starts` x 20,000 / graphVertices, and for a sub-graph above
/// 20,000 vertices that x 20,000 / subGraphVertices again (at least one); none on a sub-graph above 100,000,
/// and none at all when the whole graph has more than 200,000 vertices (so that large partitions take no
/// longer).
int grownStartsFor(std::uint32_t graphVertices, std::uint32_t subGraphVertices, int starts);

/// The part of every vertex by METIS 5.1 (METIS_PartGraphRecursive or METIS_PartGraphKway), with the
/// vertex weights and a load imbalance of 1 + tolerance. One part, and more parts than vertices (on which
/// METIS misbehaves), are answered without calling it: all zeros, and std::invalid_argument.
std::vector<std::uint32_t> metisPartition(const DualGraph& graph, std::span<const std::uint32_t> weight,
                                          std::uint32_t parts, MetisScheme scheme, double tolerance);

}  // namespace harley
