// CGAL isotropic remeshing (optional GPL target) and the triangulation invariance it lets us test: the
// harmonic field of a pose and of its remeshed copy, sampled at the same surface points, agree.
#include "hskel/remesh/isotropic_remesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "hskel/core/error.h"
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

}  // namespace
}  // namespace hskel
