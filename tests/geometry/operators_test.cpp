// Operator properties and closed-form answers: L symmetric PSD with L*1 = 0, sum M = area, curvature of a
// sphere, Gauss-Bonnet, geodesic distance on a sphere, invariance under scale and rigid motion.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "hskel/geometry/cotan_laplacian.h"
#include "hskel/geometry/curvature.h"
#include "hskel/geometry/heat_geodesic.h"
#include "hskel/geometry/mass_matrix.h"
#include "hskel/geometry/vertex_normals.h"
#include "test_support.h"

namespace hskel {
namespace {

TEST(CotanLaplacian, SymmetricRowSumZeroPositiveSemiDefinite) {
  const Mesh m = test::icosphere(3, 2.0);
  const Eigen::SparseMatrix<double> L = cotan_laplacian(m);
  const Eigen::SparseMatrix<double> LT = L.transpose();
  EXPECT_LT((L - LT).norm(), 1e-12 * L.norm());
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(m.num_vertices());
  EXPECT_LT((L * ones).cwiseAbs().maxCoeff(), 1e-10);
  // x^T L x = Dirichlet energy >= 0 for random x.
  srand(3);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd x = Eigen::VectorXd::Random(m.num_vertices());
    EXPECT_GT(x.dot(L * x), 0.0);
  }
  // Dirichlet energy of a linear function a.x on the closed sphere ~ |a|^2 * volume-like integral:
  // integral over sphere |grad_S (z)|^2 = integral (1 - n_z^2) = 8/3 pi r^2.
  const Eigen::VectorXd z = m.V().col(2);
  EXPECT_NEAR(z.dot(L * z), 8.0 / 3.0 * M_PI * 4.0, 0.02 * 8.0 / 3.0 * M_PI * 4.0);
}

TEST(MassMatrix, SumsToArea) {
  const Mesh m = test::icosphere(3, 1.5);
  EXPECT_NEAR(vertex_areas(m).sum(), m.area(), 1e-12 * m.area());
  EXPECT_NEAR(m.area(), 4.0 * M_PI * 1.5 * 1.5, 0.01 * 4.0 * M_PI * 1.5 * 1.5);
  const Mesh c = test::open_cylinder(1.0, 3.0, 64, 30);
  EXPECT_NEAR(vertex_areas(c).sum(), c.area(), 1e-12 * c.area());
  EXPECT_NEAR(mass_matrix(c).diagonal().sum(), c.area(), 1e-12 * c.area());
}

TEST(Curvature, SphereMeanAndGaussian) {
  for (double r : {0.01, 1.0, 250.0}) {  // scale sweep
    const Mesh m = test::icosphere(4, r);
    const Eigen::VectorXd H = mean_curvature(m);
    const Eigen::VectorXd K = gaussian_curvature(m);
    for (int i = 0; i < m.num_vertices(); ++i) {
      EXPECT_NEAR(H[i] * r, 1.0, 0.02) << "r=" << r << " vertex " << i;
      EXPECT_NEAR(K[i] * r * r, 1.0, 0.05) << "r=" << r << " vertex " << i;
    }
  }
}

TEST(Curvature, MeanCurvatureSignFlipsWithOrientation) {
  const Mesh m = test::icosphere(3);
  Eigen::MatrixX3i F = m.F();
  F.col(1).swap(F.col(2));
  const Mesh inside_out(m.V(), F);
  EXPECT_LT(mean_curvature(inside_out).mean(), -0.95);
}

TEST(Curvature, GaussBonnet) {
  const Mesh sphere = test::icosphere(3);
  EXPECT_NEAR(angle_defect(sphere).sum(), 4.0 * M_PI, 1e-9);
  const Mesh torus = test::torus(2.0, 0.7, 48, 16);
  EXPECT_NEAR(angle_defect(torus).sum(), 0.0, 1e-9);
  const Mesh cyl = test::open_cylinder(1.0, 2.0, 32, 10);  // chi = 0 with boundary
  EXPECT_NEAR(angle_defect(cyl).sum(), 0.0, 1e-9);
  // Cylinder: zero Gaussian curvature inside, mean curvature 1/(2r).
  const Eigen::VectorXd H = mean_curvature(cyl), K = gaussian_curvature(cyl);
  for (int i = 0; i < cyl.num_vertices(); ++i) {
    if (cyl.boundary_vertex()[i]) continue;
    EXPECT_NEAR(K[i], 0.0, 1e-9);
    EXPECT_NEAR(H[i], 0.5, 0.02);
  }
}

TEST(VertexNormals, SphereNormalsAreRadial) {
  const Mesh m = test::icosphere(3);
  const Eigen::MatrixX3d N = vertex_normals(m);
  for (int i = 0; i < m.num_vertices(); ++i) EXPECT_GT(N.row(i).dot(m.V().row(i).normalized()), 0.9999);
}

TEST(HeatGeodesic, SphereGreatCircleWithinFewPercent) {
  const double r = 2.0;
  const Mesh m = test::icosphere(5, r);
  const int source = 0;
  const Eigen::VectorXd d = heat_geodesic_distance(m, source);
  const Eigen::Vector3d s = m.V().row(source).normalized();
  double max_rel = 0.0;
  for (int i = 0; i < m.num_vertices(); ++i) {
    const double exact = r * std::acos(std::clamp(s.dot(m.V().row(i).normalized()), -1.0, 1.0));
    if (exact < 0.2 * r) continue;  // relative error is meaningless right at the source
    max_rel = std::max(max_rel, std::abs(d[i] - exact) / exact);
  }
  EXPECT_LT(max_rel, 0.04);
  EXPECT_EQ(d[source], 0.0);
}

TEST(HeatGeodesic, InvariantUnderRigidMotionAndScale) {
  const Mesh m = test::torus(2.0, 0.6, 64, 24);
  const Eigen::VectorXd d0 = heat_geodesic_distance(m, 5);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::MatrixX3d V = (m.V() * R.transpose() * 3.0).rowwise() + Eigen::RowVector3d(5, -2, 1);
  const Eigen::VectorXd d1 = heat_geodesic_distance(Mesh(V, m.F()), 5);
  EXPECT_LT((d1 / 3.0 - d0).cwiseAbs().maxCoeff(), 1e-8 * d0.maxCoeff());
}

TEST(HeatGeodesic, UnreachableComponentIsInfinite) {
  const Mesh a = test::icosphere(2);
  Eigen::MatrixX3d V(2 * a.num_vertices(), 3);
  V << a.V(), a.V().array() + 3.0;
  Eigen::MatrixX3i F(2 * a.num_faces(), 3);
  F << a.F(), a.F().array() + a.num_vertices();
  const Eigen::VectorXd d = heat_geodesic_distance(Mesh(V, F), 0);
  EXPECT_TRUE(std::isfinite(d[1]));
  EXPECT_TRUE(std::isinf(d[a.num_vertices() + 1]));
}

}  // namespace
}  // namespace hskel
