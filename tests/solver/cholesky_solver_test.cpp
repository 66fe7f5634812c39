#include "hskel/solver/cholesky_solver.h"

#include <gtest/gtest.h>

#include "hskel/core/error.h"
#include "hskel/geometry/cotan_laplacian.h"
#include "test_support.h"

namespace hskel {
namespace {

// A harmonic function on a cylinder with its rims fixed at 0 and 1 is linear in the height.
void expect_linear_on_cylinder(const CholeskySolverOptions& options) {
  const double height = 3.0;
  const Mesh m = test::open_cylinder(1.0, height, 48, 40);
  const auto L = cotan_laplacian(m);
  std::vector<int> fixed;
  std::vector<double> values;
  for (const auto& loop : m.boundary_loops())
    for (int v : loop) {
      fixed.push_back(v);
      values.push_back(m.V()(v, 2) / height);
    }
  const CholeskySolver solver(L, fixed, options);
  const Eigen::VectorXd f = solver.solve(Eigen::VectorXd(), Eigen::Map<Eigen::VectorXd>(values.data(), values.size()));
  for (int i = 0; i < m.num_vertices(); ++i) EXPECT_NEAR(f[i], m.V()(i, 2) / height, 1e-9);
}

TEST(CholeskySolver, HarmonicOnCylinderIsLinearInHeight) { expect_linear_on_cylinder({}); }

TEST(CholeskySolver, CholmodBackendAgreesWhenAvailable) {
  CholeskySolverOptions o;
  o.backend = SolverBackend::cholmod;
  try {
    expect_linear_on_cylinder(o);
  } catch (const SolverFailure& e) {
    GTEST_SKIP() << e.what();
  }
}

TEST(CholeskySolver, ReusesFactorisationForManyRightHandSides) {
  const Mesh m = test::icosphere(3);
  const auto L = cotan_laplacian(m);
  const CholeskySolver solver(L, {0});
  for (int k = 1; k < 4; ++k) {
    Eigen::VectorXd b = Eigen::VectorXd::Random(m.num_vertices());
    b[0] = 0.0;
    b.array() -= b.sum() / (m.num_vertices() - 1);  // keep the free equations consistent
    b[0] = 0.0;
    const Eigen::VectorXd x = solver.solve(b, Eigen::VectorXd::Constant(1, 0.5));
    EXPECT_DOUBLE_EQ(x[0], 0.5);
    const Eigen::VectorXd r = L * x - b;
    for (int i = 1; i < m.num_vertices(); ++i) EXPECT_NEAR(r[i], 0.0, 1e-9);
  }
}

TEST(CholeskySolver, SingularSystemIsReported) {
  const Mesh m = test::icosphere(2);
  EXPECT_THROW(CholeskySolver(cotan_laplacian(m)), SolverFailure);  // no fixed vertex: L is singular
}

TEST(CholeskySolver, BadArgumentsThrowInvalidInput) {
  const Mesh m = test::icosphere(1);
  const auto L = cotan_laplacian(m);
  EXPECT_THROW(CholeskySolver(L, {-1}), InvalidInput);
  EXPECT_THROW(CholeskySolver(L, {3, 3}), InvalidInput);
  const CholeskySolver s(L, {0});
  EXPECT_THROW(s.solve(Eigen::VectorXd::Zero(3)), InvalidInput);
  EXPECT_THROW(s.solve(Eigen::VectorXd(), Eigen::VectorXd::Zero(2)), InvalidInput);
}

}  // namespace
}  // namespace hskel
