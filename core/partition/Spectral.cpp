// The Fiedler pair of a graph's Laplacian (manual 2.2.3) with Spectra: shift-invert around a small negative
// shift, the operator (L - sigma I)^-1 applied through one sparse LDLT factorisation, the constant vector
// (the eigenvector of lambda_1 = 0) deflated.
#include <Spectra/SymEigsShiftSolver.h>

#include <Eigen/Dense>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "partition/Bisection.h"

namespace harley {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

// The shift: below the spectrum (lambda_1 = 0), close enough to it that lambda_2 - sigma is dominated by
// lambda_2 for any mesh of up to ~10^7 cells (lambda_2 >= 4 / (n * diameter)), far enough that L - sigma I
// stays safely positive definite in double precision.
constexpr double kShift = -1e-9;

// (L - sigma I)^-1 restricted to the complement of the constant vector: x is projected before the solve
// and the result after, so the constant vector is an eigenvector of eigenvalue 0 and never found.
class DeflatedShiftInvert {
 public:
  using Scalar = double;

  DeflatedShiftInvert(const SparseMatrix& laplacian, ProgressObserver* progress)
      : laplacian_(laplacian), progress_(progress), work_(laplacian.rows()) {}

  Eigen::Index rows() const { return laplacian_.rows(); }
  Eigen::Index cols() const { return laplacian_.cols(); }

  void set_shift(double sigma) {
    // The diagonal is the last entry of every column of the upper triangle.
    SparseMatrix shifted = laplacian_;
    for (Eigen::Index j = 0; j < shifted.outerSize(); ++j)
      shifted.valuePtr()[shifted.outerIndexPtr()[j + 1] - 1] -= sigma;
    ldlt_.compute(shifted);
    if (ldlt_.info() != Eigen::Success)
      throw std::runtime_error("the LDLT factorisation of L - sigma I failed");
  }

  void perform_op(const double* xIn, double* yOut) const {
    if (progress_ && progress_->cancelRequested()) throw OperationCancelled();
    const Eigen::Map<const Eigen::VectorXd> x(xIn, rows());
    Eigen::Map<Eigen::VectorXd> y(yOut, rows());
    work_ = x.array() - x.mean();
    y = ldlt_.solve(work_);
    y.array() -= y.mean();
    ++operations_;
  }

  std::size_t operations() const { return operations_; }

 private:
  const SparseMatrix& laplacian_;
  ProgressObserver* progress_;
  // The matrix comes already permuted into a fill-reducing order (see fiedlerPair).
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Upper, Eigen::NaturalOrdering<int>> ldlt_;
  mutable Eigen::VectorXd work_;
  mutable std::size_t operations_ = 0;
};

// Projects out the constant vector and scales to unit length.
void deflateAndNormalise(std::vector<double>& x) {
  double mean = 0;
  for (const double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double norm = 0;
  for (double& v : x) {
    v -= mean;
    norm += v * v;
  }
  norm = std::sqrt(norm);
  if (norm > 0)
    for (double& v : x) v /= norm;
}

// Deflates the constant vector and `against` (unit) from x, then scales x to unit length.
void orthogonalise(std::vector<double>& x, const std::vector<double>& against) {
  deflateAndNormalise(x);
  double dot = 0;
  for (std::size_t i = 0; i < x.size(); ++i) dot += x[i] * against[i];
  for (std::size_t i = 0; i < x.size(); ++i) x[i] -= dot * against[i];
  deflateAndNormalise(x);
}

FiedlerPair denseFiedler(const DualGraph& g) {
  const std::uint32_t n = g.vertexCount();
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  for (std::uint32_t v = 0; v < n; ++v) {
    L(v, v) = g.degree(v);
    for (const std::uint32_t u : g.neighbours(v)) L(v, u) = -1.0;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(L);
  FiedlerPair r;
  r.value = std::max(0.0, solver.eigenvalues()(1));  // ascending; (0) is lambda_1 = 0
  r.vector.assign(solver.eigenvectors().col(1).data(), solver.eigenvectors().col(1).data() + n);
  deflateAndNormalise(r.vector);
  normaliseSign(r.vector);
  if (n >= 3) {
    r.nextValue = std::max(r.value, solver.eigenvalues()(2));
    r.next.assign(solver.eigenvectors().col(2).data(), solver.eigenvectors().col(2).data() + n);
    orthogonalise(r.next, r.vector);
    normaliseSign(r.next);
  }
  return r;
}

}  // namespace

void normaliseSign(std::vector<double>& x) {
  double largest = 0;
  for (const double v : x) largest = std::max(largest, std::abs(v));
  for (const double v : x)
    if (std::abs(v) >= 0.5 * largest) {
      if (v < 0)
        for (double& w : x) w = -w;
      return;
    }
}

std::vector<std::uint32_t> minimumDegreeOrder(const DualGraph& g) {
  const std::uint32_t n = g.vertexCount();
  if (n == 0) return {};
  // The whole symmetric pattern with the diagonal, as Eigen's AMD wants it.
  SparseMatrix c(n, n);
  c.resizeNonZeros(static_cast<Eigen::Index>(n + g.adjacency.size()));
  int* outer = c.outerIndexPtr();
  int* inner = c.innerIndexPtr();
  int k = 0;
  for (std::uint32_t v = 0; v < n; ++v) {
    outer[v] = k;
    bool diagonal = false;
    for (const std::uint32_t u : g.neighbours(v)) {
      if (!diagonal && u > v) inner[k++] = static_cast<int>(v), diagonal = true;
      inner[k++] = static_cast<int>(u);
    }
    if (!diagonal) inner[k++] = static_cast<int>(v);
  }
  outer[n] = k;
  std::fill(c.valuePtr(), c.valuePtr() + k, 1.0);
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm;
  Eigen::internal::minimum_degree_ordering(c, perm);
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(perm.indices()[i]);
  return order;
}

FiedlerPair fiedlerPair(const DualGraph& g, ProgressObserver* progress,
                        std::span<const std::uint32_t> eliminationOrder) {
  const std::uint32_t n = g.vertexCount();
  if (n < 2) throw std::invalid_argument("a Fiedler vector needs at least two vertices");
  if (n <= kDenseFiedlerLimit) return denseFiedler(g);
  if (!eliminationOrder.empty() && eliminationOrder.size() != n)
    throw std::invalid_argument("fiedlerPair: the elimination order must list every vertex once");
  std::vector<std::uint32_t> order;
  if (eliminationOrder.empty())
    order = minimumDegreeOrder(g);
  else
    order.assign(eliminationOrder.begin(), eliminationOrder.end());
  std::vector<std::uint32_t> position(n, kNoId);
  for (std::uint32_t k = 0; k < n; ++k) {
    if (order[k] >= n || position[order[k]] != kNoId)
      throw std::invalid_argument("fiedlerPair: the elimination order must list every vertex once");
    position[order[k]] = k;
  }

  // The Laplacian in the elimination order, its upper triangle (column j: the rows above j, ascending,
  // then the diagonal) written straight into compressed columns.
  SparseMatrix L(n, n);
  L.resizeNonZeros(static_cast<Eigen::Index>(n + g.edgeCount()));
  int* outer = L.outerIndexPtr();
  int* inner = L.innerIndexPtr();
  double* value = L.valuePtr();
  int k = 0;
  std::vector<int> rows;
  for (std::uint32_t j = 0; j < n; ++j) {
    const std::uint32_t v = order[j];
    outer[j] = k;
    rows.clear();
    for (const std::uint32_t u : g.neighbours(v))
      if (position[u] < j) rows.push_back(static_cast<int>(position[u]));
    std::sort(rows.begin(), rows.end());
    for (const int r : rows) {
      inner[k] = r;
      value[k++] = -1.0;
    }
    inner[k] = static_cast<int>(j);
    value[k++] = static_cast<double>(g.degree(v));
  }
  outer[n] = k;
  DeflatedShiftInvert op(L, progress);
  // A start vector orthogonal to the constant one, the same on every run and platform: a 64-bit linear
  // congruential sequence over the vertices, centred (and then put in the elimination order).
  Eigen::VectorXd start(n);
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  for (std::uint32_t v = 0; v < n; ++v) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    start(position[v]) = static_cast<double>(state >> 11) * 0x1.0p-53 - 0.5;
  }
  start.array() -= start.mean();

  FiedlerPair r;
  for (const int ncv : {16, 40}) {
    const int subspace = std::min<int>(ncv, static_cast<int>(n));
    // lambda_2 and lambda_3 (the second tells the caller whether lambda_2 is nearly repeated).
    Spectra::SymEigsShiftSolver<DeflatedShiftInvert> eigs(op, 2, subspace, kShift);
    eigs.init(start.data());
    eigs.compute(Spectra::SortRule::LargestMagn, 2000, 1e-9, Spectra::SortRule::SmallestAlge);
    r.operations = op.operations();
    if (eigs.info() == Spectra::CompInfo::Successful) {
      const Eigen::VectorXd values = eigs.eigenvalues();
      const Eigen::MatrixXd vectors = eigs.eigenvectors(2);
      r.value = std::max(0.0, values(0));
      r.vector.resize(n);
      r.next.resize(n);
      for (std::uint32_t v = 0; v < n; ++v) {
        r.vector[v] = vectors(position[v], 0);
        r.next[v] = vectors(position[v], 1);
      }
      deflateAndNormalise(r.vector);
      normaliseSign(r.vector);
      r.nextValue = std::max(r.value, values(1));
      orthogonalise(r.next, r.vector);
      normaliseSign(r.next);
      r.converged = true;
      return r;
    }
  }
  r.converged = false;
  return r;
}

}  // namespace harley
