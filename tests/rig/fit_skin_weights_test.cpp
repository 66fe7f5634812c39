// Weights fitted to exact linear-blend-skinning data come back; the sparsity and normalisation hold.
#include "hskel/rig/fit_skin_weights.h"

#include <gtest/gtest.h>

#include <random>

#include "hskel/core/error.h"
#include "hskel/rig/linear_blend_skinning.h"

namespace hskel {
namespace {

TEST(FitSkinWeights, RecoverTheWeightsOfExactSkinning) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int B = 5, K = 6, n = 200;
  std::vector<std::vector<RigidTransform>> T(K, std::vector<RigidTransform>(B));
  for (auto& pose : T)
    for (auto& t : pose) {
      t.R = Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
      t.t = Eigen::Vector3d(u(rng), u(rng), u(rng));
    }
  Eigen::MatrixX3d V(n, 3);
  SkinWeights truth, prior;
  truth.influence.setConstant(n, 4, -1), truth.weight.setZero(n, 4);
  prior.influence.setConstant(n, 4, -1), prior.weight.setZero(n, 4);
  for (int v = 0; v < n; ++v) {
    V.row(v) << u(rng), u(rng), u(rng);
    const int a = v % B, b = (v + 1) % B;  // two neighbouring bones
    const double w = 0.5 * (u(rng) + 1.0);
    truth.influence(v, 0) = a, truth.weight(v, 0) = w, truth.influence(v, 1) = b, truth.weight(v, 1) = 1.0 - w;
    prior.influence(v, 0) = a, prior.weight(v, 0) = 1.0;  // the prior knows one of them
  }
  std::vector<Eigen::MatrixX3d> Y;
  for (int k = 0; k < K; ++k) Y.push_back(linear_blend_skinning(V, truth, T[k]));
  std::vector<std::vector<int>> adjacency(B);
  for (int b = 0; b < B; ++b) adjacency[b] = {(b + 1) % B, (b + B - 1) % B};
  FitSkinWeightsOptions o;
  o.lambda = 0.0;
  const SkinWeights w = fit_skin_weights(V, T, Y, prior, adjacency, 1.0, o);
  for (int v = 0; v < n; ++v) {
    Eigen::VectorXd dense = Eigen::VectorXd::Zero(B), want = Eigen::VectorXd::Zero(B);
    for (int c = 0; c < 4; ++c) {
      if (w.influence(v, c) >= 0) dense[w.influence(v, c)] += w.weight(v, c);
      if (truth.influence(v, c) >= 0) want[truth.influence(v, c)] += truth.weight(v, c);
    }
    EXPECT_LT((dense - want).cwiseAbs().maxCoeff(), 1e-8) << "vertex " << v;
    EXPECT_NEAR(w.weight.row(v).sum(), 1.0, 1e-12);
  }
  for (int k = 0; k < K; ++k) EXPECT_LT((linear_blend_skinning(V, w, T[k]) - Y[k]).norm(), 1e-7);
}

TEST(FitSkinWeights, AtMostTheAllowedNumberOfInfluences) {
  const int B = 8, n = 50;
  std::vector<std::vector<RigidTransform>> T(3, std::vector<RigidTransform>(B));
  for (int k = 0; k < 3; ++k)
    for (int b = 0; b < B; ++b) T[k][b].t = Eigen::Vector3d(k * std::cos(b), k * std::sin(b), 0.1 * b * k);
  Eigen::MatrixX3d V = Eigen::MatrixX3d::Random(n, 3);
  SkinWeights prior;
  prior.influence.setConstant(n, 4, -1), prior.weight.setZero(n, 4);
  for (int v = 0; v < n; ++v) prior.influence(v, 0) = 0, prior.weight(v, 0) = 1.0;
  std::vector<Eigen::MatrixX3d> Y(3, Eigen::MatrixX3d::Random(n, 3));
  std::vector<std::vector<int>> all(B);
  for (int b = 0; b < B; ++b)
    for (int c = 0; c < B; ++c)
      if (c != b) all[b].push_back(c);
  for (int m = 1; m <= 4; ++m) {
    FitSkinWeightsOptions o;
    o.max_influences = m;
    const SkinWeights w = fit_skin_weights(V, T, Y, prior, all, 1.0, o);
    for (int v = 0; v < n; ++v) {
      int nonzero = 0;
      for (int c = 0; c < 4; ++c) nonzero += w.influence(v, c) >= 0 && w.weight(v, c) > 0.0;
      EXPECT_LE(nonzero, m);
      EXPECT_GE(w.weight.row(v).minCoeff(), 0.0);
      EXPECT_NEAR(w.weight.row(v).sum(), 1.0, 1e-12);
    }
  }
  FitSkinWeightsOptions bad;
  bad.max_influences = 5;
  EXPECT_THROW(fit_skin_weights(V, T, Y, prior, all, 1.0, bad), InvalidInput);
  EXPECT_THROW(fit_skin_weights(V, T, {}, prior, all, 1.0), InvalidInput);
}

}  // namespace
}  // namespace hskel
