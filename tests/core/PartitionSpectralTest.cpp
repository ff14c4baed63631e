// Spectral partitioning: lambda_2 and the Fiedler vector against Eigen's dense solver on small graphs
// (residual, orthogonality to the constant vector), disconnected graphs, symmetric graphs whose lambda_2 is
// repeated, and the driver's first Fiedler value equal to the whole mesh's lambda_2 (the exact solver); the
// multilevel solve against the exact one where the spectral gap is clear (the angle between the vectors,
// the Rayleigh quotient, the cut), its determinism, its cancellation and the partitions it gives.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "domain/DomainTriangulation.h"
#include "mesh/GridConversion.h"
#include "partition/Bisection.h"
#include "partition/Partition.h"
#include "refine/Refinement.h"
#include "util/Errors.h"

namespace harley {
namespace {

Grid meshOf(const std::vector<std::vector<Point2>>& curves, const std::vector<bool>& ccw, std::size_t cells) {
  Domain d = triangulateDomain(curves, ccw, {}, {});
  RefinementOptions r;
  r.maxCells = cells;
  refineDomain(d, r);
  std::vector<std::vector<VertexId>> boundary;
  for (const DomainCurve& c : d.curves) boundary.push_back(c.vertices);
  return gridFromDomain(d.mesh, boundary);
}

using Edges = std::vector<std::array<std::uint32_t, 2>>;

// The dense Laplacian D - A written from an edge list, apart from the engine's graph.
Eigen::MatrixXd laplacian(std::uint32_t n, const Edges& edges) {
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  for (const auto& [a, b] : edges) {
    L(a, a) += 1, L(b, b) += 1;
    L(a, b) -= 1, L(b, a) -= 1;
  }
  return L;
}

Edges gridEdges(const Grid& g) {
  Edges e;
  for (const auto& [l, r] : g.edgeCells)
    if (l != kNoId && r != kNoId) e.push_back({l, r});
  return e;
}

// The dual graph of a k x k square grid with each square cut into four by its diagonals (cells S, E, N, W):
// symmetric under the square's rotations, so lambda_2 is repeated.
Edges crossedSquares(std::uint32_t k) {
  Edges e;
  const auto id = [&](std::uint32_t i, std::uint32_t j, std::uint32_t t) { return 4 * (j * k + i) + t; };
  for (std::uint32_t j = 0; j < k; ++j)
    for (std::uint32_t i = 0; i < k; ++i) {
      for (std::uint32_t t = 0; t < 4; ++t) e.push_back({id(i, j, t), id(i, j, (t + 1) % 4)});
      if (i + 1 < k) e.push_back({id(i, j, 1), id(i + 1, j, 3)});
      if (j + 1 < k) e.push_back({id(i, j, 2), id(i, j + 1, 0)});
    }
  return e;
}

void expectFiedlerAgreesWithDense(std::uint32_t n, const Edges& edges) {
  const DualGraph g = graphFromEdges(n, edges);
  const FiedlerPair f = fiedlerPair(g);
  ASSERT_TRUE(f.converged);
  const Eigen::MatrixXd L = laplacian(n, edges);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> dense(L);
  const double lambda2 = dense.eigenvalues()(1), lambda3 = dense.eigenvalues()(2);
  EXPECT_NEAR(f.value, lambda2, 1e-8 * std::max(1.0, lambda2)) << "n " << n;
  const Eigen::Map<const Eigen::VectorXd> x(f.vector.data(), n);
  EXPECT_NEAR(x.norm(), 1.0, 1e-12);
  EXPECT_NEAR(x.sum(), 0.0, 1e-10) << "not orthogonal to the constant vector";
  EXPECT_LT((L * x - f.value * x).norm(), 1e-6 * std::max(1.0, lambda2)) << "residual";
  // Where lambda_2 is simple the vector is the dense one up to sign.
  if (lambda3 - lambda2 > 1e-6 * lambda3) {
    const Eigen::VectorXd y = dense.eigenvectors().col(1);
    EXPECT_NEAR(std::abs(x.dot(y)), 1.0, 1e-6);
  }
}

TEST(PartitionSpectral, FiedlerPairAgreesWithTheDenseSolverOnSmallMeshes) {
  const std::vector<std::vector<Point2>> squareCurve{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  for (const std::size_t cells : {30u, 120u, 400u}) {
    const Grid g = meshOf(squareCurve, {true}, cells);
    SCOPED_TRACE(testing::Message() << g.cellCount << " cells");
    ASSERT_GT(g.cellCount, kDenseFiedlerLimit);
    expectFiedlerAgreesWithDense(g.cellCount, gridEdges(g));
  }
  const Grid ring =
      meshOf({{{0.4, 0.4}, {0.4, 0.6}, {0.6, 0.6}, {0.6, 0.4}}, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}},
             {false, true}, 300);
  expectFiedlerAgreesWithDense(ring.cellCount, gridEdges(ring));
}

TEST(PartitionSpectral, FiedlerPairOfAPathIsTheCosineMode) {
  // A path of n vertices: lambda_2 = 2 - 2 cos(pi / n), x_i proportional to cos(pi (i + 1/2) / n); both the
  // dense path (small n) and Spectra's (large n).
  for (const std::uint32_t n : {5u, 24u, 60u, 500u}) {
    Edges e;
    for (std::uint32_t i = 0; i + 1 < n; ++i) e.push_back({i, i + 1});
    const FiedlerPair f = fiedlerPair(graphFromEdges(n, e));
    const double pi = std::acos(-1.0);
    EXPECT_NEAR(f.value, 2 - 2 * std::cos(pi / n), 1e-9) << n;
    double dot = 0, norm = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
      const double c = std::cos(pi * (i + 0.5) / n);
      dot += c * f.vector[i];
      norm += c * c;
    }
    EXPECT_NEAR(std::abs(dot) / std::sqrt(norm), 1.0, 1e-7) << n;
    // The sign rule: the first entry at least half the largest in magnitude is positive.
    double largest = 0;
    for (const double v : f.vector) largest = std::max(largest, std::abs(v));
    const auto first = std::find_if(f.vector.begin(), f.vector.end(),
                                    [&](double v) { return std::abs(v) >= 0.5 * largest; });
    EXPECT_GT(*first, 0.0);
  }
}

TEST(PartitionSpectral, RepeatedLambda2GivesAnEigenvectorAndABalancedSplit) {
  const std::uint32_t k = 10, n = 4 * k * k;
  const Edges e = crossedSquares(k);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> dense(laplacian(n, e));
  ASSERT_NEAR(dense.eigenvalues()(1), dense.eigenvalues()(2), 1e-9) << "the symmetry should repeat lambda_2";
  expectFiedlerAgreesWithDense(n, e);
  const DualGraph g = graphFromEdges(n, e);
  for (const bool refine : {false, true}) {
    PartitionOptions o;
    o.method = PartitionMethod::Spectral;
    o.dimension = 2;
    o.refineCut = refine;
    o.spectralSolver = SpectralSolver::Exact;  // lambda_2 to 1e-8 is the exact solver's
    const std::vector<std::uint32_t> w(n, 1);
    const PartitionResult r = partitionGraph(g, w, {}, o);
    EXPECT_NEAR(r.bisections[0].fiedlerValue, dense.eigenvalues()(1), 1e-8);
    std::vector<std::uint32_t> cells(4, 0);
    for (const std::uint32_t p : r.part) ++cells[p];
    for (const std::uint32_t c : cells) EXPECT_LE(double(c), n / 4.0 * (1 + o.tolerance) + 2);
    if (!refine) {
      for (const std::uint32_t c : cells) EXPECT_EQ(c, n / 4);
    }
    // A split of a 10 x 10 crossed grid along a straight line cuts 10 to 20 edges per bisection; a valid
    // spectral split is not far from that.
    EXPECT_LT(r.bisections[0].cutAfter, 3 * 2 * k);
  }
}

TEST(PartitionSpectral, DisconnectedGraphsSplitByComponentsFirst) {
  // Three paths of 40, 25 and 15 vertices: 80 vertices, the first half takes 40 = the 40-path whole.
  Edges e;
  std::uint32_t base = 0;
  std::vector<std::uint32_t> componentOf;
  for (const std::uint32_t len : {40u, 25u, 15u}) {
    for (std::uint32_t i = 0; i + 1 < len; ++i) e.push_back({base + i, base + i + 1});
    for (std::uint32_t i = 0; i < len; ++i) componentOf.push_back(len);
    base += len;
  }
  const DualGraph g = graphFromEdges(base, e);
  std::vector<std::uint32_t> w(base, 1);
  PartitionOptions o;
  o.method = PartitionMethod::Spectral;
  o.dimension = 1;
  PartitionResult r = partitionGraph(g, w, {}, o);
  EXPECT_EQ(r.bisections[0].components, 3u);
  EXPECT_EQ(r.cut, 0u);
  EXPECT_EQ(r.bisections[0].fiedlerValue, 0.0) << "whole components made the split";
  for (std::uint32_t v = 0; v < base; ++v) EXPECT_EQ(r.part[v], componentOf[v] == 40 ? 0u : 1u);

  // With a 50-path first the target 45 falls inside it: the 50-path straddles, split by its own Fiedler
  // vector (its lambda_2 is the path's) into 45 + 5, the 5 joining the other two paths.
  e.clear();
  base = 0;
  for (const std::uint32_t len : {50u, 25u, 15u}) {
    for (std::uint32_t i = 0; i + 1 < len; ++i) e.push_back({base + i, base + i + 1});
    base += len;
  }
  const DualGraph h = graphFromEdges(base, e);
  w.assign(base, 1);
  o.dimension = 2;
  r = partitionGraph(h, w, {}, o);
  EXPECT_NEAR(r.bisections[0].fiedlerValue, 2 - 2 * std::cos(std::acos(-1.0) / 50), 1e-9);
  EXPECT_EQ(r.bisections[0].firstCells, 45u);
  EXPECT_EQ(r.bisections[0].cutAfter, 1u) << "one edge of the long path is cut";
  std::vector<std::uint32_t> cells(4, 0);
  for (const std::uint32_t p : r.part) ++cells[p];
  for (const std::uint32_t c : cells) EXPECT_GE(c, 22u);
}

TEST(PartitionSpectral, TheFirstFiedlerValueIsTheWholeMeshsLambda2InBreadthFirstOrder) {
  const Grid g = meshOf({{{0, 0}, {2, 0}, {2, 1}, {0, 1}}}, {true}, 500);
  PartitionOptions o;
  o.method = PartitionMethod::Spectral;
  o.dimension = 3;
  o.keepFiedlerVectors = true;
  o.spectralSolver = SpectralSolver::Exact;  // the manual's values: lambda_2 itself
  const PartitionResult r = partitionGrid(g, o);
  ASSERT_EQ(r.bisections.size(), 7u);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> dense(laplacian(g.cellCount, gridEdges(g)));
  EXPECT_NEAR(r.fiedlerValues()[0], dense.eigenvalues()(1), 1e-9);
  for (std::uint32_t k = 0; k < 7; ++k) {
    EXPECT_EQ(r.bisections[k].node, k);
    EXPECT_EQ(r.bisections[k].level, k == 0 ? 0 : k < 3 ? 1 : 2);
    EXPECT_GT(r.bisections[k].fiedlerValue, 0.0);
  }
  // The kept vector of the root is the whole mesh's, and its split value separates the halves.
  const BisectionRecord& root = r.bisections[0];
  ASSERT_EQ(root.fiedlerCells.size(), g.cellCount);
  for (std::size_t i = 0; i < root.fiedlerCells.size(); ++i) {
    const bool first = (r.part[root.fiedlerCells[i]] >> 2) == 0;
    if (first)
      EXPECT_LE(root.fiedlerVector[i], root.fiedlerSplit);
    else
      EXPECT_GE(root.fiedlerVector[i], root.fiedlerSplit);
  }
  // A bisection at level 1 is of its own half: lambda_2 of the induced sub-graph, checked densely.
  std::vector<std::uint32_t> half, localOf(g.cellCount, kNoId);
  for (std::uint32_t c = 0; c < g.cellCount; ++c)
    if ((r.part[c] >> 2) == 0) localOf[c] = static_cast<std::uint32_t>(half.size()), half.push_back(c);
  Edges sub;
  for (const auto& [a, b] : gridEdges(g))
    if (localOf[a] != kNoId && localOf[b] != kNoId) sub.push_back({localOf[a], localOf[b]});
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> halfDense(laplacian(std::uint32_t(half.size()), sub));
  std::vector<std::uint32_t> comp;
  if (connectedComponents(graphFromEdges(std::uint32_t(half.size()), sub), comp) == 1) {
    EXPECT_NEAR(r.fiedlerValues()[1], halfDense.eigenvalues()(1), 1e-9);
  }
}

// A rectangle 3 x 1: lambda_3 / lambda_2 is near 4 (the modes along the long side), a clear gap.
Grid longRectangle(std::size_t cells) { return meshOf({{{0, 0}, {3, 0}, {3, 1}, {0, 1}}}, {true}, cells); }

TEST(PartitionSpectral, MultilevelFiedlerVectorIsNearTheExactOneWhereTheGapIsClear) {
  for (const std::size_t cells : {3000u, 20000u}) {
    const Grid g = longRectangle(cells);
    const DualGraph graph = dualGraph(g);
    ASSERT_GT(graph.vertexCount(), 4 * kMultilevelCoarsest);  // the multilevel path, not the exact one
    const FiedlerPair exact = fiedlerPair(graph);
    ASSERT_TRUE(exact.converged);
    ASSERT_GT(exact.nextValue, 2.0 * exact.value);
    const FiedlerPair ml = multilevelFiedler(graph);
    ASSERT_TRUE(ml.converged);
    ASSERT_EQ(ml.vector.size(), graph.vertexCount());
    double dot = 0, norm = 0, mean = 0;
    for (std::uint32_t v = 0; v < graph.vertexCount(); ++v) {
      dot += ml.vector[v] * exact.vector[v];
      norm += ml.vector[v] * ml.vector[v];
      mean += ml.vector[v];
    }
    EXPECT_NEAR(norm, 1.0, 1e-12);
    EXPECT_NEAR(mean, 0.0, 1e-9);
    // Both vectors are sign normalised alike, so the cosine is near +1: within 5 degrees.
    EXPECT_GT(dot, std::cos(5.0 * std::acos(-1.0) / 180.0)) << cells << " cells";
    // The Rayleigh quotient of the vector, recomputed here from the graph: above lambda_2, within 3%.
    double rq = 0;
    for (std::uint32_t v = 0; v < graph.vertexCount(); ++v)
      for (const std::uint32_t u : graph.neighbours(v))
        if (u > v) rq += (ml.vector[v] - ml.vector[u]) * (ml.vector[v] - ml.vector[u]);
    EXPECT_NEAR(ml.value, rq, 1e-9 * rq);
    EXPECT_GE(ml.value, exact.value * (1 - 1e-9));
    EXPECT_LE(ml.value, exact.value * 1.03);
    // Deterministic: the same vector bit for bit.
    EXPECT_EQ(multilevelFiedler(graph).vector, ml.vector);
  }
}

// Every cell in a part below partCount, the cut recounted from the grid's edges, the balance within the
// tolerance (save one cell per bisection).
void expectValidPartition(const Grid& g, const PartitionOptions& o, const PartitionResult& r) {
  ASSERT_EQ(r.part.size(), g.cellCount);
  std::vector<std::uint32_t> cells(r.partCount, 0);
  for (const std::uint32_t p : r.part) {
    ASSERT_LT(p, r.partCount);
    ++cells[p];
  }
  std::size_t cut = 0;
  for (const auto& [a, b] : gridEdges(g)) cut += r.part[a] != r.part[b];
  EXPECT_EQ(cut, r.cut);
  const double average = double(g.cellCount) / r.partCount;
  for (const std::uint32_t c : cells) EXPECT_LE(c, average * (1 + o.tolerance) + o.dimension);
}

TEST(PartitionSpectral, MultilevelSpectralCutsAreWithinAFewPercentOfTheExactOnes) {
  const Grid g = longRectangle(20000);
  for (const bool refine : {false, true}) {
    PartitionOptions o;
    o.method = PartitionMethod::Spectral;
    o.dimension = 3;
    o.refineCut = refine;
    o.spectralSolver = SpectralSolver::Exact;
    const PartitionResult exact = partitionGrid(g, o);
    o.spectralSolver = SpectralSolver::Multilevel;
    const PartitionResult ml = partitionGrid(g, o);
    expectValidPartition(g, o, exact);
    expectValidPartition(g, o, ml);
    // The split of the vector itself within 5%; after FM, whose outcome moves by several percent with any
    // change of its start, within 10%.
    EXPECT_LE(double(ml.cut), (refine ? 1.10 : 1.05) * double(exact.cut))
        << (refine ? "with" : "without") << " FM";
    EXPECT_EQ(ml.spectralFallbacks, 0u);
    // The printed value of a multilevel bisection is its Rayleigh quotient: at or above the exact lambda_2.
    EXPECT_GE(ml.fiedlerValues()[0], exact.fiedlerValues()[0] * (1 - 1e-9));
    EXPECT_EQ(partitionGrid(g, o).part, ml.part);  // reproducible
  }
}

class StopAfter : public ProgressObserver {
 public:
  explicit StopAfter(int polls) : left_(polls) {}
  void progress(std::string_view, std::size_t, std::size_t) override { ++reports; }
  bool cancelRequested() const override { return --left_ < 0; }
  int reports = 0;

 private:
  mutable int left_;
};

TEST(PartitionSpectral, MultilevelSolveReportsProgressAndStopsWhenAskedTo) {
  const Grid g = longRectangle(5000);
  const DualGraph graph = dualGraph(g);
  StopAfter soon(3);  // inside the first solve: it polls at every coarsening and every LOBPCG step
  EXPECT_THROW(multilevelFiedler(graph, &soon), OperationCancelled);
  PartitionOptions o;
  o.method = PartitionMethod::Spectral;
  o.dimension = 2;
  StopAfter never(1 << 30);
  o.progress = &never;
  partitionGrid(g, o);
  EXPECT_GE(never.reports, 3);
  StopAfter early(5);
  o.progress = &early;
  EXPECT_THROW(partitionGrid(g, o), OperationCancelled);
}

}  // namespace
}  // namespace harley
