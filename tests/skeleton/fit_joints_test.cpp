#include "hskel/skeleton/fit_joints.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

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
