// Joints on a limb that does not bend there: centre paths with known bends, moved rigidly or bent per pose.
#include "skeleton/drop_rigid_joints.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "hskel/core/error.h"
#include "test_support.h"

namespace hskel {
namespace {

constexpr int kPositions = 61;

// 61 centres, 0.01 apart, along x up to position `joint` and from there on `degrees` off straight in the xy
// plane.
std::vector<Eigen::Vector3d> bent_path(int joint, double degrees) {
  return test::bent_path(joint, degrees, kPositions);
}

// 61 centres along a quarter circle of radius 0.4 (a horn's curve), moved by `motion`, each displaced by up
// to `noise` in every coordinate.
std::vector<Eigen::Vector3d> horn_path(const Eigen::Isometry3d& motion, double noise, std::mt19937& rng) {
  std::uniform_real_distribution<double> jitter(-noise, noise);
  std::vector<Eigen::Vector3d> p;
  for (int q = 0; q < kPositions; ++q) {
    const double a = 0.5 * M_PI * q / (kPositions - 1);
    p.push_back(motion * Eigen::Vector3d(0.4 * std::sin(a), 0.4 * (1.0 - std::cos(a)), 0.0) +
                Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng)));
  }
  return p;
}

TEST(DropRigidJoints, BendChangeIsTheRangeOfTheBendOverThePoses) {
  // Straight stretches on either side of position 30: their axes meet at the bend itself, 0, 20 and 45
  // degrees.
  const std::vector<std::vector<Eigen::Vector3d>> paths{bent_path(30, 20.0), bent_path(30, 0.0),
                                                        bent_path(30, 45.0)};
  EXPECT_NEAR(bend_change_degrees({30}, 0, paths, 3), 45.0, 1e-9);
  EXPECT_EQ(drop_rigid_joints({30}, paths, 3, 6.0).kept, std::vector<int>{30});
  EXPECT_EQ(drop_rigid_joints({30}, paths, 3, 50.0).kept, std::vector<int>{});
  // Bent by 30 degrees in every pose, rotated as a whole: no change, whatever the bend.
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  std::vector<Eigen::Vector3d> turned = bent_path(30, 30.0);
  for (auto& x : turned) x = turn * x + Eigen::Vector3d(1.0, -2.0, 0.5);
  EXPECT_NEAR(bend_change_degrees({30}, 0, {bent_path(30, 30.0), turned}, 2), 0.0, 1e-6);
  EXPECT_EQ(drop_rigid_joints({30}, {bent_path(30, 30.0), turned}, 2, 6.0).kept, std::vector<int>{});
}

TEST(DropRigidJoints, ARigidCurvedLimbLosesItsJointsThroughNoise) {
  // A horn curving by 90 degrees, moved rigidly in each of 4 poses, its centres a tenth of a step noisy: the
  // joints a noisy score put on it go, whatever its curve.
  std::mt19937 rng(7);
  std::vector<std::vector<Eigen::Vector3d>> paths;
  for (int k = 0; k < 4; ++k) {
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    motion.rotate(Eigen::AngleAxisd(0.4 * k, Eigen::Vector3d(0.3, 1.0, -0.2).normalized()));
    motion.pretranslate(Eigen::Vector3d(0.1 * k, 0.0, -0.05 * k));
    paths.push_back(horn_path(motion, 0.001, rng));
  }
  for (int joint : {20, 30, 45}) EXPECT_LT(bend_change_degrees({joint}, 0, paths, 4), 1.0) << joint;
  EXPECT_EQ(drop_rigid_joints({20, 45}, paths, 4, 6.0).kept, std::vector<int>{});
}

TEST(DropRigidJoints, OnlyTheRigidJointOfAChainGoes) {
  // A joint at 40 bending by 0 / 30 degrees and a rigid one at 20 (its stretches straight on in both poses).
  const std::vector<std::vector<Eigen::Vector3d>> paths{bent_path(40, 0.0), bent_path(40, 30.0)};
  EXPECT_NEAR(bend_change_degrees({20, 40}, 0, paths, 2), 0.0, 1e-9);
  EXPECT_NEAR(bend_change_degrees({20, 40}, 1, paths, 2), 30.0, 1e-9);
  const RigidJointDrop drop = drop_rigid_joints({20, 40}, paths, 2, 6.0);
  EXPECT_EQ(drop.kept, std::vector<int>{40});
  EXPECT_EQ(drop.dropped, std::vector<int>{20});
  ASSERT_EQ(drop.bend_changes.size(), 1u);
  EXPECT_NEAR(drop.bend_changes[0], 0.0, 1e-9);
  // The joint at 40 bends by 30 degrees measured from position 0 too, once the joint at 20 is gone.
  EXPECT_NEAR(bend_change_degrees({40}, 0, paths, 2), 30.0, 1e-9);
}

TEST(DropRigidJoints, ShortStretchesAndMirrorTwinsKeepTheirJoints) {
  // A stretch of 2 points (positions 58-60) has no axis: the joint stays.
  const std::vector<std::vector<Eigen::Vector3d>> straight{bent_path(30, 0.0), bent_path(30, 0.0)};
  EXPECT_EQ(bend_change_degrees({59}, 0, straight, 2), std::numeric_limits<double>::infinity());
  EXPECT_EQ(drop_rigid_joints({59}, straight, 2, 6.0).kept, std::vector<int>{59});
  EXPECT_EQ(drop_rigid_joints({30}, straight, 2, 6.0).kept, std::vector<int>{});
  // Two symmetric branches of two poses each: one rigid, its twin bending by 25 degrees. The largest counts.
  const std::vector<std::vector<Eigen::Vector3d>> twins{bent_path(30, 10.0), bent_path(30, 10.0),
                                                        bent_path(30, 0.0), bent_path(30, 25.0)};
  EXPECT_NEAR(bend_change_degrees({30}, 0, twins, 2), 25.0, 1e-9);
  EXPECT_EQ(drop_rigid_joints({30}, twins, 2, 6.0).kept, std::vector<int>{30});
  // Off: nothing is dropped.
  EXPECT_EQ(drop_rigid_joints({30}, straight, 2, 0.0).kept, std::vector<int>{30});
}

TEST(DropRigidJoints, InvalidInputThrows) {
  const std::vector<std::vector<Eigen::Vector3d>> paths{bent_path(30, 0.0), bent_path(30, 10.0)};
  EXPECT_THROW(drop_rigid_joints({30}, paths, 3, 6.0), InvalidInput);          // not whole branches
  EXPECT_THROW(drop_rigid_joints({40, 30}, paths, 2, 6.0), InvalidInput);      // not increasing
  EXPECT_THROW(drop_rigid_joints({kPositions}, paths, 2, 6.0), InvalidInput);  // off the path
  EXPECT_THROW(drop_rigid_joints({30}, paths, 2, -1.0), InvalidInput);
  EXPECT_THROW(bend_change_degrees({30}, 1, paths, 2), InvalidInput);
  EXPECT_THROW(drop_rigid_joints({30}, {}, 2, 6.0), InvalidInput);  // joints but no paths
  EXPECT_TRUE(drop_rigid_joints({}, {}, 2, 6.0).kept.empty());
  std::vector<std::vector<Eigen::Vector3d>> uneven = paths;
  uneven[1].pop_back();
  EXPECT_THROW(drop_rigid_joints({30}, uneven, 2, 6.0), InvalidInput);
}

}  // namespace
}  // namespace hskel
