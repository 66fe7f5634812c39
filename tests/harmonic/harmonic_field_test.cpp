// Harmonic field (SPEC stages 2-3) on shapes with known extremities: the synthetic figure (limb tips known
// exactly) and the Sumner horse.
#include "hskel/harmonic/harmonic_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hskel/core/error.h"
#include "hskel/io/read_mesh.h"
#include "hskel/synth/synthetic_figure.h"
#include "test_support.h"

namespace hskel {
namespace {

const SyntheticFigure& figure() { return test::cached_synthetic_figure(3, 0.035); }

TEST(HarmonicField, PoissonExtremaLandOnLimbTips) {
  const SyntheticFigure& fig = figure();
  for (size_t k = 0; k < fig.poses.size(); ++k) {
    const SyntheticPose& pose = fig.poses[k];
    const HarmonicFieldResult r = harmonic_field(pose.mesh, pose.source_vertex);
    const double diag = pose.mesh.bbox_diagonal();
    // tips: head tip (the source) first, then one per limb.
    ASSERT_EQ(r.extremities.size(), static_cast<size_t>(pose.tips.rows() - 1)) << "pose " << k;
    for (int t = 1; t < pose.tips.rows(); ++t) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& e : r.extremities)
        nearest = std::min(nearest, (pose.mesh.V().row(e.vertex) - pose.tips.row(t)).norm());
      EXPECT_LT(nearest, 0.03 * diag) << "pose " << k << " tip " << fig.tip_names[t];
    }
  }
}

TEST(HarmonicField, NormalisedWithMaximumPrincipleAndSymmetricValues) {
  const SyntheticPose& pose = figure().poses[0];  // the rest pose is mirror-symmetric
  const HarmonicFieldResult r = harmonic_field(pose.mesh, pose.source_vertex);
  EXPECT_EQ(r.f[pose.source_vertex], 0.0);
  EXPECT_GE(r.f.minCoeff(), -1e-12);
  EXPECT_LE(r.f.maxCoeff(), 1.0 + 1e-12);
  double vmax = 0.0;
  for (const auto& e : r.extremities) {
    EXPECT_DOUBLE_EQ(r.f[e.vertex], e.value);
    vmax = std::max(vmax, e.value);
  }
  EXPECT_DOUBLE_EQ(vmax, 1.0);
  // Left and right limbs of a symmetric figure fall in the same symmetry group and share one value.
  std::map<int, int> group_size;
  for (const auto& e : r.extremities) ++group_size[e.symmetry_group];
  for (const auto& [g, n] : group_size) EXPECT_EQ(n, 2) << "group " << g;
  // The field is harmonic: L f vanishes away from the constraint discs. Within 1.5 disc radii of their centres
  // the mesh may have been refined (constraint_max_edge), and f is harmonic for the refined mesh's L there: the
  // check leaves out that zone and two edges around it.
  const Eigen::VectorXd Lf = r.operators.L * r.f;
  double longest = 0.0;
  for (int e = 0; e < pose.mesh.num_edges(); ++e)
    longest = std::max(longest, (pose.mesh.V().row(pose.mesh.E()(e, 0)) - pose.mesh.V().row(pose.mesh.E()(e, 1))).norm());
  const double radius = HarmonicFieldOptions{}.constraint_radius * std::sqrt(pose.mesh.area());
  const double zone = 1.5 * radius + 2.0 * longest;
  std::vector<int> centres{pose.source_vertex};
  for (const auto& e : r.extremities) centres.push_back(e.vertex);
  int checked = 0;
  for (int i = 0; i < pose.mesh.num_vertices(); ++i) {
    bool near = false;
    for (int c : centres) near = near || (pose.mesh.V().row(i) - pose.mesh.V().row(c)).norm() <= zone;
    if (near) continue;
    EXPECT_NEAR(Lf[i], 0.0, 1e-9) << "vertex " << i;
    ++checked;
  }
  EXPECT_GT(checked, pose.mesh.num_vertices() / 2);
}

TEST(HarmonicField, SecondComponentGetsNaNAndWarning) {
  const Mesh a = test::icosphere(3);
  Eigen::MatrixX3d V(a.num_vertices() * 2, 3);
  V << a.V(), a.V().array() * 0.1 + 3.0;
  Eigen::MatrixX3i F(a.num_faces() * 2, 3);
  F << a.F(), a.F().array() + a.num_vertices();
  const Mesh m(V, F);
  int warnings = 0;
  Reporter rep;
  rep.on_log = [&](LogLevel l, const std::string&) { warnings += l == LogLevel::warning; };
  const HarmonicFieldResult r = harmonic_field(m, 0, {}, rep);
  EXPECT_GE(warnings, 1);
  EXPECT_TRUE(std::isnan(r.f[a.num_vertices() + 3]));
  EXPECT_TRUE(std::isfinite(r.f[5]));
  // The sphere's only persistent maximum of p is (near) the antipode of the source.
  ASSERT_EQ(r.extremities.size(), 1u);
  EXPECT_LT(m.V().row(r.extremities[0].vertex).dot(m.V().row(0)), -0.9);
}

// Constraint discs make the field a function of the surface, not of the resolution: the same sphere at
// two resolutions gives the same f at the same points (a point constraint would differ by log(h1 / h2)).
TEST(HarmonicField, ConstraintDiscsMakeTheFieldResolutionIndependent) {
  const Mesh coarse = test::icosphere(3), fine = test::icosphere(5);
  // Source at the north pole (vertex 0 of the icosahedron is (-1, t, 0) normalised: find the top vertex).
  auto top = [](const Mesh& m) {
    int v = 0;
    m.V().col(1).maxCoeff(&v);
    return v;
  };
  auto worst_difference = [&](double radius) {
    HarmonicFieldOptions o;
    o.constraint_radius = radius;
    const HarmonicFieldResult a = harmonic_field(coarse, top(coarse), o), b = harmonic_field(fine, top(fine), o);
    // f depends on the height only; compare at the coarse vertices (which are fine vertices too).
    double worst = 0.0;
    for (int i = 0; i < coarse.num_vertices(); ++i) {
      int j = 0;
      (fine.V().rowwise() - coarse.V().row(i)).rowwise().squaredNorm().minCoeff(&j);
      worst = std::max(worst, std::abs(a.f[i] - b.f[j]));
    }
    return worst;
  };
  const double point = worst_difference(0.0), disc = worst_difference(0.06);
  std::printf("worst |f_coarse - f_fine|: point constraints %.4f, discs %.4f\n", point, disc);
  EXPECT_LT(disc, 0.7 * point);
  EXPECT_LT(disc, 0.05);
}

// Two discs of geodesic radius rho at the poles of the unit sphere: f is exactly
// log(tan(theta / 2) / tan(rho / 2)) / log(tan((pi - rho) / 2) / tan(rho / 2)) at polar angle theta (the sphere is
// conformal to the plane through tan(theta / 2)). On a sphere whose edges are longer than rho, each disc holds its
// centre alone unless the mesh is refined there (HarmonicFieldOptions::constraint_max_edge).
TEST(HarmonicField, DiscsOnACoarseSphereGiveTheExactField) {
  const Mesh m = test::icosphere(3);  // edges about 0.14 long
  int north = 0, south = 0;
  m.V().col(1).maxCoeff(&north);
  m.V().col(1).minCoeff(&south);
  const Eigen::Vector3d pole = m.V().row(north).transpose();
  auto worst_error = [&](double max_edge) {
    HarmonicFieldOptions o;
    o.constraint_radius = 0.03;  // rho = 0.03 sqrt(4 pi) = 0.106, under one edge
    o.constraint_max_edge = max_edge;
    const double rho = o.constraint_radius * std::sqrt(m.area());
    Extremity e;
    e.vertex = south;
    e.value = 1.0;
    const Eigen::VectorXd f = harmonic_function(m, mesh_operators(m).L, north, {e}, o);
    auto exact = [&](double theta) {
      return std::log(std::tan(theta / 2) / std::tan(rho / 2)) /
             std::log(std::tan((M_PI - rho) / 2) / std::tan(rho / 2));
    };
    double worst = 0.0;
    for (int i = 0; i < m.num_vertices(); ++i) {
      const double theta = std::acos(std::clamp(pole.dot(m.V().row(i).transpose().normalized()), -1.0, 1.0));
      if (theta < 2 * rho || theta > M_PI - 2 * rho) continue;
      worst = std::max(worst, std::abs(f[i] - exact(theta)));
    }
    return worst;
  };
  const double unrefined = worst_error(0.0), refined = worst_error(0.5);
  std::printf("worst |f - exact| away from the discs: unrefined %.4f, refined %.4f\n", unrefined, refined);
  EXPECT_LT(refined, 0.03);
  EXPECT_LT(refined, 0.5 * unrefined);
}

TEST(HarmonicField, BadInputThrows) {
  const Mesh m = test::icosphere(2);
  EXPECT_THROW(harmonic_field(m, -1), InvalidInput);
  EXPECT_THROW(harmonic_field(m, m.num_vertices()), InvalidInput);
  HarmonicFieldOptions o;
  o.min_persistence = 2.0;
  EXPECT_THROW(harmonic_field(m, 0, o), InvalidInput);
  EXPECT_THROW(harmonic_function(m, mesh_operators(m).L, 0, {}), InvalidInput);
  o = HarmonicFieldOptions();
  o.constraint_max_edge = -1.0;
  EXPECT_THROW(harmonic_field(m, 0, o), InvalidInput);
}

TEST(HarmonicField, SumnerHorseFeetAndTail) {
  HSKEL_REQUIRE_SHARED(path, "sumner-deftransfer/horse-poses/horse-poses.obj");
  const Mesh m = read_mesh(path);
  int nose = 0;
  m.V().col(2).maxCoeff(&nose);  // y up, +z forward in this data set
  const HarmonicFieldResult r = harmonic_field(m, nose);
  // Four hooves (lowest points, y ~ 0) and the tail must be among the extremities.
  int low = 0;
  for (const auto& e : r.extremities) low += m.V()(e.vertex, 1) < 0.1;
  EXPECT_EQ(low, 4);
  EXPECT_GE(r.extremities.size(), 5u);
  EXPECT_LE(r.extremities.size(), 8u);
}

}  // namespace
}  // namespace hskel
