#include "hskel/solver/cholesky_solver.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <vector>

#include "hskel/core/error.h"

#ifdef HSKEL_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif
#if defined(__SSE2__)
#include <pmmintrin.h>
#include <xmmintrin.h>
#endif

namespace hskel {
namespace {

// Flushes denormal numbers to zero while it lives. The factor of a Laplacian pinned at a few vertices fills
// in with entries that decay into the denormal range, which the FPU handles many times more slowly (measured:
// docs/tuning-log.md). Values that small (< 2.2e-308) are far below round-off, so flushing them does not
// change the solution. Only the factorisation runs under it: the heat method's solves need their tiny values.
class FlushDenormals {
 public:
#if defined(__SSE2__)
  FlushDenormals() : ftz_(_MM_GET_FLUSH_ZERO_MODE()), daz_(_MM_GET_DENORMALS_ZERO_MODE()) {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
  }
  ~FlushDenormals() {
    _MM_SET_FLUSH_ZERO_MODE(ftz_);
    _MM_SET_DENORMALS_ZERO_MODE(daz_);
  }

 private:
  unsigned ftz_, daz_;
#endif
};

}  // namespace

Eigen::VectorXi elimination_order(const Eigen::SparseMatrix<double>& A) {
  if (A.rows() != A.cols()) throw InvalidInput("elimination_order: the matrix must be square");
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P;
  Eigen::AMDOrdering<int>()(A, P);  // P: new position -> unknown, as SimplicialLLT uses it (inverted below)
  Eigen::VectorXi rank(A.rows());
  for (int k = 0; k < P.indices().size(); ++k) rank[P.indices()[k]] = k;
  return rank;
}

struct CholeskySolver::Impl {
  std::vector<int> free_index;   // position in x of each free unknown
  Eigen::SparseMatrix<double> A_IC;
  // LLT: faster than LDLT here (measured: docs/tuning-log.md). The free unknowns are numbered in the
  // elimination order (given, or elimination_order() of A), so they are factored as they come (natural
  // ordering).
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> llt;
#ifdef HSKEL_HAVE_CHOLMOD
  std::unique_ptr<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>>> cholmod;
#endif
  bool use_cholmod = false;

  Eigen::VectorXd solve_free(const Eigen::VectorXd& rhs) const {
#ifdef HSKEL_HAVE_CHOLMOD
    if (use_cholmod) {
      Eigen::VectorXd x = cholmod->solve(rhs);
      if (cholmod->info() != Eigen::Success) throw SolverFailure("CHOLMOD solve failed");
      return x;
    }
#endif
    Eigen::VectorXd x = llt.solve(rhs);
    if (llt.info() != Eigen::Success) throw SolverFailure("sparse Cholesky solve failed");
    return x;
  }
};

CholeskySolver::CholeskySolver(const Eigen::SparseMatrix<double>& A, std::vector<int> fixed,
                               const CholeskySolverOptions& options, const Eigen::VectorXi* order)
    : impl_(std::make_unique<Impl>()), n_(static_cast<int>(A.rows())), fixed_(std::move(fixed)) {
  if (A.rows() != A.cols() || A.rows() == 0) throw InvalidInput("CholeskySolver: matrix must be square, non-empty");
  if (order && order->size() == 0) order = nullptr;  // none given
  if (order && order->size() != n_)
    throw InvalidInput("CholeskySolver: the elimination order has " + std::to_string(order->size()) +
                       " entries for " + std::to_string(n_) + " unknowns");
  std::vector<int> role(n_, -1);  // -1 free, else position in fixed_
  for (size_t k = 0; k < fixed_.size(); ++k) {
    const int c = fixed_[k];
    if (c < 0 || c >= n_) throw InvalidInput("CholeskySolver: fixed index " + std::to_string(c) + " out of range");
    if (role[c] >= 0) throw InvalidInput("CholeskySolver: fixed index " + std::to_string(c) + " given twice");
    role[c] = static_cast<int>(k);
  }
  std::vector<int> local(n_, -1);
  for (int i = 0; i < n_; ++i)
    if (role[i] < 0) impl_->free_index.push_back(i);
  const int nfree = static_cast<int>(impl_->free_index.size());
  // The free unknowns in elimination order (CHOLMOD orders its own system: there they keep the matrix's order).
#ifdef HSKEL_HAVE_CHOLMOD
  const bool want_cholmod = options.backend == SolverBackend::cholmod ||
                            (options.backend == SolverBackend::automatic && nfree >= options.cholmod_min_size);
#else
  if (options.backend == SolverBackend::cholmod)
    throw SolverFailure("CholeskySolver: hskel was built without CHOLMOD");
  const bool want_cholmod = false;
#endif
  if (order) {
    std::vector<bool> seen(n_, false);
    for (int i = 0; i < n_; ++i) {
      const int r = (*order)[i];
      if (r < 0 || r >= n_ || seen[r])
        throw InvalidInput("CholeskySolver: the elimination order is not a permutation of 0.." + std::to_string(n_ - 1));
      seen[r] = true;
    }
  }
  if (!want_cholmod && nfree > 0) {
    const Eigen::VectorXi own = order ? Eigen::VectorXi() : elimination_order(A);
    const Eigen::VectorXi& rank = order ? *order : own;
    std::sort(impl_->free_index.begin(), impl_->free_index.end(), [&](int a, int b) { return rank[a] < rank[b]; });
  }
  for (int k = 0; k < nfree; ++k) local[impl_->free_index[k]] = k;
  if (nfree == 0) return;

  // A_II, lower triangle only (all the factorisations read).
  Eigen::SparseMatrix<double> A_II(nfree, nfree);
  {
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(A.nonZeros() / 2 + n_);
    for (int col = 0; col < A.outerSize(); ++col) {
      if (local[col] < 0) continue;
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it)
        if (local[it.row()] >= 0 && it.row() >= col)
          t.emplace_back(std::max(local[it.row()], local[col]), std::min(local[it.row()], local[col]), it.value());
    }
    A_II.setFromTriplets(t.begin(), t.end());
  }
  std::vector<Eigen::Triplet<double>> tIC;
  for (size_t k = 0; k < fixed_.size(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, fixed_[k]); it; ++it)
      if (local[it.row()] >= 0) tIC.emplace_back(local[it.row()], static_cast<int>(k), it.value());
  impl_->A_IC.resize(nfree, static_cast<int>(fixed_.size()));
  impl_->A_IC.setFromTriplets(tIC.begin(), tIC.end());

#ifdef HSKEL_HAVE_CHOLMOD
  if (want_cholmod) {
    impl_->use_cholmod = true;
    impl_->cholmod = std::make_unique<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>>>();
    {
      const FlushDenormals guard;
      impl_->cholmod->compute(A_II);
    }
    if (impl_->cholmod->info() != Eigen::Success)
      throw SolverFailure(
          "CHOLMOD factorisation failed: the matrix is not positive definite (does every connected component "
          "have a fixed vertex?)");
    return;
  }
#endif
  {
    const FlushDenormals guard;
    impl_->llt.compute(A_II);
  }
  if (impl_->llt.info() != Eigen::Success)
    throw SolverFailure("sparse Cholesky factorisation failed: the constrained matrix is not positive definite (does every connected component have a fixed vertex?)");
  // Pivots of the LLT factor are sqrt(D) of the LDLT one.
  const Eigen::VectorXd D = Eigen::VectorXd(impl_->llt.matrixL().nestedExpression().diagonal()).array().square();
  const double dmax = D.cwiseAbs().maxCoeff();
  if (!(D.minCoeff() > options.singular_pivot_tolerance * dmax))
    throw SolverFailure(
        "the constrained system is singular: some connected component of the mesh has no fixed vertex "
        "(or the matrix is not positive semi-definite)");
}

CholeskySolver::~CholeskySolver() = default;
CholeskySolver::CholeskySolver(CholeskySolver&&) noexcept = default;
CholeskySolver& CholeskySolver::operator=(CholeskySolver&&) noexcept = default;

std::string CholeskySolver::backend_name() const { return impl_->use_cholmod ? "cholmod" : "simplicial_llt"; }

Eigen::VectorXd CholeskySolver::solve(const Eigen::VectorXd& b, const Eigen::VectorXd& fixed_values) const {
  if (b.size() != 0 && b.size() != n_)
    throw InvalidInput("CholeskySolver::solve: right-hand side has " + std::to_string(b.size()) +
                       " entries, expected " + std::to_string(n_));
  if (fixed_values.size() != 0 && fixed_values.size() != static_cast<int>(fixed_.size()))
    throw InvalidInput("CholeskySolver::solve: " + std::to_string(fixed_values.size()) +
                       " fixed values for " + std::to_string(fixed_.size()) + " fixed entries");
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n_);
  for (size_t k = 0; k < fixed_.size(); ++k) x[fixed_[k]] = fixed_values.size() ? fixed_values[k] : 0.0;
  const auto& free_index = impl_->free_index;
  if (free_index.empty()) return x;
  Eigen::VectorXd rhs(free_index.size());
  for (size_t i = 0; i < free_index.size(); ++i) rhs[i] = b.size() ? b[free_index[i]] : 0.0;
  if (fixed_values.size()) rhs -= impl_->A_IC * fixed_values;
  const Eigen::VectorXd xi = impl_->solve_free(rhs);
  if (!xi.allFinite()) throw SolverFailure("the solve produced non-finite values (singular system?)");
  for (size_t i = 0; i < free_index.size(); ++i) x[free_index[i]] = xi[i];
  return x;
}

Eigen::MatrixXd CholeskySolver::solve(const Eigen::MatrixXd& B, const Eigen::MatrixXd& fixed_values) const {
  const int cols = static_cast<int>(std::max(B.cols(), fixed_values.cols()));
  Eigen::MatrixXd X(n_, cols);
  for (int c = 0; c < cols; ++c)
    X.col(c) = solve(B.cols() ? Eigen::VectorXd(B.col(c)) : Eigen::VectorXd(),
                     fixed_values.cols() ? Eigen::VectorXd(fixed_values.col(c)) : Eigen::VectorXd());
  return X;
}

}  // namespace hskel
