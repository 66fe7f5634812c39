// Sparse Cholesky solver with Dirichlet constraints, factored once and reused (STYLE.md "Factor once";
// SPEC "Notation").
//
// Solves A x = b where the entries x[c] for c in `fixed` are prescribed: with I the free indices,
//   A_II x_I = b_I - A_IC x_C,
// A_II being factored once in the constructor. A must be symmetric positive semi-definite and A_II positive
// definite: for a Laplacian that means every connected component holds at least one fixed vertex (or A has
// a mass term, as M + tL does). A singular A_II is detected and reported as SolverFailure.
//
// Back end: CHOLMOD (supernodal LLT) where the library was built with it and the system is large, Eigen's
// SimplicialLLT otherwise (faster than SimplicialLDLT; measured: docs/tuning-log.md); SimplicialLLT is the
// faster of the two below a few tens of thousands of unknowns.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

namespace hskel {

enum class SolverBackend {
  automatic,         // CHOLMOD when available and the free system has >= cholmod_min_size unknowns
  simplicial_ldlt,   // Eigen::SimplicialLLT (the name is kept for compatibility)
  cholmod,           // CHOLMOD supernodal; SolverFailure if hskel was built without it
};

struct CholeskySolverOptions {
  SolverBackend backend = SolverBackend::automatic;  // [hskel]
  // With `automatic`, systems with at least this many free unknowns go to CHOLMOD [hskel].
  int cholmod_min_size = 60000;
  // A pivot below this fraction of the largest one marks A_II as singular [hskel].
  double singular_pivot_tolerance = 1e-12;
};

// A fill-reducing elimination order of the n unknowns of a matrix's full pattern (Eigen's approximate minimum
// degree): rank[i] is unknown i's position in it. One mesh's systems (the heat step, the Poisson steps, the
// harmonic function) are its Laplacian's pattern, or part of it, with different vertices fixed; the order of
// the free unknowns induced by the full one fills in no more than the full one does on them, so they share
// one ordering instead of each computing its own (the ordering is a large part of each factorisation;
// measured: docs/tuning-log.md). Throws InvalidInput for a non-square matrix.
Eigen::VectorXi elimination_order(const Eigen::SparseMatrix<double>& A);

class CholeskySolver {
 public:
  // A: n by n symmetric; fixed: distinct indices in [0, n) with prescribed values. order: an elimination
  // order of the n unknowns (elimination_order() of A or of a matrix whose pattern holds A's), or null (or
  // empty) to compute elimination_order(A) here; the free unknowns are factored in the order it induces. Throws InvalidInput for bad sizes or indices, SolverFailure if the
  // factorisation fails or A_II is singular.
  explicit CholeskySolver(const Eigen::SparseMatrix<double>& A, std::vector<int> fixed = {},
                          const CholeskySolverOptions& options = {}, const Eigen::VectorXi* order = nullptr);
  ~CholeskySolver();
  CholeskySolver(CholeskySolver&&) noexcept;
  CholeskySolver& operator=(CholeskySolver&&) noexcept;

  // x with x[fixed[k]] = fixed_values[k] and A_II x_I = b_I - A_IC x_C. b has n entries (an empty b means
  // zero); fixed_values has fixed().size() entries (empty = zeros). Throws SolverFailure if the solve
  // fails or produces non-finite values, InvalidInput on size mismatch.
  Eigen::VectorXd solve(const Eigen::VectorXd& b, const Eigen::VectorXd& fixed_values = {}) const;
  // Column by column, with one column of fixed values per right-hand side.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B, const Eigen::MatrixXd& fixed_values) const;

  int size() const { return n_; }
  const std::vector<int>& fixed() const { return fixed_; }
  // "simplicial_llt" or "cholmod".
  std::string backend_name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int n_ = 0;
  std::vector<int> fixed_;
};

}  // namespace hskel
