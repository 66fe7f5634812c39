#include "hskel/synth/marching_tetrahedra.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "hskel/core/error.h"
#include "hskel/mesh/mesh.h"

namespace hskel {
namespace {

constexpr double kPi = 3.14159265358979323846;

ImplicitFunction sphere(double r, const Eigen::Vector3d& c = Eigen::Vector3d::Zero()) {
  return [r, c](const Eigen::Vector3d& x) { return (x - c).norm() - r; };
}

double min_angle_degrees(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  double best = 180.0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = V.row(F(f, k)), b = V.row(F(f, (k + 1) % 3)), c = V.row(F(f, (k + 2) % 3));
      best = std::min(best, std::atan2((b - a).cross(c - a).norm(), (b - a).dot(c - a)) * 180.0 / kPi);
    }
  return best;
}

// Signed volume enclosed by an oriented closed mesh (positive when the normals point outwards).
double signed_volume(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  double vol = 0.0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    vol += a.dot(b.cross(c)) / 6.0;
  }
  return vol;
}

void expect_closed_manifold(const Mesh& m, int euler, int components) {
  EXPECT_EQ(m.report().boundary_loops, 0);
  EXPECT_EQ(m.report().non_manifold_edges, 0);
  EXPECT_EQ(m.report().non_manifold_vertices, 0);
  EXPECT_EQ(m.report().unreferenced_vertices, 0);
  EXPECT_EQ(m.report().components, components);
  EXPECT_EQ(m.report().euler_characteristic, euler);
}

IsoGrid grid_around_sphere(double r, double cell, const Eigen::Vector3d& shift) {
  return iso_grid_around(Eigen::Vector3d::Constant(-r), Eigen::Vector3d::Constant(r), cell, 2, shift);
}

TEST(MarchingTetrahedra, RawSphereIsClosedManifoldNearTheSphere) {
  const double r = 1.0;
  MarchingTetrahedraOptions options;
  options.relax_iterations = 0;
  const IsoSurface s =
      marching_tetrahedra(sphere(r), grid_around_sphere(r, 0.1, {0.31, 0.67, 0.12}), options);
  const Mesh m(s.V, s.F);
  expect_closed_manifold(m, 2, 1);
  for (int v = 0; v < m.num_vertices(); ++v) EXPECT_NEAR(m.V().row(v).norm(), r, 0.01 * r);
  EXPECT_NEAR(m.area(), 4.0 * kPi * r * r, 0.02 * 4.0 * kPi * r * r);
  EXPECT_NEAR(signed_volume(s.V, s.F), 4.0 / 3.0 * kPi * r * r * r, 0.03 * 4.0 / 3.0 * kPi);
}

TEST(MarchingTetrahedra, RelaxedSphereIsOnTheSphereWithGoodTriangles) {
  const double r = 1.0;
  const IsoSurface raw = marching_tetrahedra(sphere(r), grid_around_sphere(r, 0.1, {0.31, 0.67, 0.12}),
                                             MarchingTetrahedraOptions{0});
  const IsoSurface s = marching_tetrahedra(sphere(r), grid_around_sphere(r, 0.1, {0.31, 0.67, 0.12}));
  const Mesh m(s.V, s.F);
  expect_closed_manifold(m, 2, 1);
  // Relaxation keeps the connectivity and puts every vertex on the surface.
  EXPECT_EQ(s.F, raw.F);
  for (int v = 0; v < m.num_vertices(); ++v) EXPECT_NEAR(m.V().row(v).norm(), r, 1e-9);
  EXPECT_NEAR(m.area(), 4.0 * kPi * r * r, 0.02 * 4.0 * kPi * r * r);
  EXPECT_GT(signed_volume(s.V, s.F), 0.97 * 4.0 / 3.0 * kPi);
  EXPECT_EQ(m.report().degenerate_faces, 0);
  const double raw_angle = min_angle_degrees(raw.V, raw.F), angle = min_angle_degrees(s.V, s.F);
  RecordProperty("raw_min_angle_degrees", std::to_string(raw_angle));
  RecordProperty("relaxed_min_angle_degrees", std::to_string(angle));
  std::cout << "[ sphere   ] " << m.num_vertices() << " vertices, " << m.num_faces()
            << " faces, min angle raw " << raw_angle << " deg, relaxed " << angle << " deg\n";
  EXPECT_GT(angle, 10.0);
  EXPECT_GT(angle, raw_angle);
}

TEST(MarchingTetrahedra, FacesPointOutwards) {
  const IsoSurface s = marching_tetrahedra(sphere(0.7), grid_around_sphere(0.7, 0.09, {0.5, 0.1, 0.9}));
  for (Eigen::Index f = 0; f < s.F.rows(); ++f) {
    const Eigen::Vector3d a = s.V.row(s.F(f, 0)), b = s.V.row(s.F(f, 1)), c = s.V.row(s.F(f, 2));
    EXPECT_GT((b - a).cross(c - a).dot(a + b + c), 0.0) << "face " << f;
  }
}

TEST(MarchingTetrahedra, SamplesExactlyOnTheSurfaceAreNudged) {
  // cell 0.125 and origin -1.5 are exact in binary, so the nodes (+-1, 0, 0), ... have phi == 0 exactly.
  IsoGrid grid;
  grid.origin = Eigen::Vector3d::Constant(-1.5);
  grid.cell = 0.125;
  grid.nodes = Eigen::Vector3i::Constant(25);
  ASSERT_EQ(sphere(1.0)(grid.origin + grid.cell * Eigen::Vector3d(20, 12, 12)), 0.0);
  for (int iterations : {0, 8}) {
    MarchingTetrahedraOptions options;
    options.relax_iterations = iterations;
    const IsoSurface s = marching_tetrahedra(sphere(1.0), grid, options);
    const Mesh m(s.V, s.F);
    expect_closed_manifold(m, 2, 1);
    if (iterations > 0) {
      EXPECT_EQ(m.report().degenerate_faces, 0);
    }
  }
}

TEST(MarchingTetrahedra, TorusHasGenusOne) {
  const double R = 1.0, r = 0.35;
  const ImplicitFunction torus = [R, r](const Eigen::Vector3d& x) {
    return Eigen::Vector2d(Eigen::Vector2d(x.x(), x.y()).norm() - R, x.z()).norm() - r;
  };
  const IsoGrid grid = iso_grid_around({-R - r, -R - r, -r}, {R + r, R + r, r}, 0.07, 2, {0.2, 0.4, 0.6});
  const IsoSurface s = marching_tetrahedra(torus, grid);
  const Mesh m(s.V, s.F);
  expect_closed_manifold(m, 0, 1);
  EXPECT_NEAR(m.area(), 4.0 * kPi * kPi * R * r, 0.02 * 4.0 * kPi * kPi * R * r);
}

TEST(MarchingTetrahedra, SeparateBlobsGiveSeparateComponents) {
  const ImplicitFunction two = [](const Eigen::Vector3d& x) {
    return std::min(sphere(0.5, {-1, 0, 0})(x), sphere(0.3, {1, 0, 0})(x));
  };
  const IsoSurface s = marching_tetrahedra(two, iso_grid_around({-1.5, -0.5, -0.5}, {1.3, 0.5, 0.5}, 0.08));
  const Mesh m(s.V, s.F);
  expect_closed_manifold(m, 4, 2);
}

TEST(MarchingTetrahedra, ScaleSweep) {
  for (double scale : {1e-3, 1.0, 1e3}) {
    const double r = scale;
    const IsoSurface s = marching_tetrahedra(sphere(r), grid_around_sphere(r, 0.12 * r, {0.3, 0.3, 0.3}));
    const Mesh m(s.V, s.F);
    expect_closed_manifold(m, 2, 1);
    EXPECT_NEAR(m.area(), 4.0 * kPi * r * r, 0.02 * 4.0 * kPi * r * r) << "scale " << scale;
    for (int v = 0; v < m.num_vertices(); ++v) EXPECT_NEAR(m.V().row(v).norm(), r, 1e-6 * r);
  }
}

TEST(MarchingTetrahedra, OpenWhereTheSurfaceLeavesTheGrid) {
  IsoGrid grid;  // covers only z >= -0.3 of a unit sphere
  grid.origin = {-1.3, -1.3, -0.3};
  grid.cell = 0.1;
  grid.nodes = {27, 27, 17};
  const IsoSurface s = marching_tetrahedra(sphere(1.0), grid, MarchingTetrahedraOptions{0});
  const Mesh m(s.V, s.F);
  EXPECT_EQ(m.report().boundary_loops, 1);
  EXPECT_EQ(m.report().non_manifold_edges, 0);
}

TEST(MarchingTetrahedra, EmptyWhenNoCrossing) {
  const IsoSurface s = marching_tetrahedra(sphere(0.01, {5, 5, 5}), grid_around_sphere(1.0, 0.2, {0, 0, 0}));
  EXPECT_EQ(s.F.rows(), 0);
  EXPECT_EQ(s.V.rows(), 0);
}

TEST(MarchingTetrahedra, GridAroundCoversThePaddedBox) {
  const Eigen::Vector3d lo(-0.3, 0.1, 2.0), hi(0.4, 0.15, 2.9);
  const double cell = 0.07;
  const IsoGrid g = iso_grid_around(lo, hi, cell, 2, {0.5, 1.0, 0.0});
  const Eigen::Vector3d last = g.origin + cell * (g.nodes - Eigen::Vector3i::Ones()).cast<double>();
  for (int a = 0; a < 3; ++a) {
    EXPECT_LE(g.origin[a], lo[a] - 2.0 * cell + 1e-12);
    EXPECT_GE(last[a], hi[a] + 2.0 * cell - 1e-12);
    EXPECT_LT(last[a], hi[a] + 4.0 * cell);
  }
  EXPECT_NEAR(g.origin.x(), lo.x() - 2.5 * cell, 1e-12);
}

TEST(MarchingTetrahedra, InvalidInputThrows) {
  const IsoGrid good = grid_around_sphere(1.0, 0.2, {0, 0, 0});
  EXPECT_THROW(marching_tetrahedra(ImplicitFunction(), good), InvalidInput);
  IsoGrid bad = good;
  bad.cell = 0.0;
  EXPECT_THROW(marching_tetrahedra(sphere(1.0), bad), InvalidInput);
  bad = good;
  bad.nodes.y() = 1;
  EXPECT_THROW(marching_tetrahedra(sphere(1.0), bad), InvalidInput);
  bad = good;
  bad.nodes = Eigen::Vector3i::Constant(100000);
  EXPECT_THROW(marching_tetrahedra(sphere(1.0), bad), InvalidInput);
  const ImplicitFunction nan = [](const Eigen::Vector3d&) {
    return std::numeric_limits<double>::quiet_NaN();
  };
  EXPECT_THROW(marching_tetrahedra(nan, good), InvalidInput);
  MarchingTetrahedraOptions options;
  options.relax_iterations = -1;
  std::string why;
  EXPECT_FALSE(options.is_valid(&why));
  EXPECT_FALSE(why.empty());
  EXPECT_THROW(marching_tetrahedra(sphere(1.0), good, options), InvalidInput);
  EXPECT_THROW(iso_grid_around({0, 0, 0}, {1, 1, 1}, -1.0), InvalidInput);
  EXPECT_THROW(iso_grid_around({0, 0, 0}, {-1, 1, 1}, 0.1), InvalidInput);
  EXPECT_THROW(iso_grid_around({0, 0, 0}, {1, 1, 1}, 0.1, 2, {0.5, 1.5, 0.0}), InvalidInput);
}

}  // namespace
}  // namespace hskel
