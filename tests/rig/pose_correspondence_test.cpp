// Cross-pose correspondence: the identity on identical connectivity, an exact match between a mesh and its relabelled
// copy, and the refinement by closest points.
#include "hskel/rig/pose_correspondence.h"

#include <gtest/gtest.h>

#include <numeric>
#include <random>

#include "hskel/core/error.h"
#include "hskel/mesh/icosphere.h"
#include "rig_fixtures.h"

namespace hskel {
namespace {

TEST(PoseCorrespondence, IdentityOnIdenticalConnectivity) {
  const Mesh m = test::closed_tube(0.2, 2.0, 12, 10);
  const SurfacePoints c = identity_correspondence(m);
  for (int v = 0; v < m.num_vertices(); ++v) {
    ASSERT_GE(c.face[v], 0);
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) x += c.barycentric(v, k) * m.V().row(m.F()(c.face[v], k)).transpose();
    EXPECT_LT((x - m.V().row(v).transpose()).norm(), 1e-15);
    EXPECT_LT((c.position.row(v) - m.V().row(v)).norm(), 1e-15);
  }
}

// Fields that tell the points of a tube apart: x, and the distances from two landmarks on its side.
Eigen::MatrixXd tube_fields(const Mesh& m) {
  Eigen::MatrixXd P(m.num_vertices(), 3);
  const Eigen::RowVector3d a(0.5, 0.2, 0.0), b(1.5, 0.0, 0.2);
  for (int v = 0; v < m.num_vertices(); ++v)
    P.row(v) << m.V()(v, 0), (m.V().row(v) - a).norm(), (m.V().row(v) - b).norm();
  return P;
}

TEST(PoseCorrespondence, IntrinsicMatchFindsTheSamePointsOnARelabelledCopy) {
  const Mesh m = test::closed_tube(0.2, 2.0, 16, 20);
  std::vector<int> perm(m.num_vertices());
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(4));
  Eigen::MatrixX3d V(m.num_vertices(), 3);
  for (int v = 0; v < m.num_vertices(); ++v) V.row(perm[v]) = m.V().row(v);
  Eigen::MatrixX3i F = m.F();
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) F(f, k) = perm[m.F()(f, k)];
  const Mesh copy(V, F);
  const Eigen::MatrixXd D = tube_fields(m);
  const SurfacePoints c =
      intrinsic_correspondence(m, D, Eigen::MatrixXd::Ones(D.rows(), D.cols()), copy, tube_fields(copy));
  for (int v = 0; v < m.num_vertices(); ++v)
    EXPECT_LT((c.position.row(v) - m.V().row(v)).norm(), 1e-9) << "vertex " << v;
  EXPECT_THROW(intrinsic_correspondence(m, D, D, copy, Eigen::MatrixXd(2, 3)), InvalidInput);
}

TEST(PoseCorrespondence, ClosestPointRefinementMovesOntoTheSurface) {
  const Mesh s = icosphere(3, 1.0);
  SurfacePoints c = identity_correspondence(s);
  // Skinned vertices a little outside, rotated along the surface: each moves to its own radial projection.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::MatrixX3d skinned = (s.V() * R.transpose()) * 1.01;
  const Eigen::MatrixX3d normals = skinned.rowwise().normalized();
  const ClosestPointQuery q(s);
  const int moved = refine_by_closest_point(c, s, q, skinned, normals, 0.05);
  EXPECT_EQ(moved, s.num_vertices());
  for (int v = 0; v < s.num_vertices(); ++v) EXPECT_NEAR(c.position.row(v).norm(), 1.0, 2e-3);
  // Facing the other way, or too far, nothing moves.
  SurfacePoints d = identity_correspondence(s);
  EXPECT_EQ(refine_by_closest_point(d, s, q, skinned, -normals, 0.05), 0);
  EXPECT_EQ(refine_by_closest_point(d, s, q, skinned * 2.0, normals, 0.05), 0);
}

}  // namespace
}  // namespace hskel
