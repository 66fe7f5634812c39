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
// in with entries that decay into the denormal range, which the FPU handles ~100x slower: measured on a
// 11.4k-vertex horse, the factorisation takes 34 ms with denormals and 16 ms without. Values that small
// (< 2.2e-308) are far below round-off, so flushing them does not change the solution. Only the
// factorisation runs under it: the heat method's solves need their tiny values.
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

struct CholeskySolver::Impl {
  std::vector<int> free_index;   // position in x of each free unknown
  Eigen::SparseMatrix<double> A_IC;
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> ldlt;  // LLT: measured ~10-30% faster than LDLT here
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
    Eigen::VectorXd x = ldlt.solve(rhs);
    if (ldlt.info() != Eigen::Success) throw SolverFailure("sparse Cholesky solve failed");
    return x;
  }
};

CholeskySolver::CholeskySolver(const Eigen::SparseMatrix<double>& A, std::vector<int> fixed,
                               const CholeskySolverOptions& options)
    : impl_(std::make_unique<Impl>()), n_(static_cast<int>(A.rows())), fixed_(std::move(fixed)) {
  if (A.rows() != A.cols() || A.rows() == 0) throw InvalidInput("CholeskySolver: matrix must be square, non-empty");
  std::vector<int> role(n_, -1);  // -1 free, else position in fixed_
  for (size_t k = 0; k < fixed_.size(); ++k) {
    const int c = fixed_[k];
    if (c < 0 || c >= n_) throw InvalidInput("CholeskySolver: fixed index " + std::to_string(c) + " out of range");
    if (role[c] >= 0) throw InvalidInput("CholeskySolver: fixed index " + std::to_string(c) + " given twice");
    role[c] = static_cast<int>(k);
  }
  std::vector<int> local(n_, -1);
  for (int i = 0; i < n_; ++i)
    if (role[i] < 0) {
      local[i] = static_cast<int>(impl_->free_index.size());
      impl_->free_index.push_back(i);
    }
  const int nfree = static_cast<int>(impl_->free_index.size());
  if (nfree == 0) return;

  // A_II is assembled column by column, lower triangle only (all the factorisations read), without sorting:
  // the free renumbering is monotonic, so the rows of a column stay in order.
  Eigen::SparseMatrix<double> A_II(nfree, nfree);
  {
    Eigen::VectorXi count = Eigen::VectorXi::Zero(nfree);
    for (int col = 0; col < A.outerSize(); ++col) {
      if (local[col] < 0) continue;
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it)
        if (local[it.row()] >= local[col]) ++count[local[col]];
    }
    A_II.reserve(count);
    for (int col = 0; col < A.outerSize(); ++col) {
      if (local[col] < 0) continue;
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it)
        if (local[it.row()] >= local[col]) A_II.insert(local[it.row()], local[col]) = it.value();
    }
    A_II.makeCompressed();
  }
  std::vector<Eigen::Triplet<double>> tIC;
  for (size_t k = 0; k < fixed_.size(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, fixed_[k]); it; ++it)
      if (local[it.row()] >= 0) tIC.emplace_back(local[it.row()], static_cast<int>(k), it.value());
  impl_->A_IC.resize(nfree, static_cast<int>(fixed_.size()));
  impl_->A_IC.setFromTriplets(tIC.begin(), tIC.end());

  bool want_cholmod = options.backend == SolverBackend::cholmod ||
                      (options.backend == SolverBackend::automatic && nfree >= options.cholmod_min_size);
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
#else
  if (options.backend == SolverBackend::cholmod)
    throw SolverFailure("CholeskySolver: hskel was built without CHOLMOD");
  want_cholmod = false;
#endif
  {
    const FlushDenormals guard;
    impl_->ldlt.compute(A_II);
  }
  if (impl_->ldlt.info() != Eigen::Success)
    throw SolverFailure("sparse Cholesky factorisation failed: the constrained matrix is not positive definite (does every connected component have a fixed vertex?)");
  // Pivots of the LLT factor are sqrt(D) of the LDLT one.
  const Eigen::VectorXd D = Eigen::VectorXd(impl_->ldlt.matrixL().nestedExpression().diagonal()).array().square();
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
