// A joint where a bone leaves its limb: centre paths with a known curl.
#include "skeleton/worst_exiting_bone.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hskel/core/error.h"

namespace hskel {
namespace {

constexpr int kPositions = 41;

// 41 centres along an arc of `degrees` in the xy plane, of chord length 1 (straight: along x).
std::vector<Eigen::Vector3d> arc_path(double degrees) {
  std::vector<Eigen::Vector3d> p;
  const double theta = degrees * M_PI / 180.0;
  for (int q = 0; q < kPositions; ++q) {
    const double u = static_cast<double>(q) / (kPositions - 1);
    if (theta == 0.0) {
      p.emplace_back(u, 0.0, 0.0);
      continue;
    }
    const double R = 0.5 / std::sin(theta / 2.0);  // chord 1
    const double a = -theta / 2.0 + u * theta;
    p.emplace_back(R * std::sin(a), R * std::cos(a) - R * std::cos(theta / 2.0), 0.0);
  }
  return p;
}

TEST(WorstExitingBone, ACurledPoseSplitsItsBoneAtTheMiddle) {
  // One pose straight, one curled by 120 degrees; the limb's radius is 0.05. The arc's sagitta is
  // R (1 - cos 60) = 0.2887 (R = 0.5 / sin 60), 5.77 radii from the chord; each half's is R (1 - cos 30) = 0.0774.
  const std::vector<std::vector<Eigen::Vector3d>> paths{arc_path(0.0), arc_path(120.0)};
  const std::vector<double> radius(kPositions, 0.05);
  const std::vector<bool> all(kPositions, true);
  const std::optional<ExitingBone> e = worst_exiting_bone({}, radius, all, paths, 2, 1.0, 20.0);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->from, 0);
  EXPECT_EQ(e->to, kPositions - 1);
  EXPECT_EQ(e->split, 20);
  const double R = 0.5 / std::sin(M_PI / 3.0);
  EXPECT_NEAR(e->deviation, R * (1.0 - std::cos(M_PI / 3.0)) / 0.05, 1e-9);
  EXPECT_NEAR(e->split_deviation, R * (1.0 - std::cos(M_PI / 6.0)) / 0.05, 1e-9);
  // The chords to the middle of the arc meet at 180 - 60 degrees; straight, at 180.
  EXPECT_NEAR(e->bend_range, 60.0, 1e-9);
  // Under the threshold: no split.
  EXPECT_FALSE(worst_exiting_bone({}, radius, all, paths, 2, 6.0, 20.0).has_value());
}

// 41 centres on two straight halves of length 0.5 meeting at position 20 at `degrees` off straight.
std::vector<Eigen::Vector3d> kinked_path(double degrees) {
  std::vector<Eigen::Vector3d> p;
  const double h = degrees * M_PI / 360.0;  // each half turns by half the angle
  for (int q = 0; q < kPositions; ++q) {
    const double u = 0.5 * std::abs(q - 20) / 20.0;
    p.emplace_back(q < 20 ? -u * std::cos(h) : u * std::cos(h), -u * std::sin(h), 0.0);
  }
  return p;
}

TEST(WorstExitingBone, OnlyAKinkThatOneJointStraightensIsSplit) {
  const std::vector<double> radius(kPositions, 0.05);
  const std::vector<bool> all(kPositions, true);
  // Bent by 60 degrees at the middle in one pose: the kink is 0.5 sin 30 = 0.25 off the chord, 5 radii; split
  // there, both halves are straight.
  const std::vector<std::vector<Eigen::Vector3d>> kink{kinked_path(0.0), kinked_path(60.0)};
  const std::optional<ExitingBone> e = worst_exiting_bone({}, radius, all, kink, 2, 1.0, 20.0, 0.5);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->split, 20);
  EXPECT_NEAR(e->deviation, 5.0, 1e-9);
  EXPECT_NEAR(e->split_deviation, 0.0, 1e-9);
  EXPECT_NEAR(e->bend_range, 60.0, 1e-9);
  // Curled evenly by 120 degrees: each half still leaves the chord by R (1 - cos 30) = 0.0774, 1.55 radii; one
  // joint does not straighten it, so none is added when the halves must come within half a radius.
  const std::vector<std::vector<Eigen::Vector3d>> curl{arc_path(0.0), arc_path(120.0)};
  EXPECT_TRUE(worst_exiting_bone({}, radius, all, curl, 2, 1.0, 20.0, 2.0).has_value());
  EXPECT_FALSE(worst_exiting_bone({}, radius, all, curl, 2, 1.0, 20.0, 0.5).has_value());
}

TEST(WorstExitingBone, ARigidCurveOrAStraightLimbIsNotSplit) {
  const std::vector<double> radius(kPositions, 0.05);
  const std::vector<bool> all(kPositions, true);
  // Curved alike in both poses (a horn): its bend never changes.
  const std::vector<std::vector<Eigen::Vector3d>> horn{arc_path(120.0), arc_path(120.0)};
  EXPECT_FALSE(worst_exiting_bone({}, radius, all, horn, 2, 1.0, 20.0).has_value());
  EXPECT_TRUE(worst_exiting_bone({}, radius, all, horn, 2, 1.0, 0.0).has_value());
  // Straight in both: nothing leaves the limb.
  const std::vector<std::vector<Eigen::Vector3d>> straight{arc_path(0.0), arc_path(0.0)};
  EXPECT_FALSE(worst_exiting_bone({}, radius, all, straight, 2, 1e-9, 0.0).has_value());
}

TEST(WorstExitingBone, TheWorstStretchOfAChainIsTheOneSplit) {
  // A joint at position 10 of the curled arc: the stretch 10-40 spans 90 degrees of it and leaves the limb further
  // than 0-10 (30 degrees).
  const std::vector<std::vector<Eigen::Vector3d>> paths{arc_path(0.0), arc_path(120.0)};
  const std::vector<double> radius(kPositions, 0.05);
  const std::vector<bool> all(kPositions, true);
  const std::optional<ExitingBone> e = worst_exiting_bone({10}, radius, all, paths, 2, 1.0, 20.0);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->from, 10);
  EXPECT_EQ(e->to, kPositions - 1);
  EXPECT_EQ(e->split, 25);
}

TEST(WorstExitingBone, ShrinkingTipSectionsAndMarginsDoNotCount) {
  const std::vector<std::vector<Eigen::Vector3d>> paths{arc_path(0.0), arc_path(40.0)};
  const std::vector<bool> all(kPositions, true);
  // The sagitta of 40 degrees: R (1 - cos 20) = 0.0882 (R = 0.5 / sin 20), 1.76 radii of 0.05, at the middle.
  const double sagitta = 0.5 / std::sin(M_PI / 9.0) * (1.0 - std::cos(M_PI / 9.0));
  // The last sections shrink to a point (a tip): position 39 is 0.0085 from the chord, 85 of its own radii, but
  // it is measured against half the median radius (0.34 of it).
  std::vector<double> radius(kPositions, 0.05);
  radius[39] = 1e-4, radius[40] = 0.0;
  const std::optional<ExitingBone> e = worst_exiting_bone({}, radius, all, paths, 2, 1.0, 0.0);
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(e->deviation, sagitta / 0.05, 1e-9);
  // The middle in a margin: only the positions outside it count, the deviation is smaller.
  std::vector<bool> margin = all;
  for (int q = 10; q <= 30; ++q) margin[q] = false;
  const std::optional<ExitingBone> m = worst_exiting_bone({}, std::vector<double>(kPositions, 0.05), margin, paths, 2,
                                                          0.0, 0.0);
  ASSERT_TRUE(m.has_value());
  EXPECT_LT(m->deviation, 0.8 * sagitta / 0.05);
  EXPECT_TRUE(m->split < 10 || m->split > 30);
}

TEST(WorstExitingBone, MismatchedInputsThrow) {
  const std::vector<std::vector<Eigen::Vector3d>> paths{arc_path(0.0), arc_path(120.0)};
  const std::vector<double> radius(kPositions, 0.05);
  const std::vector<bool> all(kPositions, true);
  EXPECT_THROW(worst_exiting_bone({}, radius, std::vector<bool>(3, true), paths, 2, 1.0, 0.0), InvalidInput);
  EXPECT_THROW(worst_exiting_bone({}, radius, all, paths, 3, 1.0, 0.0), InvalidInput);
  EXPECT_THROW(worst_exiting_bone({20, 10}, radius, all, paths, 2, 1.0, 0.0), InvalidInput);
  EXPECT_THROW(worst_exiting_bone({}, radius, all, {arc_path(0.0), {Eigen::Vector3d::Zero()}}, 2, 1.0, 0.0),
               InvalidInput);
}

}  // namespace
}  // namespace hskel
