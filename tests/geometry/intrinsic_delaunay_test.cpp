// Intrinsic Delaunay triangulation: on a flat mesh it is the planar Delaunay triangulation of the same points
// (every edge as long as the straight segment between its ends, every interior edge Delaunay), its Laplacian
// keeps linear precision; a Delaunay mesh is left alone; on a sphere meshed with obtuse slivers the heat method through
// it stays close to the great-circle distance where the mesh's own triangles do not.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hskel/core/error.h"
#include "hskel/geometry/cotan_laplacian.h"
#include "hskel/geometry/heat_geodesic.h"
#include "hskel/geometry/intrinsic_delaunay.h"
#include "hskel/geometry/mass_matrix.h"
#include "test_support.h"

namespace hskel {
namespace {

// An n by n grid on the unit square, sheared (x += shear y) and split along each cell's long diagonal: most
// faces are obtuse and most interior edges are not Delaunay.
Mesh sheared_grid(int n, double shear) {
  Eigen::MatrixX3d V((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) V.row(j * (n + 1) + i) << (i + shear * j) / n, static_cast<double>(j) / n, 0.0;
  Eigen::MatrixX3i F(2 * n * n, 3);
  int f = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      // With a positive shear the diagonal a-d is the long one.
      F.row(f++) << a, b, d;
      F.row(f++) << a, d, c;
    }
  return Mesh(V, F);
}

// A sphere of `rings` latitude bands and `segments` longitudes, each band's longitudes turned by `twist` of a
// segment against the band below, split along the long diagonals: thin obtuse triangles everywhere.
Mesh twisted_uv_sphere(int rings, int segments, double twist) {
  std::vector<Eigen::Vector3d> P{{0.0, 0.0, 1.0}};
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double theta = M_PI * r / rings, phi = 2.0 * M_PI * (s + twist * r) / segments;
      P.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    }
  P.emplace_back(0.0, 0.0, -1.0);
  const int south = static_cast<int>(P.size()) - 1;
  auto at = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  std::vector<Eigen::Vector3i> F;
  for (int s = 0; s < segments; ++s) F.emplace_back(0, at(1, s), at(1, s + 1));
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const int a = at(r, s), b = at(r, s + 1), c = at(r + 1, s), d = at(r + 1, s + 1);
      F.emplace_back(a, c, d);
      F.emplace_back(a, d, b);
    }
  for (int s = 0; s < segments; ++s) F.emplace_back(south, at(rings - 1, s + 1), at(rings - 1, s));
  Eigen::MatrixX3d V(P.size(), 3);
  for (size_t i = 0; i < P.size(); ++i) V.row(i) = P[i].transpose();
  Eigen::MatrixX3i FF(F.size(), 3);
  for (size_t i = 0; i < F.size(); ++i) FF.row(i) = F[i].transpose();
  return Mesh(V, FF);
}

// The fraction of the mesh's interior edges whose opposite angles sum to more than pi.
double non_delaunay_fraction(const Mesh& mesh) {
  const IntrinsicTriangulation T = extrinsic_triangulation(mesh);
  const Eigen::MatrixX3d c = half_cotangents(T);
  int interior = 0, bad = 0;
  for (int e = 0; e < mesh.num_edges(); ++e) {
    const int f = mesh.EF()(e, 0), g = mesh.EF()(e, 1);
    if (f < 0 || g < 0) continue;
    ++interior;
    double sum = 0.0;
    for (int face : {f, g})
      for (int k = 0; k < 3; ++k)
        if (mesh.FE()(face, (k + 1) % 3) == e) sum += c(face, k);
    if (sum < 0.0) ++bad;
  }
  return interior > 0 ? static_cast<double>(bad) / interior : 0.0;
}

TEST(IntrinsicDelaunay, FlatMeshBecomesThePlanarDelaunayTriangulation) {
  const Mesh m = sheared_grid(10, 1.5);
  EXPECT_GT(non_delaunay_fraction(m), 0.3);
  const IntrinsicTriangulation T = intrinsic_delaunay(m);
  EXPECT_GT(T.flips, 50);
  EXPECT_EQ(T.F.rows(), m.num_faces());
  // Flat and convex: every intrinsic edge is the straight segment between its ends.
  double worst = 0.0;
  for (int f = 0; f < T.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      worst = std::max(worst, std::abs(T.l(f, k) - (m.V().row(T.F(f, (k + 1) % 3)) - m.V().row(T.F(f, k))).norm()));
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(face_areas(T).sum(), face_areas(m).sum(), 1e-12);
  // Linear precision: L annihilates constants, and the coordinates at interior vertices.
  const Eigen::SparseMatrix<double> L = cotan_laplacian(T, m.num_vertices());
  EXPECT_LT((L * Eigen::VectorXd::Ones(m.num_vertices())).cwiseAbs().maxCoeff(), 1e-9);
  const Eigen::VectorXd Lx = L * m.V().col(0), Ly = L * m.V().col(1);
  std::vector<bool> on_boundary(m.num_vertices(), false);
  for (int e = 0; e < m.num_edges(); ++e)
    if (m.is_boundary_edge(e)) on_boundary[m.E()(e, 0)] = on_boundary[m.E()(e, 1)] = true;
  for (int i = 0; i < m.num_vertices(); ++i)
    if (!on_boundary[i]) {
      EXPECT_NEAR(Lx[i], 0.0, 1e-9) << "vertex " << i;
      EXPECT_NEAR(Ly[i], 0.0, 1e-9) << "vertex " << i;
    }
  // Flat, the intrinsic triangles are straight triangles: as a mesh, every interior edge passes the Delaunay
  // test (no negative cotan weight inside) and flipping again changes nothing.
  const Mesh flipped(m.V(), T.F);
  EXPECT_EQ(non_delaunay_fraction(flipped), 0.0);
  EXPECT_EQ(intrinsic_delaunay(flipped).flips, 0);
}

TEST(IntrinsicDelaunay, DelaunayMeshIsLeftAlone) {
  const Mesh m = test::icosphere(3);
  EXPECT_EQ(non_delaunay_fraction(m), 0.0);
  const IntrinsicTriangulation T = intrinsic_delaunay(m);
  EXPECT_EQ(T.flips, 0);
  EXPECT_EQ(T.F, m.F());
  const Eigen::SparseMatrix<double> L = cotan_laplacian(T, m.num_vertices());
  EXPECT_LT((Eigen::MatrixXd(L) - Eigen::MatrixXd(cotan_laplacian(m))).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(IntrinsicDelaunay, IrregularSphereStaysAValidTriangulation) {
  // An icosphere whose vertices are slid far along the surface: slivers, valence-3 vertices whose faces can end up
  // sharing two edges after flips. Every face must stay a real triangle and the area must be kept.
  const Mesh ico = test::icosphere(3);
  Eigen::MatrixX3d V = ico.V();
  unsigned state = 12345;
  auto uniform = [&] { return (state = state * 1103515245u + 12345u) / 4294967296.0 - 0.5; };
  for (int i = 0; i < V.rows(); ++i) {
    const Eigen::Vector3d p = V.row(i);
    V.row(i) = (p + 0.12 * Eigen::Vector3d(uniform(), uniform(), uniform())).normalized().transpose();
  }
  const Mesh m(V, ico.F());
  EXPECT_GT(non_delaunay_fraction(m), 0.05);
  const IntrinsicTriangulation T = intrinsic_delaunay(m);
  EXPECT_GT(T.flips, 50);
  for (int f = 0; f < T.F.rows(); ++f) {
    const double a = T.l(f, 0), b = T.l(f, 1), c = T.l(f, 2);
    ASSERT_TRUE(std::isfinite(a) && std::isfinite(b) && std::isfinite(c)) << "face " << f;
    EXPECT_GT(a, 0.0);
    EXPECT_LE(a, b + c + 1e-12);
    EXPECT_LE(b, a + c + 1e-12);
    EXPECT_LE(c, a + b + 1e-12);
  }
  EXPECT_NEAR(face_areas(T).sum(), face_areas(m).sum(), 1e-9 * face_areas(m).sum());
  const Eigen::VectorXd d = heat_geodesic_distance(m, 0);
  EXPECT_TRUE(d.allFinite());
  EXPECT_GT(d.maxCoeff(), 0.9 * M_PI);  // the far pole of the unit sphere
  EXPECT_LT(d.maxCoeff(), 1.1 * M_PI);
}

// Two equilateral triangles, sides 1 and 2: areas sqrt(3)/4 and sqrt(3), so the area-weighted mean edge is
// (1/4 x 1 + 1 x 2) / (5/4) = 1.8 where the mean edge is 1.5.
TEST(IntrinsicDelaunay, AreaWeightedEdgeLengthWeighsEachFaceByItsArea) {
  Eigen::MatrixX3d V(6, 3);
  V << 0, 0, 0, 1, 0, 0, 0.5, std::sqrt(3.0) / 2, 0, 5, 0, 0, 7, 0, 0, 6, std::sqrt(3.0), 0;
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 3, 4, 5;
  const Mesh m(V, F);
  const IntrinsicTriangulation T = extrinsic_triangulation(m);
  EXPECT_NEAR(face_areas(T)[0], std::sqrt(3.0) / 4, 1e-12);
  EXPECT_NEAR(face_areas(T)[1], std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(m.mean_edge_length(), 1.5, 1e-12);
  EXPECT_NEAR(area_weighted_edge_length(T), 1.8, 1e-12);
  EXPECT_EQ(area_weighted_edge_length(IntrinsicTriangulation{}), 0.0);
}

// A 3-4-5 right triangle with its hypotenuse along x: the right angle's corner at (1.8, 2.4).
TEST(IntrinsicDelaunay, ThirdCornerLaysATriangleOutFromItsLengths) {
  const Eigen::Vector2d c = third_corner(5.0, 3.0, 4.0);
  EXPECT_NEAR(c.x(), 1.8, 1e-12);
  EXPECT_NEAR(c.y(), 2.4, 1e-12);
  EXPECT_NEAR(third_corner(2.0, 1.0, 1.0).y(), 0.0, 1e-12);  // on the base: degenerate
  EXPECT_EQ(third_corner(0.0, 1.0, 1.0), Eigen::Vector2d::Zero());
}

TEST(IntrinsicDelaunay, InvalidOptionsThrow) {
  IntrinsicDelaunayOptions o;
  o.tolerance = -1.0;
  EXPECT_THROW(intrinsic_delaunay(test::icosphere(1), o), InvalidInput);
  o = {};
  o.max_flips_per_edge = 0;
  EXPECT_THROW(intrinsic_delaunay(test::icosphere(1), o), InvalidInput);
}

TEST(HeatGeodesic, ObtuseSphereIsAccurateThroughTheIntrinsicDelaunayTriangulation) {
  const Mesh m = twisted_uv_sphere(24, 96, 0.5);
  EXPECT_GT(non_delaunay_fraction(m), 0.3);
  const int source = 1 + 11 * 96;  // on the band next to the equator
  const Eigen::Vector3d s = m.V().row(source);
  auto mean_relative_error = [&](const Eigen::VectorXd& d) {
    double sum = 0.0;
    int n = 0;
    for (int i = 0; i < m.num_vertices(); ++i) {
      const double exact = std::acos(std::clamp(s.dot(m.V().row(i)), -1.0, 1.0));
      if (exact < 0.3) continue;
      sum += std::abs(d[i] - exact) / exact, ++n;
    }
    return sum / n;
  };
  // A flip re-triangulates a flat quad: the area is kept exactly, curved surface or not.
  const IntrinsicTriangulation T = intrinsic_delaunay(m);
  EXPECT_GT(T.flips, 1000);
  EXPECT_NEAR(face_areas(T).sum(), face_areas(m).sum(), 1e-9 * face_areas(m).sum());
  const Eigen::VectorXd area = vertex_areas(m);
  const IntrinsicTriangulation own = extrinsic_triangulation(m);
  const HeatGeodesicSolver plain(m, own, cotan_laplacian(m), area);
  const double e_plain = mean_relative_error(plain.distance({source}));
  const double e_idt = mean_relative_error(heat_geodesic_distance(m, source));
  std::printf("twisted sphere: heat-method distance, mean relative error %.4f on its own triangles, %.4f through "
              "its intrinsic Delaunay triangulation\n", e_plain, e_idt);
  EXPECT_LT(e_idt, 0.5 * e_plain);
  EXPECT_LT(e_idt, 0.02);
}

}  // namespace
}  // namespace hskel
