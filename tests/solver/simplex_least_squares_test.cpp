// The simplex-constrained least squares of skin-weight fitting, against brute force over every support on random
// problems, and its failure paths.
#include "hskel/solver/simplex_least_squares.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <limits>
#include <random>

#include "hskel/core/error.h"

namespace hskel {
namespace {

// The optimum by enumeration: for every support S, the equality-constrained optimum on S, kept when it is >= 0.
double brute_force(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double lambda, const Eigen::VectorXd& w0) {
  const int n = static_cast<int>(A.cols());
  double best = std::numeric_limits<double>::infinity();
  for (int mask = 1; mask < (1 << n); ++mask) {
    std::vector<int> S;
    for (int j = 0; j < n; ++j)
      if (mask & (1 << j)) S.push_back(j);
    const int m = static_cast<int>(S.size());
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(m + 1, m + 1);
    Eigen::VectorXd r(m + 1);
    const Eigen::MatrixXd Q = A.transpose() * A + lambda * Eigen::MatrixXd::Identity(n, n);
    const Eigen::VectorXd c = A.transpose() * b + lambda * w0;
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j) K(i, j) = Q(S[i], S[j]);
      K(i, m) = K(m, i) = 1.0;
      r[i] = c[S[i]];
    }
    r[m] = 1.0;
    const Eigen::VectorXd z = K.fullPivLu().solve(r);
    if ((K * z - r).norm() > 1e-9) continue;
    Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
    bool ok = true;
    for (int i = 0; i < m; ++i) ok &= z[i] >= -1e-12, w[S[i]] = z[i];
    if (!ok) continue;
    best = std::min(best, (A * w - b).squaredNorm() + lambda * (w - w0).squaredNorm());
  }
  return best;
}

TEST(SimplexLeastSquares, MatchesBruteForceOnRandomProblems) {
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 7, m = 3 + trial % 11;
    Eigen::MatrixXd A(m, n);
    Eigen::VectorXd b(m), w0 = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < m; ++i) {
      b[i] = gauss(rng);
      for (int j = 0; j < n; ++j) A(i, j) = gauss(rng);
    }
    if (trial % 4 == 3) A.col(0) = A.col(n - 1);  // rank-deficient
    const double lambda = trial % 3 == 0 ? 0.0 : 0.3;
    if (lambda > 0.0) {
      for (int j = 0; j < n; ++j) w0[j] = std::abs(gauss(rng));
      w0 /= w0.sum();
    }
    const SimplexLeastSquaresResult r = simplex_least_squares(A, b, lambda, w0);
    ASSERT_TRUE(r.converged) << "trial " << trial;
    EXPECT_GE(r.w.minCoeff(), 0.0) << "trial " << trial;
    EXPECT_NEAR(r.w.sum(), 1.0, 1e-12) << "trial " << trial;
    const double best = brute_force(A, b, lambda, w0);
    EXPECT_NEAR(r.objective, best, 1e-9 * (1.0 + best)) << "trial " << trial << " n " << n;
  }
}

TEST(SimplexLeastSquares, RecoversExactConvexCombination) {
  Eigen::MatrixXd A(6, 4);
  A << 1, 0, 0, 2, 0, 1, 0, 1, 0, 0, 1, 3, 1, 1, 0, 0, 0, 1, 1, 1, 2, 0, 1, 0;
  const Eigen::Vector4d truth(0.2, 0.0, 0.5, 0.3);
  const SimplexLeastSquaresResult r = simplex_least_squares(A, A * truth);
  EXPECT_LT((r.w - truth).norm(), 1e-10);
  EXPECT_LT(r.objective, 1e-18);
}

TEST(SimplexLeastSquares, BadInputThrows) {
  EXPECT_THROW(simplex_least_squares(Eigen::MatrixXd(3, 0), Eigen::VectorXd(3)), InvalidInput);
  EXPECT_THROW(simplex_least_squares(Eigen::MatrixXd::Ones(3, 2), Eigen::VectorXd(2)), InvalidInput);
  EXPECT_THROW(simplex_least_squares(Eigen::MatrixXd::Ones(3, 2), Eigen::VectorXd::Ones(3), -1.0), InvalidInput);
  EXPECT_THROW(simplex_least_squares(Eigen::MatrixXd::Ones(3, 2), Eigen::VectorXd::Ones(3), 1.0, Eigen::VectorXd(3)),
               InvalidInput);
  Eigen::MatrixXd nan = Eigen::MatrixXd::Ones(3, 2);
  nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(simplex_least_squares(nan, Eigen::VectorXd::Ones(3)), InvalidInput);
}

}  // namespace
}  // namespace hskel
