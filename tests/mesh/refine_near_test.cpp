// Local refinement around chosen vertices (refine_near.h): the surface and the input's vertices stay, the mesh
// stays a closed conforming triangulation, and only the edges near the centres get short.
#include "hskel/mesh/refine_near.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "hskel/core/error.h"
#include "hskel/mesh/closest_point.h"
#include "test_support.h"

namespace hskel {
namespace {

double signed_volume(const Mesh& m) {
  double v = 0.0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector3d a = m.V().row(m.F()(f, 0)), b = m.V().row(m.F()(f, 1)), c = m.V().row(m.F()(f, 2));
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

TEST(RefineNear, KeepsTheSurfaceAndShortensOnlyTheEdgesNearTheCentres) {
  const Mesh m = test::icosphere(2);  // edges about 0.3 long
  const std::vector<int> centres{0, 7};
  const double reach = 0.4, max_edge = 0.06;
  const RefinedMesh r = refine_near(m, centres, reach, max_edge);
  ASSERT_GT(r.added, 0);
  const Mesh& fine = r.mesh;
  EXPECT_EQ(fine.num_vertices(), m.num_vertices() + r.added);
  // The input's vertices, in place and in order.
  EXPECT_EQ(fine.V().topRows(m.num_vertices()), m.V());
  // Conforming and closed: no boundary, no non-manifold edge, the sphere's Euler characteristic; the same
  // area and enclosed volume (every new vertex lies on an old face, the orientation is kept).
  EXPECT_EQ(fine.report().boundary_loops, 0);
  EXPECT_EQ(fine.report().non_manifold_edges, 0);
  EXPECT_EQ(fine.report().euler_characteristic, 2);
  EXPECT_NEAR(fine.area(), m.area(), 1e-12 * m.area());
  EXPECT_NEAR(signed_volume(fine), signed_volume(m), 1e-12 * std::abs(signed_volume(m)));
  // Short near the centres, untouched far away.
  int near = 0, far_split = 0;
  for (int e = 0; e < fine.num_edges(); ++e) {
    const Eigen::Vector3d a = fine.V().row(fine.E()(e, 0)), b = fine.V().row(fine.E()(e, 1));
    const Eigen::Vector3d mid = 0.5 * (a + b);
    double d = 1e300;
    for (int c : centres) d = std::min(d, (mid - Eigen::Vector3d(m.V().row(c))).norm());
    if (d <= reach) {
      ++near;
      EXPECT_LE((a - b).norm(), max_edge * (1 + 1e-12)) << "edge " << e;
    }
    if (d > reach + 0.7 && (fine.E()(e, 0) >= m.num_vertices() || fine.E()(e, 1) >= m.num_vertices())) ++far_split;
  }
  EXPECT_GT(near, 50);
  EXPECT_EQ(far_split, 0);
  // Longest-edge splitting keeps the triangles' angles away from 0.
  double smallest = M_PI;
  for (int f = 0; f < fine.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = fine.V().row(fine.F()(f, k)), q = fine.V().row(fine.F()(f, (k + 1) % 3)),
                            s = fine.V().row(fine.F()(f, (k + 2) % 3));
      smallest = std::min(smallest, std::acos(std::clamp((q - p).normalized().dot((s - p).normalized()), -1.0, 1.0)));
    }
  EXPECT_GT(smallest * 180.0 / M_PI, 15.0);
}

// Edges much longer than the reach still pass through it: the centre's own edges are refined whatever their length.
TEST(RefineNear, EdgesLongerThanTheReachAreRefinedToo) {
  const Mesh m = test::icosphere(1);  // edges about 0.6 long, midpoints 0.3 from their ends
  const double reach = 0.1, max_edge = 0.05;
  const RefinedMesh r = refine_near(m, {0}, reach, max_edge);
  ASSERT_GT(r.added, 0);
  const Eigen::Vector3d c = m.V().row(0).transpose();
  int near = 0;
  for (int e = 0; e < r.mesh.num_edges(); ++e) {
    const Eigen::Vector3d p = r.mesh.V().row(r.mesh.E()(e, 0)), q = r.mesh.V().row(r.mesh.E()(e, 1));
    if (point_segment_distance(c, p, q) > reach) continue;
    ++near;
    EXPECT_LE((p - q).norm(), max_edge * (1 + 1e-12)) << "edge " << e;
  }
  EXPECT_GE(near, 12);
  EXPECT_NEAR(r.mesh.area(), m.area(), 1e-12 * m.area());
}

TEST(RefineNear, FineEnoughMeshIsReturnedUnchanged) {
  const Mesh m = test::icosphere(2);
  const RefinedMesh r = refine_near(m, {0}, 0.5, 1.0);
  EXPECT_EQ(r.added, 0);
  EXPECT_EQ(r.mesh.V(), m.V());
  EXPECT_EQ(r.mesh.F(), m.F());
}

TEST(RefineNear, OpenMeshKeepsItsBoundary) {
  // A boundary edge has one face; splitting it splits the boundary loop, which stays one loop.
  const Mesh sphere = test::icosphere(2);
  Eigen::MatrixX3i F(sphere.num_faces() - 1, 3);
  F = sphere.F().bottomRows(sphere.num_faces() - 1);
  const Mesh open(sphere.V(), F);
  const int centre = sphere.F()(0, 0);
  const RefinedMesh r = refine_near(open, {centre}, 0.4, 0.08);
  ASSERT_GT(r.added, 0);
  EXPECT_EQ(r.mesh.report().boundary_loops, 1);
  EXPECT_EQ(r.mesh.report().non_manifold_edges, 0);
  EXPECT_EQ(r.mesh.report().euler_characteristic, 1);
  EXPECT_NEAR(r.mesh.area(), open.area(), 1e-12 * open.area());
}

TEST(RefineNear, BadArgumentsThrowInvalidInput) {
  const Mesh m = test::icosphere(1);
  EXPECT_THROW(refine_near(m, {-1}, 0.5, 0.1), InvalidInput);
  EXPECT_THROW(refine_near(m, {m.num_vertices()}, 0.5, 0.1), InvalidInput);
  EXPECT_THROW(refine_near(m, {0}, 0.5, 0.0), InvalidInput);
  EXPECT_THROW(refine_near(m, {0}, 0.5, std::nan("")), InvalidInput);
}

}  // namespace
}  // namespace hskel
