#include "hskel/eval/skeleton_metrics.h"

#include <gtest/gtest.h>

#include "hskel/core/error.h"

namespace hskel {
namespace {

TEST(SkeletonMetrics, ChamferJointToJointHandComputed) {
  Eigen::MatrixX3d A(2, 3), B(1, 3);
  A << 0, 0, 0, 2, 0, 0;
  B << 0, 1, 0;
  // A->B: (1 + sqrt(5)) / 2; B->A: 1. Symmetric mean: ((1 + sqrt 5)/2 + 1) / 2.
  EXPECT_NEAR(chamfer_joint_to_joint(A, B), ((1.0 + std::sqrt(5.0)) / 2.0 + 1.0) / 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(chamfer_joint_to_joint(A, A), 0.0);
  EXPECT_NEAR(mean_nearest_joint_distance(A, B), (1.0 + std::sqrt(5.0)) / 2.0, 1e-12);
  EXPECT_NEAR(mean_nearest_joint_distance(B, A), 1.0, 1e-12);
  EXPECT_THROW(mean_nearest_joint_distance(Eigen::MatrixX3d(0, 3), B), InvalidInput);
}

TEST(SkeletonMetrics, JointToBoneAndBoneToBoneOfParallelSegments) {
  // Two parallel unit bones at distance 0.5.
  Eigen::MatrixX3d a(2, 3), b(2, 3);
  a << 0, 0, 0, 1, 0, 0;
  b << 0, 0.5, 0, 1, 0.5, 0;
  const Skeleton A = skeleton_from_parents(a, {-1, 0}), B = skeleton_from_parents(b, {-1, 0});
  EXPECT_NEAR(chamfer_joint_to_bone(A, B), 0.5, 1e-12);
  EXPECT_NEAR(chamfer_bone_to_bone(A, B, 0.01), 0.5, 1e-12);
  // Shift one bone along its axis by 0.5: joints of A see B at 0.5 and at 0.5; bone points overlap partly.
  b << 0.5, 0, 0, 1.5, 0, 0;
  const Skeleton C = skeleton_from_parents(b, {-1, 0});
  EXPECT_NEAR(chamfer_joint_to_bone(A, C), 0.25, 1e-12);
  // Half of each bone's samples lie on the other (distance 0), the rest at a distance growing from 0 to
  // 0.5: mean = 0.5 * 0.25 = 0.125 per direction.
  EXPECT_NEAR(chamfer_bone_to_bone(A, C, 1e-3), 0.125, 1e-3);
}

TEST(SkeletonMetrics, HungarianMatchingPrecisionRecall) {
  Eigen::MatrixX3d pred(3, 3), truth(2, 3);
  pred << 0, 0, 0, 1, 0, 0, 5, 5, 5;
  truth << 0.1, 0, 0, 1.05, 0, 0;
  const JointMatching m = match_joints(pred, truth, 0.2);
  EXPECT_EQ(m.pairs.size(), 2u);
  EXPECT_NEAR(m.precision, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.recall, 1.0, 1e-12);
  EXPECT_NEAR(m.mean_error, 0.075, 1e-12);
  // A greedy nearest match would pair truth 0 with pred 1 here; the optimum pairs crosswise.
  Eigen::MatrixX3d p2(2, 3), t2(2, 3);
  p2 << 0, 0, 0, 1, 0, 0;
  t2 << 0.6, 0, 0, -0.5, 0, 0;
  const JointMatching m2 = match_joints(p2, t2, 1.0);
  ASSERT_EQ(m2.pairs.size(), 2u);
  EXPECT_EQ(m2.pairs[0], (std::pair<int, int>(0, 1)));
  EXPECT_EQ(m2.pairs[1], (std::pair<int, int>(1, 0)));
}

}  // namespace
}  // namespace hskel

namespace hskel {
namespace {

TEST(SkeletonMetrics, ScoreOfIdenticalSkeletonsIsPerfect) {
  Eigen::MatrixX3d j(3, 3);
  j << 0, 0, 0, 1, 0, 0, 1, 1, 0;
  const Skeleton s = skeleton_from_parents(j, {-1, 0, 1});
  const SkeletonScore sc = score_skeletons({s, s}, {s, s}, {2.0, 2.0});
  EXPECT_EQ(sc.poses, 2);
  EXPECT_DOUBLE_EQ(sc.cd_j2j, 0.0);
  EXPECT_NEAR(sc.cd_b2b, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(sc.precision, 1.0);
  EXPECT_DOUBLE_EQ(sc.recall, 1.0);
  // Shifting every joint by 0.1 along z: every distance is 0.1, i.e. 0.05 of the diagonal 2.
  Eigen::MatrixX3d k = j;
  k.col(2).array() += 0.1;
  const SkeletonScore sh = score_skeletons({skeleton_from_parents(k, {-1, 0, 1})}, {s}, {2.0});
  EXPECT_NEAR(sh.cd_j2j, 0.05, 1e-12);
  EXPECT_NEAR(sh.cd_j2b, 0.05, 1e-12);
  EXPECT_NEAR(sh.cd_b2b, 0.05, 1e-12);
  EXPECT_NEAR(sh.j2j_truth_to_predicted, 0.05, 1e-12);
  EXPECT_NEAR(sh.j2j_predicted_to_truth, 0.05, 1e-12);
  EXPECT_THROW(score_skeletons({s}, {s, s}, {1.0}), InvalidInput);
}

TEST(SkeletonMetrics, AnExtraLimbRaisesOnlyThePredictedToTruthDirection) {
  // The truth: a chain of three joints. Ours: the same chain and a branch of two joints the rig leaves out,
  // 1 and 2 from the truth's nearest joint (like a horn). Diagonal 2, two poses (the same in both).
  Eigen::MatrixX3d t(3, 3), p(5, 3);
  t << 0, 0, 0, 1, 0, 0, 1, 1, 0;
  p << 0, 0, 0, 1, 0, 0, 1, 1, 0, 1, 2, 0, 1, 3, 0;
  const Skeleton truth = skeleton_from_parents(t, {-1, 0, 1});
  const Skeleton ours = skeleton_from_parents(p, {-1, 0, 1, 2, 3});
  const SkeletonScore sc = score_skeletons({ours, ours}, {truth, truth}, {2.0, 2.0});
  EXPECT_NEAR(sc.j2j_truth_to_predicted, 0.0, 1e-12);
  EXPECT_NEAR(sc.j2j_predicted_to_truth, (1.0 + 2.0) / 5.0 / 2.0, 1e-12);  // 0.3
  EXPECT_NEAR(sc.cd_j2j, 0.5 * (0.0 + 0.3), 1e-12);
  // Swapped roles: the rig has the branch and we do not.
  const SkeletonScore sw = score_skeletons({truth}, {ours}, {2.0});
  EXPECT_NEAR(sw.j2j_truth_to_predicted, 0.3, 1e-12);
  EXPECT_NEAR(sw.j2j_predicted_to_truth, 0.0, 1e-12);
}

}  // namespace
}  // namespace hskel
