// Internal: the cost functions of fit_joints (SPEC stage 7), with analytic Jacobians; in a header so that the
// tests can check the Jacobians against numeric differentiation (ceres::GradientChecker).
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace hskel::detail {

// Position of a joint: root + sum over the first n bones of its path of length * direction.
inline Eigen::Vector3d forward(double const* const* params, int root_block, int n, double const* const* lens) {
  Eigen::Vector3d out(params[root_block]);
  for (int s = 0; s < n; ++s) out += lens[s][0] * Eigen::Vector3d(params[root_block + 1 + s]);
  return out;
}

// Mean distance from `pts` to segment [a, b], and its gradient with respect to a and b. The closest point's
// parameter t need not be differentiated (envelope theorem: the distance is minimal in t, or t is clamped).
inline double mean_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::MatrixX3d& pts,
                            Eigen::Vector3d* ga, Eigen::Vector3d* gb) {
  const Eigen::Vector3d ab = b - a;
  const double ab2 = ab.squaredNorm();
  double sum = 0.0;
  ga->setZero(), gb->setZero();
  for (Eigen::Index i = 0; i < pts.rows(); ++i) {
    const Eigen::Vector3d ap = pts.row(i).transpose() - a;
    const double t = ab2 > 1e-30 ? std::clamp(ab.dot(ap) / ab2, 0.0, 1.0) : 0.0;
    const Eigen::Vector3d r = ap - t * ab;  // from the closest point to the sample
    const double d = std::sqrt(r.squaredNorm() + 1e-30);
    sum += d;
    *ga -= (1.0 - t) * r / d;
    *gb -= t * r / d;
  }
  const double n = static_cast<double>(std::max<Eigen::Index>(1, pts.rows()));
  *ga /= n, *gb /= n;
  return sum / n;
}

// Adds the chain rule of a joint position J = root + sum_{s<n} len_s dir_s, with dF/dJ = g, to the Jacobian
// rows of the root block, the first n direction blocks (of pose blocks starting at root_block) and the lengths.
inline void chain_joint(double const* const* params, double** jac, int root_block, int n, int len_block,
                        const Eigen::Matrix<double, -1, 3>& g, int residuals) {
  // Jacobians are row-major (residuals x block size).
  if (jac[root_block])
    for (int r = 0; r < residuals; ++r)
      for (int d = 0; d < 3; ++d) jac[root_block][3 * r + d] += g(r, d);
  for (int s = 0; s < n; ++s) {
    const double len = params[len_block + s][0];
    const Eigen::Map<const Eigen::Vector3d> dir(params[root_block + 1 + s]);
    if (double* J = jac[root_block + 1 + s])
      for (int r = 0; r < residuals; ++r)
        for (int d = 0; d < 3; ++d) J[3 * r + d] += len * g(r, d);
    if (double* J = jac[len_block + s])
      for (int r = 0; r < residuals; ++r) J[r] += g.row(r).dot(dir);
  }
}

inline void zero_jacobians(double** jac, const std::vector<int32_t>& sizes, int residuals) {
  for (size_t b = 0; b < sizes.size(); ++b)
    if (jac[b]) std::fill(jac[b], jac[b] + residuals * sizes[b], 0.0);
}

// Residual: (mean distance of the curve to its bone in pose k) - level, where the level is a parameter of the
// curve shared by every pose (at the optimum, the mean over the poses of that distance). With P bones on the path
// from the root to the bone's child joint, the blocks are [root_k, dir_k x P, length x P, level].
// Analytic Jacobian: the residual depends on the pose only through the bone's two end joints; it is faster
// than Ceres' dynamic autodiff for the same iterations and joints (measured: docs/tuning-log.md).
class CurveDistanceToLevel : public ceres::CostFunction {
 public:
  CurveDistanceToLevel(int path_len, Eigen::MatrixX3d pk) : P_(path_len), pk_(std::move(pk)) {
    set_num_residuals(1);
    for (int i = 0; i < P_ + 1; ++i) mutable_parameter_block_sizes()->push_back(3);
    for (int i = 0; i < P_ + 1; ++i) mutable_parameter_block_sizes()->push_back(1);
  }

  bool Evaluate(double const* const* params, double* residual, double** jac) const override {
    double const* const* lens = params + P_ + 1;
    const int len_block = P_ + 1, level_block = 2 * P_ + 1;
    Eigen::Vector3d ga, gb;
    const double dk = mean_distance(forward(params, 0, P_ - 1, lens), forward(params, 0, P_, lens), pk_, &ga, &gb);
    residual[0] = dk - params[level_block][0];
    if (!jac) return true;
    zero_jacobians(jac, parameter_block_sizes(), 1);
    // a = J(P - 1 bones), b = J(P bones): the shared prefix gets ga + gb, the last bone gb only.
    chain_joint(params, jac, 0, P_ - 1, len_block, ga.transpose(), 1);
    chain_joint(params, jac, 0, P_, len_block, gb.transpose(), 1);
    if (jac[level_block]) jac[level_block][0] = -1.0;
    return true;
  }

 private:
  int P_;
  Eigen::MatrixX3d pk_;
};

// sqrt(lambda) (J_j^k - Jhat_j^k); blocks [root, dir x P, length x P]. Analytic Jacobian (linear in root, and
// in each direction for fixed lengths).
class StayNearInitial : public ceres::CostFunction {
 public:
  StayNearInitial(int path_len, const Eigen::Vector3d& target, double weight)
      : P_(path_len), target_(target), weight_(weight) {
    set_num_residuals(3);
    for (int i = 0; i < P_ + 1; ++i) mutable_parameter_block_sizes()->push_back(3);
    for (int i = 0; i < P_; ++i) mutable_parameter_block_sizes()->push_back(1);
  }

  bool Evaluate(double const* const* params, double* residual, double** jac) const override {
    double const* const* lens = params + P_ + 1;
    Eigen::Map<Eigen::Vector3d> res(residual);
    res = weight_ * (forward(params, 0, P_, lens) - target_);
    if (!jac) return true;
    zero_jacobians(jac, parameter_block_sizes(), 3);
    chain_joint(params, jac, 0, P_, P_ + 1, weight_ * Eigen::Matrix3d::Identity(), 3);
    return true;
  }

 private:
  int P_;
  Eigen::Vector3d target_;
  double weight_;
};

}  // namespace hskel::detail
