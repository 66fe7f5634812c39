#include "hskel/solver/simplex_least_squares.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <vector>

#include "hskel/core/error.h"

namespace hskel {

SimplexLeastSquaresResult simplex_least_squares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double lambda,
                                                const Eigen::VectorXd& w0) {
  const Eigen::Index n = A.cols();
  if (n < 1) throw InvalidInput("simplex_least_squares: A has no column");
  if (A.rows() != b.size()) throw InvalidInput("simplex_least_squares: A and b have different numbers of rows");
  if (w0.size() != 0 && w0.size() != n) throw InvalidInput("simplex_least_squares: w0 needs one entry per column");
  if (!(lambda >= 0.0 && std::isfinite(lambda))) throw InvalidInput("simplex_least_squares: lambda must be >= 0");
  if (!A.allFinite() || !b.allFinite() || !w0.allFinite())
    throw InvalidInput("simplex_least_squares: non-finite entries");
  const Eigen::VectorXd prior = w0.size() ? w0 : Eigen::VectorXd::Zero(n);
  const Eigen::MatrixXd Q = A.transpose() * A + lambda * Eigen::MatrixXd::Identity(n, n);
  const Eigen::VectorXd c = A.transpose() * b + lambda * prior;
  const double scale = std::max(Q.diagonal().cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
  const double tol = 1e-12 * scale;

  // Start at the best vertex of the simplex: one free index.
  Eigen::Index start = 0;
  for (Eigen::Index j = 1; j < n; ++j)
    if (Q(j, j) - 2.0 * c[j] < Q(start, start) - 2.0 * c[start]) start = j;
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  w[start] = 1.0;
  std::vector<bool> free(n, false);
  free[start] = true;

  SimplexLeastSquaresResult out;
  const int max_iterations = 50 * static_cast<int>(n) + 50;
  for (out.iterations = 0; out.iterations < max_iterations; ++out.iterations) {
    std::vector<Eigen::Index> F;
    for (Eigen::Index j = 0; j < n; ++j)
      if (free[j]) F.push_back(j);
    const Eigen::Index m = static_cast<Eigen::Index>(F.size());
    // KKT system of the equality-constrained problem on the free set: [Q_FF 1; 1' 0] [z; nu] = [c_F; 1].
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(m + 1, m + 1);
    Eigen::VectorXd r(m + 1);
    for (Eigen::Index i = 0; i < m; ++i) {
      for (Eigen::Index j = 0; j < m; ++j) K(i, j) = Q(F[i], F[j]);
      K(i, m) = K(m, i) = 1.0;
      r[i] = c[F[i]];
    }
    r[m] = 1.0;
    const Eigen::VectorXd sol = K.completeOrthogonalDecomposition().solve(r);
    Eigen::VectorXd p(m);
    for (Eigen::Index i = 0; i < m; ++i) p[i] = sol[i] - w[F[i]];
    if (p.norm() <= 1e-12) {
      // At the free set's optimum: optimal when every fixed index's multiplier (Qw - c)_i + nu is >= 0.
      const double nu = sol[m];
      const Eigen::VectorXd g = Q * w - c;
      Eigen::Index release = -1;
      double most = -tol;
      for (Eigen::Index j = 0; j < n; ++j)
        if (!free[j] && g[j] + nu < most) most = g[j] + nu, release = j;
      if (release < 0) {
        out.converged = true;
        break;
      }
      free[release] = true;
      continue;
    }
    // Step towards the free set's optimum, as far as the bounds allow.
    double alpha = 1.0;
    Eigen::Index block = -1;
    for (Eigen::Index i = 0; i < m; ++i)
      if (p[i] < 0.0) {
        const double a = -w[F[i]] / p[i];
        if (a < alpha) alpha = a, block = F[i];
      }
    for (Eigen::Index i = 0; i < m; ++i) w[F[i]] += alpha * p[i];
    if (block >= 0) {
      w[block] = 0.0;
      free[block] = false;
    }
  }
  // Exactly on the simplex.
  w = w.cwiseMax(0.0);
  w /= w.sum();
  out.w = w;
  out.objective = (A * w - b).squaredNorm() + lambda * (w - prior).squaredNorm();
  return out;
}

}  // namespace hskel
