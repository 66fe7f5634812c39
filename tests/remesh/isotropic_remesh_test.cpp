// CGAL isotropic remeshing (optional GPL target) and the triangulation invariance it lets us test: the
// harmonic field and the heat-method distances of a pose and of its remeshed copy, sampled at the same surface
// points, agree.
#include "hskel/remesh/isotropic_remesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "hskel/core/error.h"
#include "hskel/geometry/heat_geodesic.h"
#include "hskel/geometry/intrinsic_delaunay.h"
#include "hskel/geometry/mass_matrix.h"
#include "hskel/harmonic/harmonic_field.h"
#include "hskel/io/read_mesh.h"
#include "hskel/mesh/closest_point.h"
#include "test_support.h"

namespace hskel {
namespace {

TEST(IsotropicRemesh, SphereStaysASphereWithANewTriangulation) {
  const Mesh m = test::icosphere(4);
  IsotropicRemeshOptions o;
  o.target_edge_length = 0.12;
  const Mesh r = isotropic_remesh(m, o);
  EXPECT_NE(r.num_vertices(), m.num_vertices());
  EXPECT_EQ(r.report().boundary_loops, 0);
  EXPECT_EQ(r.report().euler_characteristic, 2);
  EXPECT_NEAR(r.mean_edge_length(), 0.12, 0.03);
  for (int i = 0; i < r.num_vertices(); ++i) EXPECT_NEAR(r.V().row(i).norm(), 1.0, 0.01);
}

TEST(IsotropicRemesh, FillHolesClosesTheSurface) {
  const Mesh tube = test::open_cylinder(0.5, 2.0, 32, 40);  // two boundary loops
  ASSERT_EQ(tube.report().boundary_loops, 2);
  IsotropicRemeshOptions o;
  o.target_edge_length = 0.1;
  o.fill_holes = true;
  const Mesh closed = isotropic_remesh(tube, o);
  EXPECT_EQ(closed.report().boundary_loops, 0);
  EXPECT_EQ(closed.report().euler_characteristic, 2);
  EXPECT_EQ(closed.num_components(), 1);
  // The faired caps are domes: more area than two flat discs of radius 0.5, less than two hemispheres.
  EXPECT_GT(closed.area(), tube.area() + 2.0 * M_PI * 0.25);
  EXPECT_LT(closed.area(), tube.area() + 2.0 * 2.0 * M_PI * 0.25);
  o.fill_holes = false;
  EXPECT_EQ(isotropic_remesh(tube, o).report().boundary_loops, 2);
}

TEST(IsotropicRemesh, InvalidOptionsThrow) {
  IsotropicRemeshOptions o;
  o.relative_edge_length = 0.0;
  EXPECT_THROW(isotropic_remesh(test::icosphere(1), o), InvalidInput);
}

TEST(IsotropicRemesh, HarmonicFieldOfRemeshedHorseAgrees) {
  HSKEL_REQUIRE_SHARED(path, "sumner-deftransfer/horse-poses/horse-poses.obj");
  const Mesh a = read_mesh(path);
  IsotropicRemeshOptions o;
  o.target_edge_length = 1.3 * a.mean_edge_length();  // a coarser, different triangulation
  const Mesh b = isotropic_remesh(a, o);
  ASSERT_NE(a.num_vertices(), b.num_vertices());
  int nose_a = 0;
  a.V().col(2).maxCoeff(&nose_a);  // y up, +z forward
  const ClosestPointQuery qb(b);
  const int nose_b = qb.nearest_vertex(a.V().row(nose_a).transpose());
  const HarmonicFieldResult fa = harmonic_field(a, nose_a), fb = harmonic_field(b, nose_b);
  ASSERT_EQ(fa.extremities.size(), fb.extremities.size());
  // Sample f of the original at the remeshed vertices (which lie on the original surface).
  const ClosestPointQuery qa(a);
  std::vector<double> diff;
  for (int v = 0; v < b.num_vertices(); ++v) {
    const SurfacePoint s = qa.closest(b.V().row(v).transpose());
    diff.push_back(std::abs(qa.interpolate(fa.f, s) - fb.f[v]));
  }
  std::sort(diff.begin(), diff.end());
  double mean = 0.0;
  for (double d : diff) mean += d / diff.size();
  const double p95 = diff[static_cast<size_t>(0.95 * (diff.size() - 1))];
  std::printf("horse %d -> %d vertices: |f_a - f_b| mean %.4f, 95th percentile %.4f, max %.4f\n", a.num_vertices(),
              b.num_vertices(), mean, p95, diff.back());
  EXPECT_LT(mean, 0.01);
  EXPECT_LT(p95, 0.03);
}

// The cat as sculpted crowds small faces into its head and paws (area-weighted mean edge 1.9x the mean edge); its
// remeshing is uniform. Heat-method distances from the tail's tip on the two, sampled at the same surface points,
// agree when the diffusion time comes from the area-weighted spacing; from the mean edge they were 4% apart at the
// far end (the cat's were short), which moved every section of a limb taken at a distance from its tip.
TEST(IsotropicRemesh, HeatDistancesOfRemeshedCatAgree) {
  HSKEL_REQUIRE_SHARED(path, "sumner-deftransfer/cat-poses/cat-reference.obj");
  const Mesh a = read_mesh(path);
  IsotropicRemeshOptions o;
  o.target_edge_length = 1.08 * std::sqrt(4.0 * a.area() / (std::sqrt(3.0) * a.num_faces()));  // as many faces
  const Mesh b = isotropic_remesh(a, o);
  const Eigen::Vector3d centre = a.V().colwise().mean().transpose();
  Eigen::Index tip_a = 0;
  (a.V().rowwise() - centre.transpose()).rowwise().squaredNorm().maxCoeff(&tip_a);  // the farthest point
  const int tip_b = ClosestPointQuery(b).nearest_vertex(a.V().row(tip_a).transpose());
  const ClosestPointQuery qb(b);
  // Mean |relative difference| beyond a fifth of the range, and the signed one over its last fifth.
  auto compare = [&](bool t_from_mean_edge) {
    auto distance = [&](const Mesh& m, int source) {
      const IntrinsicTriangulation T = intrinsic_delaunay(m);
      HeatGeodesicOptions h;
      if (t_from_mean_edge) h.t_factor = m.mean_edge_length() / area_weighted_edge_length(T);
      return HeatGeodesicSolver(m, T, cotan_laplacian(T, m.num_vertices()), vertex_areas(m), h).distance({source});
    };
    const Eigen::VectorXd da = distance(a, static_cast<int>(tip_a)), db = distance(b, tip_b);
    const double range = da.maxCoeff();
    double mean = 0.0, far = 0.0;
    int n = 0, n_far = 0;
    for (int v = 0; v < a.num_vertices(); ++v) {
      if (da[v] < 0.2 * range) continue;
      const double x = qb.interpolate(db, qb.closest(a.V().row(v).transpose()));
      const double rel = (da[v] - x) / x;
      mean += std::abs(rel), ++n;
      if (da[v] > 0.8 * range) far += rel, ++n_far;
    }
    return std::make_pair(mean / n, far / n_far);
  };
  const auto [mean_edge_mean, mean_edge_far] = compare(true);
  const auto [mean, far] = compare(false);
  std::printf("cat %d -> %d faces: heat distances, mean |relative difference| %.4f (t from the mean edge: %.4f), at "
              "the far end %+.4f (%+.4f)\n", a.num_faces(), b.num_faces(), mean, mean_edge_mean, far, mean_edge_far);
  EXPECT_LT(mean, 0.015);
  EXPECT_LT(std::abs(far), 0.015);
  EXPECT_GT(mean_edge_mean, 2.0 * mean);  // what the mean edge gave, for the record
}

}  // namespace
}  // namespace hskel
