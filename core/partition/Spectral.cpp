// The Fiedler pair of a graph's Laplacian (manual 2.2.3) with Spectra: shift-invert around a small negative
// shift, the operator (L - sigma I)^-1 applied through one sparse LDLT factorisation, the constant vector
// (the eigenvector of lambda_1 = 0) deflated.
#include <Spectra/SymEigsShiftSolver.h>

#include <Eigen/Dense>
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
    SparseMatrix shifted = laplacian_;
    for (Eigen::Index k = 0; k < shifted.outerSize(); ++k) shifted.coeffRef(k, k) -= sigma;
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
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower> ldlt_;
  mutable Eigen::VectorXd work_;
  mutable std::size_t operations_ = 0;
};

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
  return r;
}

}  // namespace

FiedlerPair fiedlerPair(const DualGraph& g, ProgressObserver* progress) {
  const std::uint32_t n = g.vertexCount();
  if (n < 2) throw std::invalid_argument("a Fiedler vector needs at least two vertices");
  if (n <= kDenseFiedlerLimit) return denseFiedler(g);

  // The Laplacian's lower triangle (SimplicialLDLT reads only that).
  std::vector<Eigen::Triplet<double, int>> entries;
  entries.reserve(n + g.edgeCount());
  for (std::uint32_t v = 0; v < n; ++v) {
    entries.emplace_back(v, v, static_cast<double>(g.degree(v)));
    for (const std::uint32_t u : g.neighbours(v))
      if (u > v) entries.emplace_back(u, v, -1.0);
  }
  SparseMatrix L(n, n);
  L.setFromTriplets(entries.begin(), entries.end());
  L.makeCompressed();

  DeflatedShiftInvert op(L, progress);
  // A start vector orthogonal to the constant one, the same on every run and platform: a 64-bit linear
  // congruential sequence, centred.
  Eigen::VectorXd start(n);
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  for (std::uint32_t v = 0; v < n; ++v) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    start(v) = static_cast<double>(state >> 11) * 0x1.0p-53 - 0.5;
  }
  start.array() -= start.mean();

  FiedlerPair r;
  for (const int ncv : {16, 40}) {
    const int subspace = std::min<int>(ncv, static_cast<int>(n));
    Spectra::SymEigsShiftSolver<DeflatedShiftInvert> eigs(op, 1, subspace, kShift);
    eigs.init(start.data());
    eigs.compute(Spectra::SortRule::LargestMagn, 2000, 1e-9, Spectra::SortRule::SmallestAlge);
    r.operations = op.operations();
    if (eigs.info() == Spectra::CompInfo::Successful) {
      r.value = std::max(0.0, eigs.eigenvalues()(0));
      const Eigen::VectorXd x = eigs.eigenvectors(1).col(0);
      r.vector.assign(x.data(), x.data() + n);
      deflateAndNormalise(r.vector);
      normaliseSign(r.vector);
      r.converged = true;
      return r;
    }
  }
  r.converged = false;
  return r;
}

}  // namespace harley
