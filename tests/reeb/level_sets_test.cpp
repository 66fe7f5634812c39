// Level sets against closed forms: circles on a sphere (length, centre, ∫H dl, ∫K dl), open arcs on an open
// cylinder, orientation, degenerate levels through vertices, many levels at once = one at a time, absent
// (NaN) components, failure paths.
#include "hskel/reeb/level_sets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "hskel/core/error.h"
#include "hskel/geometry/curvature.h"
#include "reeb_fixtures.h"

namespace hskel {
namespace {

TEST(LevelSets, SphereEquatorIsOneClosedCircle) {
  for (double r : {0.01, 1.0, 300.0}) {
    const Mesh m = test::icosphere(4, r);
    const Eigen::VectorXd z = m.V().col(2);
    const std::vector<Isocurve> curves = level_set(m, z, 0.0);
    ASSERT_EQ(curves.size(), 1u) << "r=" << r;
    const Isocurve& c = curves[0];
    EXPECT_TRUE(c.closed);
    EXPECT_NEAR(c.length, 2.0 * M_PI * r, 0.01 * 2.0 * M_PI * r);
    EXPECT_LT(c.center.norm(), 1e-3 * r);
    EXPECT_EQ(c.points.rows(), static_cast<int>(c.edges.size()));
    EXPECT_EQ(c.t.size(), c.edges.size());
    EXPECT_EQ(c.faces.size(), c.edges.size());  // closed: one segment per point
    for (int i = 0; i < c.points.rows(); ++i) EXPECT_NEAR(c.points(i, 2), 0.0, 1e-12 * r);
  }
}

TEST(LevelSets, CirclesOffTheEquator) {
  const double r = 2.0;
  const Mesh m = test::icosphere(5, r);
  const Eigen::VectorXd z = m.V().col(2);
  for (double h : {-1.5, -0.7, 0.3, 1.2, 1.8}) {
    const std::vector<Isocurve> curves = level_set(m, z, h);
    ASSERT_EQ(curves.size(), 1u) << "z=" << h;
    const double rho = std::sqrt(r * r - h * h);
    EXPECT_NEAR(curves[0].length, 2.0 * M_PI * rho, 0.01 * 2.0 * M_PI * rho) << "z=" << h;
    EXPECT_NEAR(curves[0].center.head<2>().norm(), 0.0, 1e-3 * r);
    EXPECT_NEAR(curves[0].center.z(), h, 1e-9);
    // Every crossed face appears once: at most one segment of a level per triangle.
    EXPECT_EQ(std::set<int>(curves[0].faces.begin(), curves[0].faces.end()).size(), curves[0].faces.size());
  }
}

TEST(LevelSets, CurvatureIntegralsOnSphere) {
  for (double r : {0.5, 1.0, 4.0}) {
    const Mesh m = test::icosphere(5, r);
    const Eigen::VectorXd z = m.V().col(2);
    const Eigen::VectorXd H = mean_curvature(m), K = gaussian_curvature(m);
    // Equator: ∫K dl = 2 pi r / r^2, ∫H dl = 2 pi r / r.
    const std::vector<Isocurve> eq = level_set(m, z, 1e-7 * r, H, K);
    ASSERT_EQ(eq.size(), 1u);
    EXPECT_NEAR(eq[0].integral_K, 2.0 * M_PI / r, 0.02 * 2.0 * M_PI / r) << "r=" << r;
    EXPECT_NEAR(eq[0].integral_H, 2.0 * M_PI, 0.02 * 2.0 * M_PI) << "r=" << r;
    for (double h : {-0.6 * r, 0.45 * r, 0.8 * r}) {
      const Isocurve c = level_set(m, z, h, H, K).at(0);
      EXPECT_NEAR(c.integral_K, c.length / (r * r), 0.03 * c.length / (r * r)) << "r=" << r << " z=" << h;
      EXPECT_NEAR(c.integral_H, c.length / r, 0.02 * c.length / r);
    }
  }
  // Without H and K the integrals are 0.
  const Mesh m = test::icosphere(3);
  EXPECT_EQ(level_set(m, m.V().col(2), 0.1)[0].integral_K, 0.0);
}

TEST(LevelSets, HigherSideIsOnTheLeft) {
  const Mesh m = test::icosphere(4, 1.0);
  const Eigen::VectorXd z = m.V().col(2);
  for (double h : {-0.45, 0.2, 0.7}) {  // off the vertex values (-0.5 is one)
    const Isocurve c = level_set(m, z, h).at(0);
    // Seen from outside (normal = position on the unit sphere), left of the tangent T is n x T.
    int left_up = 0;
    const int n = static_cast<int>(c.points.rows());
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d p = c.points.row(i), q = c.points.row((i + 1) % n);
      const Eigen::Vector3d mid = 0.5 * (p + q);
      left_up += mid.normalized().cross(q - p).z() > 0.0;
    }
    EXPECT_EQ(left_up, n) << "z=" << h;
  }
}

TEST(LevelSets, OpenArcsEndOnTheBoundary) {
  const Mesh m = test::open_cylinder(1.0, 2.0, 48, 20);
  const Eigen::VectorXd x = m.V().col(0);
  const std::vector<Isocurve> curves = level_set(m, x, 0.2);
  ASSERT_EQ(curves.size(), 2u);  // front and back, each a vertical segment from z = 0 to z = 2
  for (const Isocurve& c : curves) {
    EXPECT_FALSE(c.closed);
    EXPECT_EQ(c.faces.size() + 1, c.edges.size());
    EXPECT_TRUE(m.is_boundary_edge(c.edges.front()));
    EXPECT_TRUE(m.is_boundary_edge(c.edges.back()));
    EXPECT_NEAR(c.length, 2.0, 0.02);
    EXPECT_NEAR(c.center.x(), 0.2, 1e-9);
    EXPECT_NEAR(c.center.z(), 1.0, 1e-2);
  }
  // Across the axis at z = 1: a closed ring of the cylinder.
  const Isocurve ring = level_set(m, m.V().col(2), 1.05).at(0);
  EXPECT_TRUE(ring.closed);
  EXPECT_NEAR(ring.length, 2.0 * M_PI, 0.01 * 2.0 * M_PI);
}

TEST(LevelSets, LevelThroughVerticesStaysSimple) {
  // Rings of the cylinder sit at z = 2k/20; the level z = 1 passes through a whole ring of vertices.
  const Mesh m = test::open_cylinder(1.0, 2.0, 32, 20);
  const Eigen::VectorXd z = m.V().col(2);
  const std::vector<Isocurve> curves = level_set(m, z, 1.0);
  ASSERT_EQ(curves.size(), 1u);
  EXPECT_TRUE(curves[0].closed);
  EXPECT_EQ(std::set<int>(curves[0].faces.begin(), curves[0].faces.end()).size(), curves[0].faces.size());
  // The points are the ring's vertices (t = 1 at the vertex above), so the length is the ring polygon's.
  EXPECT_NEAR(curves[0].length, 32 * 2.0 * std::sin(M_PI / 32), 1e-9);
  for (int i = 0; i < curves[0].points.rows(); ++i) EXPECT_NEAR(curves[0].points(i, 2), 1.0, 1e-12);
}

TEST(LevelSets, ManyLevelsAtOnceEqualOneAtATime) {
  const Mesh m = test::standing_torus(48, 16);
  const Eigen::VectorXd f = test::height(m, test::near_z());
  std::vector<double> values;
  for (int i = 0; i < 60; ++i) values.push_back(-2.6 + 5.2 * ((i * 37) % 60) / 59.0);  // unsorted
  values.push_back(values[5]);                                                         // a duplicate
  const auto all = level_sets(m, f, values);
  ASSERT_EQ(all.size(), values.size());
  int nonempty = 0;
  for (size_t i = 0; i < values.size(); ++i) {
    const auto one = level_set(m, f, values[i]);
    ASSERT_EQ(all[i].size(), one.size()) << "value " << values[i];
    nonempty += !one.empty();
    for (size_t c = 0; c < one.size(); ++c) {
      EXPECT_EQ(all[i][c].edges, one[c].edges);
      EXPECT_EQ(all[i][c].length, one[c].length);
      EXPECT_EQ(all[i][c].value, values[i]);
    }
  }
  EXPECT_GT(nonempty, 50);
}

TEST(LevelSets, NaNComponentIsAbsent) {
  const Mesh a = test::icosphere(3, 1.0);
  const Mesh b =
      test::transformed(test::icosphere(3, 1.0), Eigen::Matrix3d::Identity(), Eigen::Vector3d(5, 0, 0));
  const Mesh m = test::merged(a, b);
  Eigen::VectorXd f = m.V().col(2);
  f.tail(b.num_vertices()).setConstant(std::nan(""));
  const auto curves = level_set(m, f, 0.1);
  ASSERT_EQ(curves.size(), 1u);
  EXPECT_LT(curves[0].center.x(), 1e-6);
  EXPECT_TRUE(curves[0].closed);
}

TEST(LevelSets, RejectsBadInput) {
  const Mesh m = test::icosphere(2);
  EXPECT_THROW(level_set(m, Eigen::VectorXd::Zero(3), 0.0), InvalidInput);
  const Eigen::VectorXd z = m.V().col(2);
  EXPECT_THROW(level_set(m, z, 0.0, Eigen::VectorXd::Zero(5)), InvalidInput);
  EXPECT_THROW(level_set(m, z, 0.0, {}, Eigen::VectorXd::Zero(5)), InvalidInput);
  Eigen::VectorXd inf = z;
  inf[3] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(level_set(m, inf, 0.0), InvalidInput);
  EXPECT_THROW(level_sets(m, z, {0.0, std::nan("")}), InvalidInput);
  EXPECT_TRUE(level_set(m, z, 5.0).empty());
}

}  // namespace
}  // namespace hskel
