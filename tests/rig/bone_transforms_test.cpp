// Per-bone transforms: they take both ends of every bone to the pose's joints, and recover a known twist about the bone
// from corresponding points; the §4.2 pose parameters of a known pose.
#include "hskel/rig/bone_transforms.h"

#include <gtest/gtest.h>

#include "hskel/core/error.h"
#include "hskel/rig/reroot_skeleton.h"

namespace hskel {
namespace {

// A chain 0 -> 1 -> 2 along x, posed by rotating bone 1->2 about joint 1 by `R`.
RigSkeleton posed_chain(const Eigen::Matrix3d& R) {
  RigSkeleton s;
  s.names = {"a", "b", "c"};
  s.parent = {-1, 0, 1};
  Eigen::MatrixX3d P0(3, 3);
  P0 << 0, 0, 0, 1, 0, 0, 2, 0, 0;
  Eigen::MatrixX3d P1 = P0;
  P1.row(2) = (P0.row(1).transpose() + R * (P0.row(2) - P0.row(1)).transpose()).transpose();
  s.joints = {P0, P1};
  return s;
}

TEST(BoneTransforms, RecoverSwingAndTwistFromCorrespondingPoints) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 0.5, 0.8).normalized())).toRotationMatrix();
  const RigSkeleton s = posed_chain(R);
  const std::vector<int> bones = rig_bones(s);
  ASSERT_EQ(bones, (std::vector<int>{1, 2}));
  // Points around the second bone, moved by the true rotation about joint 1; the first bone does not move.
  std::vector<InfluencePoints> pts(2);
  const int n = 12;
  pts[1].reference.resize(n, 3), pts[1].target.resize(n, 3), pts[1].weight.setOnes(n);
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    const Eigen::Vector3d x(1.2 + 0.05 * i, 0.1 * std::cos(a), 0.2 * std::sin(a));  // an elliptic section
    pts[1].reference.row(i) = x.transpose();
    pts[1].target.row(i) = (Eigen::Vector3d(1, 0, 0) + R * (x - Eigen::Vector3d(1, 0, 0))).transpose();
  }
  pts[0].reference.resize(0, 3), pts[0].target.resize(0, 3), pts[0].weight.resize(0);
  const std::vector<RigidTransform> T = bone_transforms(s, bones, 0, 1, pts);
  EXPECT_LT((T[1].R - R).norm(), 1e-12);
  EXPECT_LT((T[0].R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  for (int b = 0; b < 2; ++b) {
    const int c = bones[b], p = s.parent[c];
    EXPECT_LT((T[b].apply(s.joints[0].row(p).transpose()) - s.joints[1].row(p).transpose()).norm(), 1e-12);
    EXPECT_LT((T[b].apply(s.joints[0].row(c).transpose()) - s.joints[1].row(c).transpose()).norm(), 1e-12);
  }
  // §4.2: joint c turns by R in b's frame (b does not turn), and the parent's rotation misses c's position.
  const auto params = pose_parameters(s, bones, {bone_transforms(s, bones, 0, 0, pts), T}, 0);
  EXPECT_LT(params[1][2].local_rotation.angularDistance(Eigen::Quaterniond(R)), 1e-12);
  EXPECT_LT(params[1][1].local_rotation.angularDistance(Eigen::Quaterniond::Identity()), 1e-12);
  EXPECT_GT(params[1][2].offset_residual, 0.1);
  EXPECT_NEAR(params[0][2].offset_residual, 0.0, 1e-12);
}

TEST(BoneTransforms, MismatchedSizesThrow) {
  const RigSkeleton s = posed_chain(Eigen::Matrix3d::Identity());
  EXPECT_THROW(bone_transforms(s, rig_bones(s), 0, 1, {}), InvalidInput);
  EXPECT_THROW(bone_transforms(s, rig_bones(s), 0, 5, std::vector<InfluencePoints>(2)), InvalidInput);
}

TEST(RerootSkeleton, TheCentralJunctionIsTheRootAndEveryBoneIsKept) {
  // A star: a body 0-1-2 with legs 3, 4 at joint 2 and a head chain 5-6 at joint 0... as parents from the head tip.
  RigSkeleton s;
  s.names = {"nose", "neck", "pelvis", "leg_l", "leg_r", "tail"};
  s.parent = {-1, 0, 1, 2, 2, 2};
  Eigen::MatrixX3d P(6, 3);
  P << 0, 3, 0, 0, 2, 0, 0, 0, 0, 1, -1, 0, -1, -1, 0, 0, -1, -1;
  s.joints = {P};
  const int root = rig_root(s);
  EXPECT_EQ(s.names[root], "pelvis");
  EXPECT_EQ(rig_root(s, 0, "neck"), 1);
  EXPECT_THROW(rig_root(s, 0, "knee"), InvalidInput);
  const RigSkeleton r = reroot_skeleton(s, root);
  EXPECT_EQ(r.parent[root], -1);
  EXPECT_EQ(r.parent[1], 2);
  EXPECT_EQ(r.parent[0], 1);
  // The same undirected bones.
  auto edges = [](const RigSkeleton& x) {
    std::set<std::pair<int, int>> e;
    for (int j = 0; j < x.num_joints(); ++j)
      if (x.parent[j] >= 0) e.insert({std::min(j, x.parent[j]), std::max(j, x.parent[j])});
    return e;
  };
  EXPECT_EQ(edges(r), edges(s));
  EXPECT_EQ(breadth_first_order(r).front(), root);
  EXPECT_EQ(breadth_first_order(r).size(), 6u);
}

}  // namespace
}  // namespace hskel
