#include "skeleton/group_mirror_twins.h"

#include <gtest/gtest.h>

#include "hskel/core/error.h"

namespace hskel {
namespace {

Extremity extremity(double geodesic, double poisson) {
  Extremity e;
  e.geodesic = geodesic;
  e.poisson = poisson;
  e.symmetry_group = 0;
  return e;
}

Eigen::VectorXd descriptor(double a, double b, double c) { return Eigen::Vector3d(a, b, c); }

TEST(GroupMirrorTwins, TwinsShareAValueWhateverTheirNeighboursDistances) {
  // The cheburashka's layout: ears 5.4% apart in distance to the source (over the paper's 5%), arms just beyond
  // one ear, feet farther. Distance groups would put one ear with the arms; twins pair ears, arms and feet.
  std::vector<Extremity> e{extremity(0.515, 5.2), extremity(0.543, 5.4), extremity(0.553, 6.0),
                           extremity(0.560, 5.8), extremity(0.719, 7.0), extremity(0.736, 7.2)};
  const std::vector<Eigen::VectorXd> q{descriptor(1.0, 2.0, 3.0),  descriptor(1.02, 2.03, 3.05),
                                       descriptor(2.0, 1.0, 1.5),  descriptor(2.01, 1.02, 1.52),
                                       descriptor(0.5, 0.8, 4.0),  descriptor(0.51, 0.79, 4.05)};
  EXPECT_EQ(group_mirror_twins(e, q, 0.05, 0.1), 3);
  EXPECT_EQ(e[0].symmetry_group, 0);
  EXPECT_EQ(e[1].symmetry_group, 0);
  EXPECT_EQ(e[2].symmetry_group, 1);
  EXPECT_EQ(e[3].symmetry_group, 1);
  EXPECT_EQ(e[4].symmetry_group, 2);
  EXPECT_EQ(e[5].symmetry_group, 2);
  // Values: each pair's mean p over the largest mean (the feet's 7.1).
  EXPECT_NEAR(e[0].value, 5.3 / 7.1, 1e-12);
  EXPECT_NEAR(e[1].value, 5.3 / 7.1, 1e-12);
  EXPECT_NEAR(e[2].value, 5.9 / 7.1, 1e-12);
  EXPECT_NEAR(e[4].value, 1.0, 1e-12);
}

TEST(GroupMirrorTwins, AnExtremityWithoutATwinKeepsItsOwnValue) {
  // A horse: hind hooves and the tail at nearly the same distance from the nose; the tail's descriptor differs.
  std::vector<Extremity> e{extremity(2.15, 9.0), extremity(2.17, 8.0), extremity(2.16, 9.2)};
  const std::vector<Eigen::VectorXd> q{descriptor(1.0, 2.0, 3.0), descriptor(1.5, 1.0, 3.5),
                                       descriptor(1.01, 2.02, 3.01)};
  EXPECT_EQ(group_mirror_twins(e, q, 0.05, 0.1), 1);
  EXPECT_EQ(e[0].symmetry_group, e[2].symmetry_group);
  EXPECT_NE(e[1].symmetry_group, e[0].symmetry_group);
  EXPECT_NEAR(e[0].value, 1.0, 1e-12);
  EXPECT_NEAR(e[1].value, 8.0 / 9.1, 1e-12);
  // Numbered by distance to the source: the hooves' group first (2.15), then the tail (2.17).
  EXPECT_EQ(e[0].symmetry_group, 0);
  EXPECT_EQ(e[1].symmetry_group, 1);
}

TEST(GroupMirrorTwins, AlikeDescriptorsFarApartInDistanceAreNoTwins) {
  std::vector<Extremity> e{extremity(1.0, 3.0), extremity(1.3, 4.0)};
  const std::vector<Eigen::VectorXd> q{descriptor(1.0, 2.0, 3.0), descriptor(1.0, 2.0, 3.0)};
  EXPECT_EQ(group_mirror_twins(e, q, 0.05, 0.1), 0);
  EXPECT_NE(e[0].symmetry_group, e[1].symmetry_group);
  EXPECT_NEAR(e[0].value, 0.75, 1e-12);
  // A looser distance tolerance pairs them.
  EXPECT_EQ(group_mirror_twins(e, q, 0.05, 0.35), 1);
  EXPECT_EQ(e[0].symmetry_group, e[1].symmetry_group);
  EXPECT_NEAR(e[0].value, 1.0, 1e-12);
}

TEST(GroupMirrorTwins, TheNearestDescriptorsPairFirst) {
  // b is near both a and c; b and c are nearer, so they pair and a stays alone.
  std::vector<Extremity> e{extremity(1.0, 1.0), extremity(1.01, 1.0), extremity(1.02, 1.0)};
  const std::vector<Eigen::VectorXd> q{descriptor(1.0, 1.0, 1.0), descriptor(1.03, 1.0, 1.0),
                                       descriptor(1.04, 1.0, 1.0)};
  EXPECT_EQ(group_mirror_twins(e, q, 0.05, 0.1), 1);
  EXPECT_EQ(e[1].symmetry_group, e[2].symmetry_group);
  EXPECT_NE(e[0].symmetry_group, e[1].symmetry_group);
}

TEST(GroupMirrorTwins, InvalidInputThrows) {
  std::vector<Extremity> e{extremity(1.0, 1.0), extremity(1.0, 1.0)};
  const std::vector<Eigen::VectorXd> one{descriptor(1.0, 1.0, 1.0)};
  const std::vector<Eigen::VectorXd> two{descriptor(1.0, 1.0, 1.0), descriptor(1.0, 1.0, 1.0)};
  EXPECT_THROW(group_mirror_twins(e, one, 0.05, 0.1), InvalidInput);
  EXPECT_THROW(group_mirror_twins(e, two, -0.05, 0.1), InvalidInput);
  EXPECT_THROW(group_mirror_twins(e, two, 0.05, std::nan("")), InvalidInput);
  // No positive Poisson value: the field is upside down.
  std::vector<Extremity> negative{extremity(1.0, -1.0), extremity(1.2, -2.0)};
  EXPECT_THROW(group_mirror_twins(negative, two, 0.05, 0.1), SolverFailure);
}

}  // namespace
}  // namespace hskel
