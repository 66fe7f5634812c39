#include "hskel/skeleton/fit_joints.h"

#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <random>

#include "skeleton/fit_joints_costs.h"

#include "hskel/core/error.h"

namespace hskel {
namespace {

// A three-joint arm (shoulder-elbow-wrist) bent differently in each pose, its "skin" a ring of points of
// radius 0.1 around each bone; the initial joints are the truth plus noise, so lengths differ per pose.
struct Arm {
  std::vector<Eigen::MatrixX3d> truth;
  FitJointsInput input;
};

Arm make_arm(int poses, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  Arm arm;
  arm.input.parent = {-1, 0, 1};
  const double l1 = 1.0, l2 = 0.8;
  std::vector<std::vector<std::pair<int, Eigen::MatrixX3d>>> curves_per_pose;
  for (int k = 0; k < poses; ++k) {
    const double bend = 0.25 * M_PI * k / std::max(1, poses - 1);
    const Eigen::Vector3d s(0.1 * k, 0, 0);
    const Eigen::Vector3d e = s + l1 * Eigen::Vector3d(1, 0, 0);
    const Eigen::Vector3d w = e + l2 * Eigen::Vector3d(std::cos(bend), std::sin(bend), 0);
    Eigen::MatrixX3d J(3, 3);
    J << s.transpose(), e.transpose(), w.transpose();
    arm.truth.push_back(J);
    Eigen::MatrixX3d init = J;
    for (int j = 0; j < 3; ++j)
      for (int d = 0; d < 3; ++d) init(j, d) += n(rng);
    arm.input.initial.push_back(init);
  }
  // 10 rings per bone, 12 points each.
  for (int bone = 1; bone <= 2; ++bone)
    for (int r = 1; r <= 9; ++r) {
      FitJointsInput::Curve c;
      c.bone = bone;
      for (int k = 0; k < poses; ++k) {
        const Eigen::Vector3d a = arm.truth[k].row(bone - 1), b = arm.truth[k].row(bone);
        const Eigen::Vector3d axis = (b - a).normalized();
        const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
        Eigen::MatrixX3d P(12, 3);
        for (int i = 0; i < 12; ++i) {
          const double t = 2 * M_PI * i / 12;
          P.row(i) = (a + (b - a) * r / 10.0 + 0.1 * (std::cos(t) * u + std::sin(t) * v)).transpose();
        }
        c.points.push_back(P);
      }
      arm.input.curves.push_back(c);
    }
  return arm;
}

TEST(FitJoints, BoneLengthsEqualAcrossPosesAndJointsImprove) {
  const Arm arm = make_arm(5, 0.03, 11);
  const FitJointsResult r = fit_joints(arm.input);
  EXPECT_LT(r.max_relative_length_spread, 1e-9);
  EXPECT_LE(r.final_cost, r.initial_cost);
  double err_init = 0.0, err_fit = 0.0;
  for (size_t k = 0; k < arm.truth.size(); ++k) {
    err_init += (arm.input.initial[k] - arm.truth[k]).rowwise().norm().sum();
    err_fit += (r.joints[k] - arm.truth[k]).rowwise().norm().sum();
  }
  EXPECT_LT(err_fit, err_init);
  EXPECT_NEAR(r.bone_length[1], 1.0, 0.05);
  EXPECT_NEAR(r.bone_length[2], 0.8, 0.05);
}

TEST(FitJoints, ExactInputStaysPut) {
  const Arm arm = make_arm(3, 0.0, 1);
  const FitJointsResult r = fit_joints(arm.input);
  for (size_t k = 0; k < arm.truth.size(); ++k) EXPECT_LT((r.joints[k] - arm.truth[k]).norm(), 1e-6);
}

// Every pose's skin-to-bone distances are held to a level shared by all poses, not to one pose's: no pose is the
// hub the others follow, so the answer cannot depend on the order the poses come in. (With the SPEC's form,
// each pose against pose 0, this reordering moved the joints by up to 0.0077 on this arm of bones 1 and 0.8 long.)
TEST(FitJoints, TheAnswerDoesNotDependOnThePosesOrder) {
  const Arm arm = make_arm(4, 0.03, 5);
  FitJointsOptions o;
  o.function_tolerance = 1e-14;
  o.max_iterations = 1000;
  const std::vector<int> order{2, 3, 0, 1};
  FitJointsInput shuffled = arm.input;
  for (size_t i = 0; i < order.size(); ++i) {
    shuffled.initial[i] = arm.input.initial[order[i]];
    for (size_t c = 0; c < arm.input.curves.size(); ++c)
      shuffled.curves[c].points[i] = arm.input.curves[c].points[order[i]];
  }
  const FitJointsResult a = fit_joints(arm.input, o), b = fit_joints(shuffled, o);
  double worst = 0.0;
  for (size_t i = 0; i < order.size(); ++i)
    worst = std::max(worst, (b.joints[i] - a.joints[order[i]]).rowwise().norm().maxCoeff());
  // The isocurves take part: without them (the prior and the shared lengths alone) the joints are elsewhere, so
  // the order-independence is not that of a problem the data term has dropped out of.
  FitJointsInput prior_only = arm.input;
  prior_only.curves.clear();
  const FitJointsResult p = fit_joints(prior_only, o);
  double data_moves = 0.0;
  for (size_t k = 0; k < order.size(); ++k)
    data_moves = std::max(data_moves, (p.joints[k] - a.joints[k]).rowwise().norm().maxCoeff());
  std::printf("joints moved by reordering the poses: %.2e; by the isocurve terms: %.2e\n", worst, data_moves);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(data_moves, 1e-3);
}

// The analytic Jacobians of the stage-7 costs against central numeric differences (Ceres' GradientChecker), at
// random parameters of a bone 3 deep in the tree.
TEST(FitJoints, AnalyticJacobiansMatchNumericDifferences) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int P = 3;
  auto random_points = [&](int n) {
    Eigen::MatrixX3d pts(n, 3);
    for (int i = 0; i < n; ++i) pts.row(i) << 0.5 + u(rng), 0.4 * u(rng), 0.4 * u(rng) + 1.2;
    return pts;
  };
  std::vector<std::vector<double>> storage;
  auto add_vec3 = [&]() {
    Eigen::Vector3d v(u(rng), u(rng), u(rng));
    v.normalize();
    storage.push_back({v.x(), v.y(), v.z()});
  };
  storage.push_back({u(rng), u(rng), u(rng)});  // root
  for (int s = 0; s < P; ++s) add_vec3();
  for (int s = 0; s < P; ++s) storage.push_back({0.5 + 0.3 * std::abs(u(rng))});
  storage.push_back({0.4});  // the curve's level
  std::vector<double*> params;
  for (auto& b : storage) params.push_back(b.data());

  // CurveDistanceToLevel takes [root, dir x P, length x P, level].
  const detail::CurveDistanceToLevel curve(P, random_points(10));
  ceres::NumericDiffOptions nd;
  // Small first step: the distance to a segment has kinks where the closest point reaches an end.
  nd.ridders_relative_initial_step_size = 1e-5;
  const std::vector<const ceres::Manifold*>* ambient = nullptr;  // Jacobians in the ambient coordinates
  ceres::GradientChecker curve_check(&curve, ambient, nd);
  ceres::GradientChecker::ProbeResults result;
  EXPECT_TRUE(curve_check.Probe(params.data(), 1e-6, &result)) << result.error_log;

  // StayNearInitial takes [root, dir x P, length x P].
  const detail::StayNearInitial prior(P, Eigen::Vector3d(0.3, -0.2, 0.9), 0.7);
  ceres::GradientChecker prior_check(&prior, ambient, nd);
  EXPECT_TRUE(prior_check.Probe(params.data(), 1e-6, &result)) << result.error_log;
}

TEST(FitJoints, InvalidTreesThrow) {
  FitJointsInput in;
  in.parent = {-1, -1};
  in.initial = {Eigen::MatrixX3d::Zero(2, 3)};
  EXPECT_THROW(fit_joints(in), InvalidInput);
  in.parent = {1, 0};
  EXPECT_THROW(fit_joints(in), InvalidInput);
  in.parent = {-1, 0};
  in.initial = {Eigen::MatrixX3d::Zero(3, 3)};
  EXPECT_THROW(fit_joints(in), InvalidInput);
}

}  // namespace
}  // namespace hskel
