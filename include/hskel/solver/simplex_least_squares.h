// Least squares over the probability simplex, the per-vertex problem of skinning-weight fitting:
//   minimise  |A w - b|^2 + lambda |w - w0|^2   subject to  w >= 0,  sum w = 1.
// A primal active-set method for the convex QP (Nocedal & Wright, Numerical Optimization, §16.5), exact in finitely
// many steps. Hand-written: the project's dependencies offer no small dense QP solver (Ceres solves unconstrained or
// bounded problems, not this equality-and-bounds form), and the problems here have a handful of unknowns.
#pragma once

#include <Eigen/Core>

namespace hskel {

struct SimplexLeastSquaresResult {
  Eigen::VectorXd w;         // >= 0, sums to 1
  double objective = 0.0;    // |A w - b|^2 + lambda |w - w0|^2
  int iterations = 0;
  bool converged = false;    // false: the iteration limit was reached (w is still feasible)
};

// A: m by n (n >= 1), b: m; w0: n or empty (then lambda must be 0 or w0 is taken as 0). Throws InvalidInput for
// mismatched sizes, n = 0, a negative or non-finite lambda, or non-finite entries.
SimplexLeastSquaresResult simplex_least_squares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                                double lambda = 0.0, const Eigen::VectorXd& w0 = {});

}  // namespace hskel
