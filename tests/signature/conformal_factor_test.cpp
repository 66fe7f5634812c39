// The conformal factor (Ben-Chen & Gotsman): constant on a sphere, its equation and sign convention,
// invariance to scale, rigid motion and relabelling, one zero-mean solution per component.
#include "hskel/signature/conformal_factor.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "hskel/core/error.h"
#include "hskel/geometry/curvature.h"
#include "hskel/geometry/heat_geodesic.h"
#include "signature/signature_shapes.h"
#include "test_support.h"

namespace hskel {
namespace {

double range(const Eigen::VectorXd& x) { return x.maxCoeff() - x.minCoeff(); }

TEST(ConformalFactor, SphereIsConstantAndFinerSpheresMoreSo) {
  double previous = 1e300;
  for (int subdivisions : {3, 4, 5}) {
    const Mesh m = test::icosphere(subdivisions, 2.0);
    const Eigen::VectorXd phi = conformal_factor(m, mesh_operators(m));
    // The discrete K of an icosphere is not exactly constant (its vertices of valence 5 and 6 differ), so phi
    // is constant up to the discretisation, which shrinks under refinement.
    EXPECT_LT(range(phi), 0.02) << subdivisions;
    EXPECT_LT(range(phi), previous) << subdivisions;
    previous = range(phi);
    EXPECT_NEAR(phi.dot(mesh_operators(m).vertex_area), 0.0, 1e-9);
  }
}

TEST(ConformalFactor, SolvesItsEquationWithZeroMean) {
  const Mesh m = test::implicit_shape("chair", 0.04);
  const MeshOperators ops = mesh_operators(m);
  const Eigen::VectorXd phi = conformal_factor(m, ops);
  const Eigen::VectorXd defect = angle_defect(m);
  const double KT = 2.0 * M_PI * m.report().euler_characteristic / ops.vertex_area.sum();
  const Eigen::VectorXd residual = ops.L * phi - (KT * ops.vertex_area - defect);
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_NEAR(phi.dot(ops.vertex_area) / ops.vertex_area.sum(), 0.0, 1e-12);
}

TEST(ConformalFactor, LowAtTheTipsOfAnElongatedShape) {
  // An ellipsoid 3 times as long as wide: to become round, the surface shrinks at the tips and grows at the
  // waist, so phi is lowest at the tips (the sign convention of the header).
  Mesh sphere = test::icosphere(4);
  Eigen::MatrixX3d V = sphere.V();
  V.col(0) *= 3.0;
  const Mesh m(V, sphere.F());
  const Eigen::VectorXd phi = conformal_factor(m, mesh_operators(m));
  int tip = 0, waist = 0;
  V.col(0).maxCoeff(&tip);
  V.col(0).cwiseAbs().minCoeff(&waist);
  EXPECT_LT(phi[tip], phi[waist] - 1.0);
  EXPECT_NEAR(phi[tip], phi.minCoeff(), 0.05 * range(phi));
}

TEST(ConformalFactor, InvariantToScaleRotationAndRelabelling) {
  const Mesh m = test::implicit_shape("vase", 0.04);
  const Eigen::VectorXd phi = conformal_factor(m, mesh_operators(m));
  std::vector<int> perm;
  const Mesh moved = test::moved_and_relabelled(m, 50.0, {1, 2, 3}, 37.0, &perm);
  const Eigen::VectorXd moved_phi = conformal_factor(moved, mesh_operators(moved));
  for (int v = 0; v < m.num_vertices(); ++v) EXPECT_NEAR(moved_phi[perm[v]], phi[v], 1e-7) << v;
}

TEST(ConformalFactor, ReusesTheHeatMethodsFactorisation) {
  const Mesh m = test::implicit_shape("torus", 0.04);
  const MeshOperators ops = mesh_operators(m);
  const HeatGeodesicSolver heat(m, ops.triangulation, ops.L, ops.vertex_area, {}, &ops.elimination_order);
  ASSERT_NE(heat.poisson_solver(), nullptr);
  const Eigen::VectorXd own = conformal_factor(m, ops);
  const Eigen::VectorXd shared = conformal_factor(m, ops, {}, heat.poisson_solver());
  EXPECT_LT((own - shared).cwiseAbs().maxCoeff(), 1e-10);
  // A factorisation that fixes other vertices is refused.
  const CholeskySolver other(ops.L, {1});
  EXPECT_THROW(conformal_factor(m, ops, {}, &other), InvalidInput);
}

TEST(ConformalFactor, EveryComponentHasItsOwnZeroMean) {
  const Mesh a = test::icosphere(3, 1.0);
  Eigen::MatrixX3d ellipsoid = a.V();
  ellipsoid.col(2) *= 2.5;
  Eigen::MatrixX3d V(2 * a.num_vertices(), 3);
  V << a.V(), ellipsoid.rowwise() + Eigen::RowVector3d(5, 0, 0);
  Eigen::MatrixX3i F(2 * a.num_faces(), 3);
  F << a.F(), a.F().array() + a.num_vertices();
  const Mesh two(V, F);
  const MeshOperators ops = mesh_operators(two);
  const Eigen::VectorXd phi = conformal_factor(two, ops);
  for (int c = 0; c < 2; ++c) {
    double mean = 0.0, area = 0.0;
    for (int v = 0; v < two.num_vertices(); ++v)
      if (two.vertex_component()[v] == c) mean += phi[v] * ops.vertex_area[v], area += ops.vertex_area[v];
    EXPECT_NEAR(mean / area, 0.0, 1e-12) << c;
  }
}

TEST(ConformalFactor, OperatorsOfAnotherMeshThrow) {
  const Mesh a = test::icosphere(2), b = test::icosphere(3);
  EXPECT_THROW(conformal_factor(a, mesh_operators(b)), InvalidInput);
}

}  // namespace
}  // namespace hskel
