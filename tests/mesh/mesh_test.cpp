#include "hskel/mesh/mesh.h"

#include <gtest/gtest.h>

#include "hskel/core/error.h"
#include "test_support.h"

namespace hskel {
namespace {

TEST(Mesh, ClosedSphereTopology) {
  const Mesh m = test::icosphere(2);
  EXPECT_EQ(m.num_vertices(), 162);
  EXPECT_EQ(m.num_faces(), 320);
  EXPECT_EQ(m.num_edges(), 480);
  EXPECT_EQ(m.report().euler_characteristic, 2);
  EXPECT_EQ(m.report().boundary_loops, 0);
  EXPECT_EQ(m.report().non_manifold_edges, 0);
  EXPECT_EQ(m.report().non_manifold_vertices, 0);
  EXPECT_EQ(m.num_components(), 1);
  for (int e = 0; e < m.num_edges(); ++e) EXPECT_GE(m.EF()(e, 1), 0);
}

TEST(Mesh, CylinderHasTwoBoundaryLoops) {
  const Mesh m = test::open_cylinder(1.0, 2.0, 24, 10);
  ASSERT_EQ(m.report().boundary_loops, 2);
  for (const auto& loop : m.boundary_loops()) EXPECT_EQ(loop.size(), 24u);
  EXPECT_EQ(m.report().euler_characteristic, 0);
}

TEST(Mesh, TorusGenusOne) {
  const Mesh m = test::torus(2.0, 0.5, 32, 12);
  EXPECT_EQ(m.report().euler_characteristic, 0);
  EXPECT_EQ(m.report().boundary_loops, 0);
}

TEST(Mesh, ComponentsSortedBySizeAndExtracted) {
  const Mesh a = test::icosphere(2), b = test::icosphere(0);
  Eigen::MatrixX3d V(a.num_vertices() + b.num_vertices(), 3);
  V << b.V().array() + 5.0, a.V();
  Eigen::MatrixX3i F(a.num_faces() + b.num_faces(), 3);
  F << b.F(), a.F().array() + b.num_vertices();
  const Mesh m(V, F);
  ASSERT_EQ(m.num_components(), 2);
  // Largest component first.
  EXPECT_EQ(m.vertex_component()[b.num_vertices()], 0);
  EXPECT_EQ(m.vertex_component()[0], 1);
  std::vector<int> map;
  const Mesh big = extract_component(m, 0, &map);
  EXPECT_EQ(big.num_vertices(), a.num_vertices());
  EXPECT_EQ(map.front(), b.num_vertices());
  EXPECT_THROW(extract_component(m, 2), InvalidInput);
}

TEST(Mesh, NonManifoldEdgeAndVertexDetected) {
  // Three triangles sharing edge (0,1).
  Eigen::MatrixX3d V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
  Eigen::MatrixX3i F(3, 3);
  F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  const Mesh m(V, F);
  EXPECT_EQ(m.report().non_manifold_edges, 1);
  // Two tetrahedra-like fans touching at one vertex.
  Eigen::MatrixX3d W(5, 3);
  W << 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0;
  Eigen::MatrixX3i G(2, 3);
  G << 0, 1, 2, 0, 3, 4;
  EXPECT_EQ(Mesh(W, G).report().non_manifold_vertices, 1);
}

TEST(Mesh, InvalidInputThrows) {
  Eigen::MatrixX3d V(3, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  Eigen::MatrixX3i F(1, 3);
  F << 0, 1, 3;
  EXPECT_THROW(Mesh(V, F), InvalidInput);
  F << 0, 1, 1;
  EXPECT_THROW(Mesh(V, F), InvalidInput);
  F << 0, 1, 2;
  V(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Mesh(V, F), InvalidInput);
  EXPECT_THROW(Mesh(Eigen::MatrixX3d(0, 3), Eigen::MatrixX3i(0, 3)), InvalidInput);
}

}  // namespace
}  // namespace hskel
