// Joints placed at the bends of their branch: paths of centres with a known bend.
#include "skeleton/place_at_kinks.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hskel/core/error.h"
#include "test_support.h"

namespace hskel {
namespace {

using test::bent_path;
using test::turned_path;

std::vector<double> arc() {
  std::vector<double> s;
  for (int q = 0; q <= 40; ++q) s.push_back(0.01 * q);
  return s;
}

TEST(PlaceAtKinks, MaximumMovesToTheBendWithinReach) {
  // The reference pose is straight, the other bends by 60 degrees at position 25.
  const std::vector<std::vector<Eigen::Vector3d>> paths{bent_path(40, 0.0), bent_path(25, 60.0)};
  const std::vector<bool> all(41, true);
  EXPECT_EQ(place_at_kinks({22}, arc(), all, 0.05, 0.05, paths), (std::vector<int>{25}));
  // Within 0.02 of position 22 the nearest to the bend is 24.
  EXPECT_EQ(place_at_kinks({22}, arc(), all, 0.02, 0.02, paths), (std::vector<int>{24}));
  // The bend itself is in a margin: the next best position beside it.
  std::vector<bool> margin = all;
  margin[25] = false;
  const int moved = place_at_kinks({22}, arc(), margin, 0.05, 0.05, paths)[0];
  EXPECT_TRUE(moved == 24 || moved == 26) << moved;
  // Two bends, at 12 and 28: each maximum goes to its own, the other bounding its stretches.
  const std::vector<std::vector<Eigen::Vector3d>> two{bent_path(40, 0.0), turned_path({{12, 40.0}, {28, -50.0}})};
  EXPECT_EQ(place_at_kinks({10, 30}, arc(), all, 0.05, 0.05, two), (std::vector<int>{12, 28}));
  // A chain's joints move within chain_reach, a single joint within reach (here one position, 0.01).
  EXPECT_EQ(place_at_kinks({10, 30}, arc(), all, 0.5, 0.015, two), (std::vector<int>{11, 29}));
  EXPECT_EQ(place_at_kinks({22}, arc(), all, 0.015, 0.5, paths), (std::vector<int>{23}));
}

TEST(PlaceAtKinks, EvenlyBendingChainIsCutWhereverItsMaximaFall) {
  // A tail: straight in one pose, turning 3 degrees at every position in the other. Its score has no peak to
  // find, so two triangulations give two joints at different maxima. Placed together, the joints cut the chain
  // into the same three stretches from both, symmetric about its middle.
  std::vector<std::pair<int, double>> even;
  for (int q = 0; q < 40; ++q) even.emplace_back(q, 3.0);
  const std::vector<std::vector<Eigen::Vector3d>> paths{bent_path(40, 0.0), turned_path(even)};
  const std::vector<bool> all(41, true);
  const std::vector<int> a = place_at_kinks({12, 25}, arc(), all, 0.02, 0.06, paths);
  const std::vector<int> b = place_at_kinks({15, 28}, arc(), all, 0.02, 0.06, paths);
  EXPECT_EQ(a, b);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_LE(std::abs(a[0] + a[1] - 40), 1) << a[0] << " " << a[1];
  // With no chain reach the two joints stay at their maxima.
  EXPECT_EQ(place_at_kinks({12, 25}, arc(), all, 0.02, 0.0, paths), (std::vector<int>{12, 25}));
}

TEST(PlaceAtKinks, StraightBranchKeepsItsMaximum) {
  const std::vector<std::vector<Eigen::Vector3d>> paths{bent_path(40, 0.0), bent_path(40, 0.0)};
  EXPECT_EQ(place_at_kinks({17}, arc(), std::vector<bool>(41, true), 0.05, 0.05, paths), (std::vector<int>{17}));
  EXPECT_NEAR(line_residual(paths, 0, 40), 0.0, 1e-20);
  EXPECT_GT(line_residual({bent_path(20, 90.0)}, 0, 40), 1e-3);
  EXPECT_NEAR(line_residual({bent_path(20, 90.0)}, 0, 20), 0.0, 1e-20);  // the straight stretch before the bend
}

TEST(PlaceAtKinks, MismatchedSizesThrow) {
  const std::vector<std::vector<Eigen::Vector3d>> paths{bent_path(25, 60.0)};
  const std::vector<bool> all(41, true);
  EXPECT_THROW(place_at_kinks({22}, arc(), std::vector<bool>(40, true), 0.05, 0.05, paths), InvalidInput);
  EXPECT_THROW(place_at_kinks({22}, arc(), all, 0.05, 0.05, {bent_path(25, 60.0), {}}), InvalidInput);
  EXPECT_THROW(place_at_kinks({30, 22}, arc(), all, 0.05, 0.05, paths), InvalidInput);
  EXPECT_THROW(place_at_kinks({41}, arc(), all, 0.05, 0.05, paths), InvalidInput);
}

}  // namespace
}  // namespace hskel
