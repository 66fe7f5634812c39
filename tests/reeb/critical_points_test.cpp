// Critical vertices of PL functions: heights on a sphere and a standing torus (known Morse counts), the
// boundary rule on an open cylinder, the PL Morse relation sum of indices = Euler characteristic for
// arbitrary (noisy, tied) functions, absent vertices, failure paths.
#include "hskel/reeb/critical_points.h"

#include <gtest/gtest.h>

#include <random>

#include "hskel/core/error.h"
#include "reeb_fixtures.h"

namespace hskel {
namespace {

int index_sum(const CriticalVertices& c) {
  int s = 0;
  for (size_t v = 0; v < c.type.size(); ++v) s += c.index(static_cast<int>(v));
  return s;
}

TEST(CriticalVertices, SphereHeightHasOneMinimumAndOneMaximum) {
  const Mesh m = test::icosphere(4, 1.0);
  // A generic direction, and exactly z (many ties, broken by vertex index).
  for (const Eigen::Vector3d& d : {test::near_z(), Eigen::Vector3d::UnitZ().eval()}) {
    const CriticalVertices c = critical_vertices(m, test::height(m, d));
    EXPECT_EQ(c.num_minima, 1);
    EXPECT_EQ(c.num_maxima, 1);
    EXPECT_EQ(c.num_saddles, 0);
    ASSERT_EQ(c.critical.size(), 2u);
    EXPECT_EQ(c.critical.front().type, CriticalType::minimum);  // increasing order
    EXPECT_EQ(c.critical.back().type, CriticalType::maximum);
    EXPECT_NEAR(m.V().row(c.critical.front().vertex).dot(d), -1.0, 1e-2);
    EXPECT_NEAR(c.critical.back().value, 1.0, 1e-2);
    EXPECT_EQ(c.critical.back().multiplicity, 1);
    EXPECT_FALSE(c.critical.back().on_boundary);
  }
}

TEST(CriticalVertices, StandingTorusHasMinimumTwoSaddlesMaximum) {
  const Mesh m = test::standing_torus();
  const Eigen::VectorXd z = m.V().col(2);
  const CriticalVertices c = critical_vertices(m, z);
  EXPECT_EQ(c.num_minima, 1);
  EXPECT_EQ(c.num_maxima, 1);
  EXPECT_EQ(c.num_saddles, 2);
  ASSERT_EQ(c.critical.size(), 4u);
  EXPECT_EQ(c.critical[0].type, CriticalType::minimum);
  EXPECT_EQ(c.critical[1].type, CriticalType::saddle);
  EXPECT_EQ(c.critical[2].type, CriticalType::saddle);
  EXPECT_EQ(c.critical[3].type, CriticalType::maximum);
  // Bottom and top of the hole (z = -1.5 and 1.5, up to the tilt).
  EXPECT_NEAR(c.critical[1].value, -1.5, 0.05);
  EXPECT_NEAR(c.critical[2].value, 1.5, 0.05);
  EXPECT_EQ(c.critical[1].multiplicity, 1);
}

TEST(CriticalVertices, MonkeySaddleHasMultiplicityTwo) {
  // A flat hexagonal fan around vertex 0 with f = Re((x + iy)^3) = x^3 - 3xy^2: six sign changes.
  Eigen::MatrixX3d V(7, 3);
  V.row(0) << 0, 0, 0;
  for (int k = 0; k < 6; ++k) V.row(k + 1) << std::cos(k * M_PI / 3 + 0.1), std::sin(k * M_PI / 3 + 0.1), 0;
  Eigen::MatrixX3i F(6, 3);
  for (int k = 0; k < 6; ++k) F.row(k) << 0, k + 1, (k + 1) % 6 + 1;
  const Mesh m(V, F);
  Eigen::VectorXd f(7);
  for (int i = 0; i < 7; ++i) f[i] = std::pow(V(i, 0), 3) - 3 * V(i, 0) * V(i, 1) * V(i, 1);
  const CriticalVertices c = critical_vertices(m, f);
  EXPECT_EQ(c.type[0], CriticalType::saddle);
  EXPECT_EQ(c.multiplicity[0], 2);
  EXPECT_FALSE(c.on_boundary[0]);
  EXPECT_TRUE(c.on_boundary[1]);
}

TEST(CriticalVertices, BoundaryRuleOnOpenCylinder) {
  // f = x + 0.3 z (+ a little y against ties) across a cylinder along z: the bottom ring's lowest point is
  // the minimum, the top ring's highest point the maximum; the top ring's lowest point (where a level arc
  // touches the top border and splits) and the bottom ring's highest point (where two arcs merge) are
  // boundary saddles; the inside is regular.
  const Mesh m = test::open_cylinder(1.0, 2.0, 32, 20);
  const Eigen::VectorXd f = m.V() * Eigen::Vector3d(1.0, 0.01, 0.3);
  const CriticalVertices c = critical_vertices(m, f);
  EXPECT_EQ(c.num_minima, 1);
  EXPECT_EQ(c.num_maxima, 1);
  EXPECT_EQ(c.num_saddles, 2);
  for (const CriticalVertex& cv : c.critical) {
    EXPECT_TRUE(cv.on_boundary);
    const double z = m.V()(cv.vertex, 2), x = m.V()(cv.vertex, 0);
    const bool bottom_low = z == 0.0 && x < -0.99, bottom_high = z == 0.0 && x > 0.99;
    const bool top_low = z == 2.0 && x < -0.99, top_high = z == 2.0 && x > 0.99;
    switch (cv.type) {
      case CriticalType::minimum:
        EXPECT_TRUE(bottom_low);
        break;
      case CriticalType::maximum:
        EXPECT_TRUE(top_high);
        break;
      case CriticalType::saddle:
        EXPECT_TRUE(top_low || bottom_high);
        break;
      default:
        ADD_FAILURE() << "unexpected type";
    }
  }
  // Interior vertices have a cycle as link, boundary ones a path.
  for (int v = 0; v < m.num_vertices(); ++v) EXPECT_EQ(c.on_boundary[v], m.boundary_vertex()[v]);
}

TEST(CriticalVertices, IndexSumIsEulerCharacteristic) {
  // Holds for any function once ties are broken consistently: noisy values, quantised values with many ties.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Mesh sphere = test::icosphere(3);
  const Mesh torus = test::torus(2.0, 0.7, 32, 12);
  for (const Mesh* m : {&sphere, &torus}) {
    const int chi = m->report().euler_characteristic;
    Eigen::VectorXd noisy(m->num_vertices()), quantised(m->num_vertices());
    for (int v = 0; v < m->num_vertices(); ++v) {
      noisy[v] = u(rng);
      quantised[v] = std::round(3.0 * m->V()(v, 0) + u(rng));
    }
    for (const Eigen::VectorXd* f : {&noisy, &quantised}) {
      const CriticalVertices c = critical_vertices(*m, *f);
      EXPECT_EQ(index_sum(c), chi);
      EXPECT_GT(c.num_saddles, 0);
    }
  }
}

TEST(CriticalVertices, AbsentVerticesAndBadInput) {
  const Mesh m = test::merged(
      test::icosphere(2),
      test::transformed(test::icosphere(2), Eigen::Matrix3d::Identity(), Eigen::Vector3d(4, 0, 0)));
  Eigen::VectorXd f = test::height(m, test::near_z());
  const int half = m.num_vertices() / 2;
  f.tail(half).setConstant(std::nan(""));
  const CriticalVertices c = critical_vertices(m, f);
  EXPECT_EQ(c.num_minima, 1);
  EXPECT_EQ(c.num_maxima, 1);
  EXPECT_EQ(c.type.back(), CriticalType::absent);
  EXPECT_THROW(critical_vertices(m, Eigen::VectorXd::Zero(4)), InvalidInput);
  f[0] = -std::numeric_limits<double>::infinity();
  EXPECT_THROW(critical_vertices(m, f), InvalidInput);
}

}  // namespace
}  // namespace hskel
