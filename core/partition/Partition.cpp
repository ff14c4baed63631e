// The recursive bisection driver (manual 2.2) and its three bisection policies.
#include "partition/Partition.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mesh/GridConversion.h"
#include "partition/Bisection.h"
#include "util/Errors.h"

namespace harley {

namespace {

// A sub-graph of the dual graph with local ids: local vertex i is cell cells[i] (ascending).
struct SubGraph {
  DualGraph graph;
  std::vector<std::uint32_t> weight;
  std::vector<std::uint32_t> cells;
};

// The sub-graph induced by `vertices` (ascending ids of g), its adjacency only `withGraph`. `localOf` is
// scratch of g's size, all kNoId on entry; on return it maps the vertices to their local ids (clear it with
// forget()).
SubGraph induced(const DualGraph& g, std::span<const std::uint32_t> weight,
                 std::span<const std::uint32_t> vertices, std::vector<std::uint32_t>& localOf,
                 bool withGraph = true) {
  SubGraph s;
  s.cells.assign(vertices.begin(), vertices.end());
  s.weight.resize(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    localOf[vertices[i]] = static_cast<std::uint32_t>(i);
    s.weight[i] = weight[vertices[i]];
  }
  if (!withGraph) return s;
  s.graph.offsets.assign(vertices.size() + 1, 0);
  s.graph.adjacency.reserve(3 * vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    for (const std::uint32_t u : g.neighbours(vertices[i]))
      if (localOf[u] != kNoId) s.graph.adjacency.push_back(localOf[u]);  // ascending: u and localOf agree
    s.graph.offsets[i + 1] = static_cast<std::uint32_t>(s.graph.adjacency.size());
  }
  return s;
}

void forget(std::span<const std::uint32_t> vertices, std::vector<std::uint32_t>& localOf) {
  for (const std::uint32_t v : vertices) localOf[v] = kNoId;
}

std::uint64_t totalOf(std::span<const std::uint32_t> w) {
  std::uint64_t t = 0;
  for (const std::uint32_t x : w) t += x;
  return t;
}

// What a policy is asked: the first half's target weight and the fewest vertices either half may keep.
struct Target {
  std::uint64_t weight = 0;
  std::uint32_t minCount = 1;
};

void sidesFromOrder(const std::vector<std::uint32_t>& order, std::size_t k, std::vector<std::uint8_t>& side) {
  side.assign(order.size(), 1);
  for (std::size_t i = 0; i < k; ++i) side[order[i]] = 0;
}

void coordinateSplit(const SubGraph& s, std::span<const Point2> centroids, int level, CoordinateAxis axis,
                     const Target& t, std::vector<std::uint8_t>& side) {
  const std::size_t n = s.cells.size();
  bool alongX = level % 2 == 0;
  if (axis == CoordinateAxis::LongerExtent) {
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (const std::uint32_t c : s.cells) {
      x0 = std::min(x0, centroids[c].x), x1 = std::max(x1, centroids[c].x);
      y0 = std::min(y0, centroids[c].y), y1 = std::max(y1, centroids[c].y);
    }
    alongX = x1 - x0 >= y1 - y0;
  }
  std::vector<double> key(n);
  for (std::size_t i = 0; i < n; ++i) key[i] = alongX ? centroids[s.cells[i]].x : centroids[s.cells[i]].y;
  std::vector<std::uint32_t> order;
  const std::size_t k = weightedSplit(key, s.weight, t.weight, t.minCount, order);
  sidesFromOrder(order, k, side);
}

void cuthillMcKeeSplit(const SubGraph& s, CuthillMcKeeSplit how, const Target& t,
                       std::vector<std::uint8_t>& side) {
  const std::size_t n = s.cells.size();
  std::vector<std::uint32_t> level;
  const std::vector<std::uint32_t> order = cuthillMcKeeOrder(s.graph, &level);
  const std::size_t low = std::min<std::size_t>(t.minCount, n / 2);
  // Prefix weights along the ordering; k = the first k vertices of the ordering form the first half.
  std::size_t k = n;
  std::uint64_t prefix = 0, bestDistance = UINT64_MAX;
  if (how == CuthillMcKeeSplit::LevelSet) {
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0 && level[order[i]] != level[order[i - 1]] && i >= low && n - i >= low) {
        const std::uint64_t d = prefix > t.weight ? prefix - t.weight : t.weight - prefix;
        if (d < bestDistance) bestDistance = d, k = i;
      }
      prefix += s.weight[order[i]];
    }
  }
  if (k == n) {  // the median (also when no level boundary leaves both halves big enough)
    std::vector<double> key(n);
    for (std::size_t i = 0; i < n; ++i) key[order[i]] = static_cast<double>(i);
    std::vector<std::uint32_t> byKey;
    k = weightedSplit(key, s.weight, t.weight, t.minCount, byKey);
    sidesFromOrder(byKey, k, side);
    return;
  }
  sidesFromOrder(order, k, side);
}

// lambda_3 within this fraction of lambda_2 counts as a nearly repeated lambda_2, whose eigen-plane is
// searched in kDirections directions.
constexpr double kNearlyRepeated = 0.1;
constexpr int kDirections = 12;

// Edges of a graph between its two sides.
std::size_t localCut(const DualGraph& g, const std::vector<std::uint8_t>& side) {
  std::size_t cut = 0;
  for (std::uint32_t v = 0; v < g.vertexCount(); ++v)
    for (const std::uint32_t u : g.neighbours(v))
      if (u > v && side[u] != side[v]) ++cut;
  return cut;
}

// Spectral bisection: a connected sub-graph by its Fiedler vector; a disconnected one by its components
// (heaviest first) into the first half while they fit, the straddling one by its own Fiedler vector.
// Returns false when the eigen-solve did not converge (the caller falls back on Cuthill-McKee).
bool spectralSplit(const SubGraph& s, const Target& t, bool keep, SpectralSolver solver,
                   std::span<const std::uint32_t> rank, ProgressObserver* progress, BisectionRecord& record,
                   std::vector<std::uint8_t>& side) {
  const std::uint32_t n = static_cast<std::uint32_t>(s.cells.size());
  std::vector<std::uint32_t> component;
  const std::uint32_t count = connectedComponents(s.graph, component);
  record.components = count;

  // key: -2 for whole components in the first half, +2 for those in the second, the Fiedler vector's entry
  // (in [-1, 1]) for the straddling component; the weighted median of the keys is the split.
  std::vector<double> key(n, 2.0);
  std::uint32_t straddler = kNoId;
  if (count == 1) {
    straddler = 0;
  } else {
    std::vector<std::uint64_t> weight(count, 0);
    for (std::uint32_t v = 0; v < n; ++v) weight[component[v]] += s.weight[v];
    std::vector<std::uint32_t> rank(count);
    for (std::uint32_t c = 0; c < count; ++c) rank[c] = c;
    std::stable_sort(rank.begin(), rank.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return weight[a] > weight[b]; });
    std::vector<double> componentKey(count, 2.0);
    std::uint64_t acc = 0;
    for (const std::uint32_t c : rank) {
      if (acc >= t.weight) break;
      if (acc + weight[c] <= t.weight) {
        componentKey[c] = -2.0;
        acc += weight[c];
      } else {
        straddler = c;
        componentKey[c] = 0.0;
        break;
      }
    }
    for (std::uint32_t v = 0; v < n; ++v) key[v] = componentKey[component[v]];
  }

  record.fiedlerValue = 0.0;
  std::vector<std::uint32_t> members;
  if (straddler != kNoId) {
    for (std::uint32_t v = 0; v < n; ++v)
      if (component[v] == straddler) members.push_back(v);
    if (members.size() >= 2) {
      // The exact solve's elimination order: the whole mesh's, restricted to the component.
      std::vector<std::uint32_t> byRank;
      if (solver == SpectralSolver::Exact) {
        byRank.resize(members.size());
        for (std::uint32_t i = 0; i < byRank.size(); ++i) byRank[i] = i;
        std::sort(byRank.begin(), byRank.end(), [&](std::uint32_t a, std::uint32_t b) {
          return rank[s.cells[members[a]]] < rank[s.cells[members[b]]];
        });
      }
      const auto solve = [&](const DualGraph& g) {
        return solver == SpectralSolver::Exact ? fiedlerPair(g, progress, byRank)
                                               : multilevelFiedler(g, progress);
      };
      FiedlerPair pair;
      if (count == 1) {
        pair = solve(s.graph);
      } else {
        std::vector<std::uint32_t> localOf(n, kNoId);
        const SubGraph piece = induced(s.graph, s.weight, members, localOf);
        forget(members, localOf);
        pair = solve(piece.graph);
      }
      if (!pair.converged) return false;
      record.fiedlerValue = pair.value;
      std::vector<double> chosen = pair.vector;
      if (!pair.next.empty() && pair.nextValue <= (1.0 + kNearlyRepeated) * pair.value) {
        // lambda_2 (nearly) repeated: any unit vector of the plane of the two eigenvectors is (nearly) a
        // Fiedler vector, and the one the eigen-solver returned is arbitrary there. Take the direction of the
        // plane, of kDirections, whose median split cuts fewest edges (the eigenvector itself on a tie).
        std::size_t bestCut = SIZE_MAX;
        std::vector<double> x(members.size());
        std::vector<std::uint32_t> order;
        std::vector<std::uint8_t> trial;
        for (int j = 0; j < kDirections; ++j) {
          const double angle = std::acos(-1.0) * j / kDirections, c = std::cos(angle), sn = std::sin(angle);
          for (std::size_t i = 0; i < members.size(); ++i) {
            x[i] = c * pair.vector[i] + sn * pair.next[i];
            key[members[i]] = x[i];
          }
          sidesFromOrder(order, weightedSplit(key, s.weight, t.weight, t.minCount, order), trial);
          const std::size_t cut = localCut(s.graph, trial);
          if (cut < bestCut) {
            bestCut = cut;
            chosen = x;
          }
        }
        normaliseSign(chosen);
      }
      for (std::size_t i = 0; i < members.size(); ++i) key[members[i]] = chosen[i];
      if (keep) {
        record.fiedlerVector = chosen;
        for (const std::uint32_t v : members) record.fiedlerCells.push_back(s.cells[v]);
      }
    }
  }
  std::vector<std::uint32_t> order;
  const std::size_t k = weightedSplit(key, s.weight, t.weight, t.minCount, order);
  sidesFromOrder(order, k, side);
  if (keep && !members.empty()) {
    // Halfway between the largest entry of the first half and the smallest of the second.
    double below = -INFINITY, above = INFINITY;
    for (const std::uint32_t v : members) {
      if (side[v] == 0)
        below = std::max(below, key[v]);
      else
        above = std::min(above, key[v]);
    }
    if (std::isfinite(below) && std::isfinite(above))
      record.fiedlerSplit = 0.5 * (below + above);
    else
      record.fiedlerSplit = std::isfinite(below) ? below : above;
  }
  return true;
}

// Edges of the sub-graph (of `cells`, local ids in localOf) between its two halves, from the whole graph.
std::size_t subCut(const DualGraph& g, std::span<const std::uint32_t> cells,
                   const std::vector<std::uint32_t>& localOf, const std::vector<std::uint8_t>& side) {
  std::size_t cut = 0;
  for (std::uint32_t i = 0; i < cells.size(); ++i)
    for (const std::uint32_t u : g.neighbours(cells[i])) {
      const std::uint32_t j = localOf[u];
      if (j != kNoId && j > i && side[j] != side[i]) ++cut;
    }
  return cut;
}

}  // namespace

std::vector<double> PartitionResult::fiedlerValues() const {
  std::vector<double> v;
  for (const BisectionRecord& b : bisections) v.push_back(b.fiedlerValue);
  return v;
}

void summarisePartition(const DualGraph& graph, std::span<const std::uint32_t> weights, PartitionResult& r) {
  r.cut = cutEdges(graph, r.part);
  r.partCells.assign(r.partCount, 0);
  r.partWeight.assign(r.partCount, 0);
  for (std::size_t c = 0; c < r.part.size(); ++c) {
    ++r.partCells[r.part[c]];
    r.partWeight[r.part[c]] += weights[c];
  }
  r.totalWeight = totalOf(weights);
  r.largestPartCells = r.partCells.empty() ? 0 : *std::max_element(r.partCells.begin(), r.partCells.end());
  const std::uint64_t heaviest =
      r.partWeight.empty() ? 0 : *std::max_element(r.partWeight.begin(), r.partWeight.end());
  r.imbalance = r.totalWeight == 0
                    ? 1.0
                    : static_cast<double>(heaviest) * r.partCount / static_cast<double>(r.totalWeight);
}

PartitionResult partitionGraph(const DualGraph& graph, std::span<const std::uint32_t> weights,
                               std::span<const Point2> centroids, const PartitionOptions& options) {
  const std::uint32_t n = graph.vertexCount();
  if (options.dimension < 0 || options.dimension > kMaxPartitionDimension)
    throw ImpossibleRequest("the dimension of coloring must be 0 to " +
                            std::to_string(kMaxPartitionDimension) + ", not " +
                            std::to_string(options.dimension));
  const int dim = options.dimension;
  const std::uint32_t parts = 1u << dim;
  if (parts > n && !(n == 0 && parts == 1))
    throw ImpossibleRequest("cannot split " + std::to_string(n) + (n == 1 ? " cell" : " cells") + " into " +
                            std::to_string(parts) + " parts (dimension " + std::to_string(dim) + ")");
  if (weights.size() != n) throw std::invalid_argument("partitionGraph: one weight per vertex is needed");
  if (options.method == PartitionMethod::CoordinateBisection && centroids.size() != n)
    throw std::invalid_argument("partitionGraph: coordinate bisection needs one centroid per vertex");
  if (!(options.tolerance >= 0)) throw std::invalid_argument("partitionGraph: the tolerance must be >= 0");

  PartitionResult r;
  r.partCount = parts;
  if (options.method == PartitionMethod::Metis) {
    r.part = metisPartition(graph, weights, parts, options.metisScheme, options.tolerance);
    summarisePartition(graph, weights, r);
    return r;
  }

  // node[c]: the breadth-first node of the recursion tree that cell c is in (0 = the root).
  std::vector<std::uint32_t> node(n, 0);
  // The heaviest part the tolerance allows (see the cut refinement's bound below).
  const double heaviestPart = (1.0 + options.tolerance) * static_cast<double>(totalOf(weights)) / parts;
  std::vector<std::uint32_t> localOf(n, kNoId);
  ProgressTicker ticker(options.progress, "partition", std::size_t(n) * dim, 1);
  std::size_t placed = 0;
  std::vector<std::uint8_t> side;
  // The exact spectral solve factorises every sub-graph's Laplacian in the whole mesh's minimum degree order.
  std::vector<std::uint32_t> rank;
  if (options.method == PartitionMethod::Spectral && options.spectralSolver == SpectralSolver::Exact &&
      dim > 0) {
    const std::vector<std::uint32_t> order = minimumDegreeOrder(graph);
    rank.resize(n);
    for (std::uint32_t k = 0; k < n; ++k) rank[order[k]] = k;
  }
  for (int level = 0; level < dim; ++level) {
    const std::uint32_t firstNode = (1u << level) - 1, nodes = 1u << level;
    // The cells of each node, ascending (a counting sort by node).
    std::vector<std::uint32_t> start(nodes + 1, 0), cells(n);
    for (std::uint32_t c = 0; c < n; ++c) ++start[node[c] - firstNode + 1];
    for (std::uint32_t j = 0; j < nodes; ++j) start[j + 1] += start[j];
    {
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (std::uint32_t c = 0; c < n; ++c) cells[fill[node[c] - firstNode]++] = c;
    }
    for (std::uint32_t j = 0; j < nodes; ++j) {
      const std::span<const std::uint32_t> mine(cells.data() + start[j], start[j + 1] - start[j]);
      // Coordinate bisection without refinement needs no adjacency of its own.
      const bool needsGraph = options.method != PartitionMethod::CoordinateBisection || options.refineCut;
      const SubGraph s = induced(graph, weights, mine, localOf, needsGraph);
      const std::uint64_t total = totalOf(s.weight);
      Target t;
      t.weight = total / 2;
      t.minCount = 1u << (dim - level - 1);
      BisectionRecord rec;
      rec.node = firstNode + j;
      rec.level = level;
      rec.cells = static_cast<std::uint32_t>(mine.size());
      rec.components = 0;
      switch (options.method) {
        case PartitionMethod::CoordinateBisection:
          coordinateSplit(s, centroids, level, options.axis, t, side);
          break;
        case PartitionMethod::CuthillMcKee:
          cuthillMcKeeSplit(s, options.cuthillMcKeeSplit, t, side);
          break;
        case PartitionMethod::Spectral:
          if (!spectralSplit(s, t, options.keepFiedlerVectors, options.spectralSolver, rank, options.progress,
                             rec, side)) {
            ++r.spectralFallbacks;
            rec.fiedlerValue = std::numeric_limits<double>::quiet_NaN();
            cuthillMcKeeSplit(s, CuthillMcKeeSplit::Median, t, side);
          }
          break;
        case PartitionMethod::Metis:
          break;
      }
      if (rec.components == 0 && needsGraph) {
        std::vector<std::uint32_t> component;
        rec.components = connectedComponents(s.graph, component);
      }
      rec.cutBefore = rec.cutAfter = subCut(graph, mine, localOf, side);
      forget(mine, localOf);
      if (options.refineCut && mine.size() >= 2) {
        std::uint64_t w[2] = {0, 0};
        for (std::size_t i = 0; i < side.size(); ++i) w[side[i]] += s.weight[i];
        // The tolerance is a budget carried down the recursion: this node's 2^left parts may each weigh up to
        // heaviestPart, so its halves may be (room)^(1/left) over half its weight, and what a bisection
        // leaves unused its halves may use. (A fixed (1 + tolerance)^(1/dim) per bisection lost every unused
        // share.) Rounded down, so the last level's bound is heaviestPart's whole part and no part passes it.
        const int left = dim - level;
        const double room =
            std::max(1.0, heaviestPart * static_cast<double>(1u << left) / static_cast<double>(total));
        const auto bound =
            std::max((total + 1) / 2, static_cast<std::uint64_t>(std::floor(0.5 * static_cast<double>(total) *
                                                                            std::pow(room, 1.0 / left))));
        rec.cutAfter = refineBisection(s.graph, s.weight, side, std::max({bound, w[0], w[1]}), t.minCount,
                                       grownStartsFor(n, rec.cells, options.refinementStarts));
      }
      for (std::size_t i = 0; i < side.size(); ++i) {
        node[s.cells[i]] = 2 * rec.node + 1 + side[i];
        (side[i] == 0 ? rec.firstCells : rec.secondCells) += 1;
        (side[i] == 0 ? rec.firstWeight : rec.secondWeight) += s.weight[i];
      }
      r.bisections.push_back(std::move(rec));
      placed += mine.size();
      ticker.tick(placed);
    }
  }
  r.part.resize(n);
  for (std::uint32_t c = 0; c < n; ++c) r.part[c] = node[c] - (parts - 1);
  ticker.finish();
  summarisePartition(graph, weights, r);
  return r;
}

PartitionResult partitionGrid(const Grid& grid, const PartitionOptions& options) {
  const DualGraph graph = dualGraph(grid);
  const std::vector<std::uint32_t> weights = cellWeights(grid, options.balance);
  std::vector<Point2> centroids;
  if (options.method == PartitionMethod::CoordinateBisection) {
    const std::vector<std::array<VertexId, 3>> corners = gridCellCorners(grid);
    centroids = cellCentroids(grid, corners);
  }
  return partitionGraph(graph, weights, centroids, options);
}

}  // namespace harley
