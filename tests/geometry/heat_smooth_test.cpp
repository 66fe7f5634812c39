// heat_smooth against closed-form answers on a sphere: spherical harmonics are eigenfunctions of the
// Laplace-Beltrami operator (eigenvalue l (l + 1) / r^2), so one implicit step scales them by 1 / (1 + t l (l + 1) / r^2).
#include "hskel/geometry/heat_smooth.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hskel/core/error.h"
#include "hskel/geometry/cotan_laplacian.h"
#include "hskel/geometry/mass_matrix.h"
#include "hskel/harmonic/harmonic_field.h"
#include "hskel/mesh/closest_point.h"
#include "hskel/synth/synthetic_figure.h"
#include "test_support.h"

namespace hskel {
namespace {

TEST(HeatSmooth, SphericalHarmonicsDecayByTheirEigenvalue) {
  const double r = 2.0, t = 0.2;
  const Mesh m = test::icosphere(4, r);
  const Eigen::SparseMatrix<double> L = cotan_laplacian(m);
  const Eigen::VectorXd M = vertex_areas(m);
  const Eigen::VectorXd z = m.V().col(2) / r;                                    // l = 1
  const Eigen::VectorXd q = (3.0 * z.array().square() - 1.0).matrix();          // l = 2
  const Eigen::VectorXd xz = heat_smooth(L, M, z, t), xq = heat_smooth(L, M, q, t);
  const double fz = 1.0 / (1.0 + t * 2.0 / (r * r)), fq = 1.0 / (1.0 + t * 6.0 / (r * r));
  EXPECT_LT((xz - fz * z).cwiseAbs().maxCoeff(), 0.005);
  EXPECT_LT((xq - fq * q).cwiseAbs().maxCoeff(), 0.02);
  // The integral is kept (L's rows sum to zero).
  EXPECT_NEAR(M.dot(xq), M.dot(q), 1e-9 * M.sum());
}

TEST(HeatSmooth, DampsVertexNoiseAndKeepsTheSmoothPart) {
  const double r = 1.0;
  const Mesh m = test::icosphere(4, r);
  const Eigen::SparseMatrix<double> L = cotan_laplacian(m);
  const Eigen::VectorXd M = vertex_areas(m);
  const Eigen::VectorXd z = m.V().col(2);
  srand(11);
  const Eigen::VectorXd noise = 0.1 * Eigen::VectorXd::Random(m.num_vertices());
  // sqrt(t) about two edge lengths (icosphere(4) of radius 1: edges ~0.077).
  const double t = 0.15 * 0.15;
  const Eigen::VectorXd x = heat_smooth(L, M, z + noise, t);
  const Eigen::VectorXd expected = z / (1.0 + 2.0 * t);
  const double before = noise.norm() / std::sqrt(static_cast<double>(noise.size()));
  const double after = (x - expected).norm() / std::sqrt(static_cast<double>(x.size()));
  EXPECT_LT(after, 0.2 * before) << "noise RMS " << before << " -> " << after;
}

TEST(HeatSmooth, MeanCurvatureAgreesAcrossTwoMeshingsOfOneShape) {
  // The synthetic figure's rest pose meshed at two resolutions (grid cells 0.03 and 0.022 of its height): the same
  // surface, two triangulations. The mean curvature of the coarse one, against the fine one's at the closest
  // points, per vertex and smoothed at 0.01 sqrt(area) (ExtractOptions::curvature_smoothing's default).
  auto rest = [](double cell) {
    SyntheticFigureOptions o;
    o.num_poses = 1;
    o.cell_size = cell;
    o.cell_jitter = 0.0;
    return synthetic_figure(o).poses[0].mesh;
  };
  const Mesh a = rest(0.03), b = rest(0.022);
  ASSERT_GT(b.num_faces(), 1.5 * a.num_faces());
  const MeshOperators oa = mesh_operators(a), ob = mesh_operators(b);
  const double ta = 1e-4 * oa.vertex_area.sum(), tb = 1e-4 * ob.vertex_area.sum();
  const Eigen::VectorXd sa = heat_smooth(oa.L, oa.vertex_area, oa.mean_curvature, ta);
  const Eigen::VectorXd sb = heat_smooth(ob.L, ob.vertex_area, ob.mean_curvature, tb);
  const ClosestPointQuery q(b);
  double raw = 0.0, smoothed = 0.0, area = 0.0;
  for (int v = 0; v < a.num_vertices(); ++v) {
    const SurfacePoint p = q.closest(a.V().row(v).transpose());
    const double w = oa.vertex_area[v];
    raw += w * std::pow(oa.mean_curvature[v] - q.interpolate(ob.mean_curvature, p), 2);
    smoothed += w * std::pow(sa[v] - q.interpolate(sb, p), 2);
    area += w;
  }
  raw = std::sqrt(raw / area), smoothed = std::sqrt(smoothed / area);
  std::printf("mean curvature between the two meshings, RMS: per vertex %.4f, smoothed %.4f\n", raw, smoothed);
  EXPECT_LT(smoothed, 0.5 * raw);
}

TEST(HeatSmooth, TimeZeroAndInvalidArguments) {
  const Mesh m = test::icosphere(2);
  const Eigen::SparseMatrix<double> L = cotan_laplacian(m);
  const Eigen::VectorXd M = vertex_areas(m), f = m.V().col(0);
  EXPECT_EQ(heat_smooth(L, M, f, 0.0), f);
  EXPECT_THROW(heat_smooth(L, M, f, -1.0), InvalidInput);
  EXPECT_THROW(heat_smooth(L, M, f, std::nan("")), InvalidInput);
  EXPECT_THROW(heat_smooth(L, M, f.head(3), 0.1), InvalidInput);
  EXPECT_THROW(heat_smooth(L, Eigen::VectorXd::Zero(M.size()), f, 0.1), InvalidInput);
  EXPECT_THROW(heat_smooth(L, -M, f, 0.1), InvalidInput);
  EXPECT_EQ(heat_smooth(Eigen::SparseMatrix<double>(), Eigen::VectorXd(), Eigen::VectorXd(), 0.1).size(), 0);
}

}  // namespace
}  // namespace hskel
