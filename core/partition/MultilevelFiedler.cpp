// The multilevel Fiedler vector (Barnard and Simon, 1994): the graph is coarsened by heavy-edge matching
// (the partitioners' one coarsening, GraphCoarsening.h) to at most kMultilevelCoarsest vertices, where the
// coarse problem is solved exactly and densely; the vector is then interpolated up level by level (every
// fine vertex takes its coarse vertex's entry) and refined at each level by a few steps of LOBPCG
// (Knyazev's locally optimal block preconditioned conjugate gradient, block size one, Jacobi
// preconditioner) started from the interpolated vector.
//
// Level l's problem is the Galerkin projection of the fine one: with P the 0/1 interpolation, P^T L P is
// the Laplacian of the coarse graph with summed edge weights and P^T P = M the diagonal of the cells each
// coarse vertex stands for, so the coarse problem is L_c x = lambda M x, M-orthogonal to the constant
// vector. The Rayleigh quotient of the finest vector, x^T L x / x^T x >= lambda_2, is the value returned.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "partition/Bisection.h"
#include "partition/GraphCoarsening.h"
#include "util/Errors.h"

namespace harley {

namespace {

// LOBPCG steps per level at most, and the relative residual at which a level stops early. A graph of at
// most kSmallGraph vertices takes kStepsPerLevel on every level of at most kFineLevel vertices (the whole
// solve is cheap, and the Walshaw graphs' cuts lose 3-8% with fewer); a larger one kLargeGraphSteps there,
// its many levels smoothing between them. Levels above kFineLevel take kFineSteps: what interpolation
// leaves there is rough, which a few Jacobi-preconditioned steps remove (3: with 6, 4 and 3 the 10^6-cell
// square into 16 parts cut 3521, 3535 and 3492 edges after cut refinement, 4692, 4666 and 4748 before).
constexpr int kStepsPerLevel = 30;
constexpr int kLargeGraphSteps = 10;
constexpr std::uint32_t kSmallGraph = 50000;
constexpr int kFineSteps = 3;
constexpr std::uint32_t kFineLevel = 20000;
constexpr double kResidualTolerance = 1e-3;
// The third pair is refined too when the coarsest level's lambda_3 is within this factor of its lambda_2.
constexpr double kFollowThird = 1.3;

struct Problem {
  const WeightedLevel& graph;
  std::vector<double> degree;  // weighted degree: the Laplacian's diagonal
  double totalMass = 0;

  explicit Problem(const WeightedLevel& g) : graph(g), degree(g.size(), 0.0) {
    for (std::uint32_t v = 0; v < g.size(); ++v) {
      for (std::uint32_t k = g.offsets[v]; k < g.offsets[v + 1]; ++k) degree[v] += g.edgeWeight[k];
      totalMass += g.count[v];
    }
  }
  std::uint32_t size() const { return graph.size(); }
  double mass(std::uint32_t v) const { return graph.count[v]; }

  void laplacian(const std::vector<double>& x, std::vector<double>& y) const {
    y.resize(x.size());
    for (std::uint32_t v = 0; v < size(); ++v) {
      double s = degree[v] * x[v];
      for (std::uint32_t k = graph.offsets[v]; k < graph.offsets[v + 1]; ++k)
        s -= graph.edgeWeight[k] * x[graph.adjacency[k]];
      y[v] = s;
    }
  }
  double dotM(const std::vector<double>& a, const std::vector<double>& b) const {
    double s = 0;
    for (std::uint32_t v = 0; v < size(); ++v) s += mass(v) * a[v] * b[v];
    return s;
  }
  // Removes the constant vector's M-component.
  void deflate(std::vector<double>& x) const {
    double s = 0;
    for (std::uint32_t v = 0; v < size(); ++v) s += mass(v) * x[v];
    const double mean = s / totalMass;
    for (double& e : x) e -= mean;
  }
};

// LOBPCG on L x = lambda M x from x (deflated, any scale); returns the Rayleigh quotient. Counts the
// Laplacian products in `products`. The Rayleigh-Ritz step works on the Gram matrices of [x, w, p] (L and M
// inner products) rather than on an orthonormalised basis, and carries L x and L p along by the same
// combinations, so that a step costs one Laplacian product. A step is two passes over the vectors: the
// Laplacian product of w with the Gram matrices' sums, then the update of x and p with the next residual
// and preconditioned w. w's constant M-component is removed on the fly (L annihilates constants, so L w is
// that of the raw w); a second vector to deflate against (`against`, mean zero) takes a pass of its own.
double lobpcg(const Problem& p, std::vector<double>& x, const std::vector<double>* against, int coarseSteps,
              ProgressObserver* progress, std::size_t& products) {
  const std::uint32_t n = p.size();
  const double againstNorm = against ? p.dotM(*against, *against) : 0.0;
  const auto removeAgainst = [&](std::vector<double>& y) {
    if (againstNorm > 0) {
      const double c = p.dotM(*against, y) / againstNorm;
      for (std::uint32_t v = 0; v < n; ++v) y[v] -= c * (*against)[v];
    }
  };
  p.deflate(x);
  removeAgainst(x);
  const double norm = std::sqrt(std::max(0.0, p.dotM(x, x)));
  if (!(norm > 0)) return 0.0;
  for (double& e : x) e /= norm;
  std::vector<double> lx, w(n), lw(n), dir(n, 0.0), ldir(n, 0.0);
  p.laplacian(x, lx);
  ++products;
  double rho = 0;
  for (std::uint32_t v = 0; v < n; ++v) rho += x[v] * lx[v];
  // The residual r = L x - rho M x, its size in the M^-1 norm, and the preconditioned w = D^-1 r (raw: its
  // mean is `wMean`, removed where w is used).
  double residual = 0, wMean = 0;
  const auto precondition = [&](std::uint32_t v) {
    const double r = lx[v] - rho * p.mass(v) * x[v];
    residual += r * r / p.mass(v);
    w[v] = p.degree[v] > 0 ? r / p.degree[v] : r;
    wMean += p.mass(v) * w[v];
  };
  const auto finishW = [&]() {
    wMean /= p.totalMass;
    if (againstNorm > 0) {  // deflated in full, so that `against` can be taken out too
      for (double& e : w) e -= wMean;
      removeAgainst(w);
      wMean = 0;
    }
  };
  for (std::uint32_t v = 0; v < n; ++v) precondition(v);
  finishW();
  bool withDir = false;
  const int steps = n > kFineLevel ? kFineSteps : coarseSteps;
  for (int step = 0; step < steps; ++step) {
    if (progress && progress->cancelRequested()) throw OperationCancelled();
    if (std::sqrt(residual) <= kResidualTolerance * rho) break;
    // L w and the Gram matrices of S = [x, w, dir]: a = S^T L S, b = S^T M S, in one pass.
    ++products;
    double xlx = 0, xlw = 0, xld = 0, wlw = 0, wld = 0, dld = 0, xx = 0, xw = 0, xd = 0, ww = 0, wd = 0,
           dd = 0;
    const WeightedLevel& g = p.graph;
    for (std::uint32_t v = 0; v < n; ++v) {
      double s = p.degree[v] * w[v];
      for (std::uint32_t k = g.offsets[v]; k < g.offsets[v + 1]; ++k)
        s -= g.edgeWeight[k] * w[g.adjacency[k]];
      lw[v] = s;
      const double m = p.mass(v), wv = w[v] - wMean, d = dir[v], ld = ldir[v];
      xlx += x[v] * lx[v], xlw += x[v] * s, xld += x[v] * ld;
      wlw += wv * s, wld += wv * ld, dld += d * ld;
      xx += m * x[v] * x[v], xw += m * x[v] * wv, xd += m * x[v] * d;
      ww += m * wv * wv, wd += m * wv * d, dd += m * d * d;
    }
    const int k = withDir ? 3 : 2;
    Eigen::Matrix3d a, b;
    a << xlx, xlw, xld, xlw, wlw, wld, xld, wld, dld;
    b << xx, xw, xd, xw, ww, wd, xd, wd, dd;
    // Scaled to unit diagonal of b; the direction is dropped when it has (nearly) become dependent.
    const auto solve = [&](int size, Eigen::VectorXd& c, double& value) {
      Eigen::VectorXd scale(size);
      for (int i = 0; i < size; ++i) scale(i) = b(i, i) > 0 ? 1.0 / std::sqrt(b(i, i)) : 0.0;
      const Eigen::MatrixXd as = scale.asDiagonal() * a.topLeftCorner(size, size) * scale.asDiagonal();
      const Eigen::MatrixXd bs = scale.asDiagonal() * b.topLeftCorner(size, size) * scale.asDiagonal();
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> bEig(bs, Eigen::EigenvaluesOnly);
      if (!(bEig.eigenvalues()(0) > 1e-10)) return false;
      const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> small(as, bs);
      if (small.info() != Eigen::Success) return false;
      c = scale.asDiagonal() * small.eigenvectors().col(0);
      value = small.eigenvalues()(0);
      return true;
    };
    Eigen::VectorXd c;
    double value = 0;
    if (!solve(k, c, value) && !(k == 3 && solve(2, c, value))) break;  // w adds nothing: converged
    if (c.size() < 3) {
      c.conservativeResize(3);
      c(2) = 0;
    }
    // x <- S c (M-unit: c^T b c = 1), dir <- the part of the step outside x; their L images alike; then the
    // next residual from them.
    rho = value;
    const double mean = wMean;
    residual = 0;
    wMean = 0;
    for (std::uint32_t v = 0; v < n; ++v) {
      dir[v] = c(1) * (w[v] - mean) + c(2) * dir[v];
      ldir[v] = c(1) * lw[v] + c(2) * ldir[v];
      x[v] = c(0) * x[v] + dir[v];
      lx[v] = c(0) * lx[v] + ldir[v];
      precondition(v);
    }
    finishW();
    withDir = true;
  }
  return rho;
}

// The dense generalized problem at the coarsest level: the second and third pairs of L x = lambda M x.
struct CoarsePairs {
  std::vector<double> second, third;
  double secondValue = 0, thirdValue = std::numeric_limits<double>::infinity();
};
CoarsePairs coarsestPairs(const WeightedLevel& g) {
  const std::uint32_t n = g.size();
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(n, n), m = Eigen::MatrixXd::Zero(n, n);
  for (std::uint32_t v = 0; v < n; ++v) {
    m(v, v) = g.count[v];
    for (std::uint32_t k = g.offsets[v]; k < g.offsets[v + 1]; ++k) {
      l(v, g.adjacency[k]) -= g.edgeWeight[k];
      l(v, v) += g.edgeWeight[k];
    }
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(l, m);
  CoarsePairs c;
  const Eigen::VectorXd x = solver.eigenvectors().col(1);
  c.second.assign(x.data(), x.data() + n);
  c.secondValue = solver.eigenvalues()(1);
  if (n >= 3) {
    const Eigen::VectorXd y = solver.eigenvectors().col(2);
    c.third.assign(y.data(), y.data() + n);
    c.thirdValue = solver.eigenvalues()(2);
  }
  return c;
}

// Unit length and mean zero (M = I at level 0), then the fiedlerPair sign rule.
void finish(std::vector<double>& x) {
  double mean = 0, norm = 0;
  for (const double e : x) mean += e;
  mean /= static_cast<double>(x.size());
  for (double& e : x) {
    e -= mean;
    norm += e * e;
  }
  norm = std::sqrt(norm);
  if (norm > 0)
    for (double& e : x) e /= norm;
  normaliseSign(x);
}

}  // namespace

FiedlerPair multilevelFiedler(const DualGraph& g, ProgressObserver* progress) {
  const std::uint32_t n = g.vertexCount();
  if (n <= kMultilevelCoarsest) return fiedlerPair(g, progress);
  // The hierarchy: level 0 is the graph itself (unit edges, unit masses).
  std::vector<WeightedLevel> levels(1);
  levels[0].offsets = g.offsets;
  levels[0].adjacency = g.adjacency;
  levels[0].edgeWeight.assign(g.adjacency.size(), 1);
  levels[0].weight.assign(n, 1);
  levels[0].count.assign(n, 1);
  levels[0].fixed.assign(n, 0);
  std::vector<std::vector<std::uint32_t>> coarseOf;
  while (levels.back().size() > kMultilevelCoarsest) {
    if (progress && progress->cancelRequested()) throw OperationCancelled();
    const std::vector<std::uint8_t> oneSide(levels.back().size(), 0);
    std::vector<std::uint32_t> map;
    WeightedLevel next = coarsenByMatching(levels.back(), oneSide, std::numeric_limits<std::uint64_t>::max(),
                                           map, levels.size() * 0x9E3779B97F4A7C15ull);
    if (next.size() > 0.9 * levels.back().size()) break;  // matching no longer pays (a star, say)
    levels.push_back(std::move(next));
    coarseOf.push_back(std::move(map));
  }
  // A graph that will not coarsen far enough is solved exactly.
  if (levels.back().size() > 4 * kMultilevelCoarsest) return fiedlerPair(g, progress);

  FiedlerPair r;
  const int coarseSteps = n <= kSmallGraph ? kStepsPerLevel : kLargeGraphSteps;
  const CoarsePairs coarse = coarsestPairs(levels.back());
  std::vector<double> x = coarse.second, y = coarse.third;
  // lambda_3 is followed too when the coarse problem says it may be near lambda_2 (the caller then searches
  // the plane of the two vectors, as it does for the exact pair).
  const bool withThird = !y.empty() && coarse.thirdValue <= kFollowThird * coarse.secondValue;
  double rho = 0, rho3 = std::numeric_limits<double>::infinity();
  for (std::size_t l = levels.size(); l-- > 0;) {
    if (l + 1 < levels.size()) {
      const auto up = [&](std::vector<double>& z) {
        std::vector<double> fine(levels[l].size());
        for (std::uint32_t v = 0; v < levels[l].size(); ++v) fine[v] = z[coarseOf[l][v]];
        z = std::move(fine);
      };
      up(x);
      if (withThird) up(y);
    }
    const Problem problem(levels[l]);
    rho = lobpcg(problem, x, nullptr, coarseSteps, progress, r.operations);
    if (withThird) rho3 = lobpcg(problem, y, &x, coarseSteps, progress, r.operations);
  }
  r.value = std::max(0.0, rho);
  r.vector = std::move(x);
  finish(r.vector);
  if (withThird) {
    r.nextValue = std::max(r.value, rho3);
    r.next = std::move(y);
    finish(r.next);
  }
  r.converged = std::isfinite(r.value);
  return r;
}

}  // namespace harley
