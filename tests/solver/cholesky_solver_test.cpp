#include "hskel/solver/cholesky_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "hskel/core/error.h"
#include "hskel/geometry/cotan_laplacian.h"
#include "test_support.h"

namespace hskel {
namespace {

// A harmonic function on a cylinder with its rims fixed at 0 and 1 is linear in the height; `ordered` factors it
// in the elimination order of the whole Laplacian.
void expect_linear_on_cylinder(const CholeskySolverOptions& options, bool ordered = false) {
  const double height = 3.0;
  const Mesh m = test::open_cylinder(1.0, height, 48, 40);
  const auto L = cotan_laplacian(m);
  const Eigen::VectorXi order = elimination_order(L);
  std::vector<int> fixed;
  std::vector<double> values;
  for (const auto& loop : m.boundary_loops())
    for (int v : loop) {
      fixed.push_back(v);
      values.push_back(m.V()(v, 2) / height);
    }
  const CholeskySolver solver(L, fixed, options, ordered ? &order : nullptr);
  const Eigen::VectorXd f = solver.solve(Eigen::VectorXd(), Eigen::Map<Eigen::VectorXd>(values.data(), values.size()));
  for (int i = 0; i < m.num_vertices(); ++i) EXPECT_NEAR(f[i], m.V()(i, 2) / height, 1e-9);
}

TEST(CholeskySolver, HarmonicOnCylinderIsLinearInHeight) { expect_linear_on_cylinder({}); }

TEST(CholeskySolver, HarmonicOnCylinderIsLinearInHeightInAGivenOrder) { expect_linear_on_cylinder({}, true); }

TEST(CholeskySolver, AnyGivenOrderSolvesTheSameSystem) {
  // A Laplacian pinned on a disc and a random right-hand side, factored in the shared order (computed on the whole
  // pattern), in the matrix's own numbering and in a random permutation: an order changes the fill, not the
  // solution, so all three agree and satisfy the free equations.
  const Mesh m = test::icosphere(4);
  const auto L = cotan_laplacian(m);
  const int n = m.num_vertices();
  const Eigen::VectorXi amd = elimination_order(L);
  ASSERT_EQ(amd.size(), n);
  const Eigen::VectorXi identity = Eigen::VectorXi::LinSpaced(n, 0, n - 1);
  Eigen::VectorXi shuffled = identity;
  std::mt19937 rng(7);
  std::shuffle(shuffled.data(), shuffled.data() + n, rng);
  std::vector<int> fixed{0};
  for (int k = m.vv_offset()[0]; k < m.vv_offset()[1]; ++k) fixed.push_back(m.vv_index()[k]);
  std::vector<bool> is_fixed(n, false);
  for (int v : fixed) is_fixed[v] = true;
  const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
  const Eigen::VectorXd values = Eigen::VectorXd::LinSpaced(static_cast<int>(fixed.size()), 0.0, 1.0);
  const Eigen::VectorXd reference = CholeskySolver(L, fixed, {}, &amd).solve(b, values);
  for (const Eigen::VectorXi* order : std::vector<const Eigen::VectorXi*>{&amd, &identity, &shuffled}) {
    const Eigen::VectorXd x = CholeskySolver(L, fixed, {}, order).solve(b, values);
    EXPECT_LT((x - reference).cwiseAbs().maxCoeff(), 1e-9 * reference.cwiseAbs().maxCoeff());
    for (size_t k = 0; k < fixed.size(); ++k) EXPECT_DOUBLE_EQ(x[fixed[k]], values[static_cast<int>(k)]);
    const Eigen::VectorXd r = L * x - b;
    for (int i = 0; i < n; ++i) {
      if (!is_fixed[i]) {
        EXPECT_NEAR(r[i], 0.0, 1e-9);
      }
    }
  }
}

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
  const Eigen::VectorXi short_order = Eigen::VectorXi::LinSpaced(3, 0, 2);
  EXPECT_THROW(CholeskySolver(L, {0}, {}, &short_order), InvalidInput);
  Eigen::VectorXi repeated = elimination_order(L);
  repeated[1] = repeated[0];
  EXPECT_THROW(CholeskySolver(L, {0}, {}, &repeated), InvalidInput);
  EXPECT_THROW(elimination_order(Eigen::SparseMatrix<double>(3, 4)), InvalidInput);
}

}  // namespace
}  // namespace hskel
