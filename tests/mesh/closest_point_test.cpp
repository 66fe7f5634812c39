#include "hskel/mesh/closest_point.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace hskel {
namespace {

TEST(ClosestPoint, TriangleRegions) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(closest_point_on_triangle({-1, -1, 0}, a, b, c).isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(closest_point_on_triangle({0.25, 0.25, 3}, a, b, c).isApprox(Eigen::Vector3d(0.5, 0.25, 0.25)));
  EXPECT_TRUE(closest_point_on_triangle({0.5, -2, 0}, a, b, c).isApprox(Eigen::Vector3d(0.5, 0.5, 0)));
  EXPECT_TRUE(closest_point_on_triangle({1, 1, 0}, a, b, c).isApprox(Eigen::Vector3d(0, 0.5, 0.5)));
}

TEST(ClosestPoint, PointSegmentDistance) {
  const Eigen::Vector3d a(0, 0, 0), b(2, 0, 0);
  EXPECT_NEAR(point_segment_distance({1, 3, 4}, a, b), 5.0, 1e-15);   // beside the segment
  EXPECT_NEAR(point_segment_distance({-3, 4, 0}, a, b), 5.0, 1e-15);  // beyond a
  EXPECT_NEAR(point_segment_distance({5, 0, 4}, a, b), 5.0, 1e-15);   // beyond b
  EXPECT_NEAR(point_segment_distance({1, 0, 0}, a, b), 0.0, 1e-15);   // on it
  EXPECT_NEAR(point_segment_distance({3, 4, 0}, a, a), 5.0, 1e-15);   // a point
}

TEST(ClosestPoint, PointsNearSphereProjectRadially) {
  const Mesh m = test::icosphere(4);
  const ClosestPointQuery q(m);
  srand(7);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d dir = Eigen::Vector3d::Random().normalized();
    const SurfacePoint s = q.closest(1.01 * dir);
    ASSERT_GE(s.face, 0);
    EXPECT_NEAR(s.distance, 0.01, 2e-3);
    EXPECT_GT(s.position.normalized().dot(dir), 0.9999);
    // Interpolating the coordinate functions reproduces the position.
    EXPECT_NEAR(q.interpolate(m.V().col(0), s), s.position.x(), 1e-12);
  }
}

}  // namespace
}  // namespace hskel
