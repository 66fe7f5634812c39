#include "hskel/peer/mcf_skeleton.h"

#include <gtest/gtest.h>

#include "hskel/core/error.h"
#include "hskel/synth/synthetic_figure.h"
#include "test_support.h"

namespace hskel {
namespace {

TEST(McfSkeleton, CurveSkeletonOfTheSyntheticFigureRunsInsideAlongItsBones) {
  SyntheticFigureOptions o;
  o.num_poses = 1;
  o.cell_size = 0.04;
  const SyntheticFigure fig = synthetic_figure(o);
  const SyntheticPose& pose = fig.poses[0];
  const Skeleton s = mcf_skeleton(pose.mesh);
  ASSERT_GT(s.joints.rows(), 5);
  ASSERT_FALSE(s.bones.empty());
  const double diag = pose.mesh.bbox_diagonal();
  // Every skeleton node lies inside (or on) the surface.
  for (int i = 0; i < s.joints.rows(); ++i) EXPECT_LT(fig.signed_distance(0, s.joints.row(i).transpose()), 0.01 * diag);
  // Every true joint is near the curve skeleton.
  for (int j = 0; j < pose.joints.rows(); ++j) {
    double best = 1e300;
    for (const auto& [a, b] : s.bones)
      best = std::min(best, point_segment_distance(pose.joints.row(j).transpose(), s.joints.row(a).transpose(),
                                                   s.joints.row(b).transpose()));
    EXPECT_LT(best, 0.06 * diag) << fig.joint_names[j];
  }
}

TEST(McfSkeleton, HolesAreFilledAndTheCylinderSkeletonIsItsAxis) {
  const Skeleton s = mcf_skeleton(test::open_cylinder(0.3, 3.0, 24, 30));
  ASSERT_GT(s.joints.rows(), 2);
  for (int i = 0; i < s.joints.rows(); ++i) EXPECT_LT(s.joints.row(i).head<2>().norm(), 0.1);
}

TEST(McfSkeleton, NonManifoldInputIsRejected) {
  Eigen::MatrixX3d V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
  Eigen::MatrixX3i F(3, 3);
  F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  EXPECT_THROW(mcf_skeleton(Mesh(V, F)), InvalidInput);
}

}  // namespace
}  // namespace hskel
