// NL and IGC (paper §4.4, eqs. 7-8) on analytic shapes: an open cylinder's NL is constant along its height
// (its height function and the harmonic function between its rims are the same field), its IGC vanishes, and
// both are invariant to scale and rigid motion; the length scales; failure paths.
#include "hskel/signature/isocurve_histograms.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "hskel/core/error.h"
#include "hskel/harmonic/harmonic_field.h"
#include "hskel/signature/signature_field.h"
#include "hskel/solver/cholesky_solver.h"
#include "hskel/synth/marching_tetrahedra.h"
#include "signature/signature_shapes.h"
#include "test_support.h"

namespace hskel {
namespace {

constexpr double kRadius = 0.3, kHeight = 2.0;

Mesh cylinder() { return test::open_cylinder(kRadius, kHeight, 96, 160); }

TEST(IsocurveHistograms, NlOfACylinderIsConstantAlongItsHeight) {
  const Mesh m = cylinder();
  const MeshOperators ops = mesh_operators(m);
  // The height, and the harmonic function with 0 on the bottom rim and 1 on the top one: the same field.
  std::vector<int> fixed;
  std::vector<double> values;
  for (int v = 0; v < m.num_vertices(); ++v)
    if (m.boundary_vertex()[v]) fixed.push_back(v), values.push_back(m.V()(v, 2) > 0.5 * kHeight ? 1.0 : 0.0);
  const Eigen::VectorXd harmonic =
      CholeskySolver(ops.L, fixed)
          .solve(Eigen::VectorXd(),
                 Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(values.data(), values.size())));
  const double polygon = 96 * 2.0 * kRadius * std::sin(M_PI / 96);  // the perimeter of the 96-gon
  for (const Eigen::VectorXd& field : {Eigen::VectorXd(m.V().col(2)), harmonic}) {
    const IsocurveHistograms h = isocurve_histograms(m, field, ops.gaussian_curvature);
    ASSERT_EQ(h.nl.size(), 64);
    EXPECT_NEAR(h.length_scale, std::sqrt(m.area()), 1e-12);
    for (int i = 0; i < h.nl.size(); ++i) {
      EXPECT_EQ(h.curves[i], 1) << i;
      // A level crosses the zigzag rings, so its polyline is a little longer than the 96-gon.
      EXPECT_NEAR(h.nl[i] * h.length_scale / polygon, 1.0, 0.01) << i;
      EXPECT_NEAR(h.nl[i], h.nl[0], 1e-3 * h.nl[0]) << i;
      EXPECT_NEAR(h.igc[i], 0.0, 1e-6) << i;  // K = 0 inside a cylinder (the rims are not crossed)
    }
    EXPECT_NEAR(h.isovalues[0], 0.5 / 64, 1e-15);
  }
}

TEST(IsocurveHistograms, NlOfACappedCylinderIsConstantAlongItsBodyUnderTheAutomaticField) {
  // A capsule of radius 0.15 and body length 1.2: the automatic field (the diameter's ends, the two cap tips)
  // runs along the body, where its levels are circles of one length.
  const ImplicitFunction capsule = [](const Eigen::Vector3d& p) {
    const double z = std::clamp(p.z(), 0.0, 1.2);
    return (p - Eigen::Vector3d(0, 0, z)).norm() - 0.15;
  };
  const IsoSurface s =
      marching_tetrahedra(capsule, iso_grid_around({-0.2, -0.2, -0.2}, {0.2, 0.2, 1.4}, 0.02));
  const Mesh m(s.V, s.F);
  const PoseGeometry g = pose_geometry(m);
  const SignatureField f = signature_field(g);
  const IsocurveHistograms h = isocurve_histograms(m, f.f, g.ops.gaussian_curvature);
  const double circle = 2.0 * M_PI * 0.15 / std::sqrt(m.area());
  // f is linear along the body and bends around the caps: the middle half of its levels are on the body.
  for (int i = 16; i < 48; ++i) {
    EXPECT_EQ(h.curves[i], 1) << i;
    EXPECT_NEAR(h.nl[i] / circle, 1.0, 0.02) << i;
  }
}

TEST(IsocurveHistograms, InvariantToScaleAndRigidMotion) {
  const Mesh m = test::implicit_shape("vase", 0.035);
  const PoseGeometry g = pose_geometry(m);
  const SignatureField f = signature_field(g);
  const IsocurveHistograms h = isocurve_histograms(m, f.f, g.ops.gaussian_curvature);
  std::vector<int> perm;
  const Mesh moved = test::moved_and_relabelled(m, 70.0, {0, 1, 1}, 0.01, &perm);
  Eigen::VectorXd f2(m.num_vertices());
  for (int v = 0; v < m.num_vertices(); ++v) f2[perm[v]] = f.f[v];
  const IsocurveHistograms h2 = isocurve_histograms(moved, f2, mesh_operators(moved).gaussian_curvature);
  for (int i = 0; i < h.nl.size(); ++i) {
    EXPECT_NEAR(h2.nl[i], h.nl[i], 1e-9 * (1.0 + h.nl[i])) << i;
    EXPECT_NEAR(h2.igc[i], h.igc[i], 1e-6 * (1.0 + std::abs(h.igc[i]))) << i;
  }
}

TEST(IsocurveHistograms, LengthScalesAndNormalisation) {
  const Mesh m = cylinder();
  const Eigen::VectorXd K = Eigen::VectorXd::Zero(m.num_vertices());
  IsocurveHistogramOptions o;
  o.levels = 10;
  const IsocurveHistograms a = isocurve_histograms(m, m.V().col(2), K, o);
  o.length_scale = LengthScale::bbox_diagonal;
  // Any affine rescaling of the field gives the same normalised levels.
  const IsocurveHistograms b =
      isocurve_histograms(m, Eigen::VectorXd(-3.0 * m.V().col(2).array() + 7.0), K, o);
  EXPECT_NEAR(b.length_scale, m.bbox_diagonal(), 1e-12);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(b.nl[9 - i] * b.length_scale, a.nl[i] * a.length_scale, 1e-9) << i;
  EXPECT_EQ(length_scale_from_string(to_string(LengthScale::bbox_diagonal)), LengthScale::bbox_diagonal);
  EXPECT_THROW(length_scale_from_string("diagonal"), InvalidInput);
}

TEST(IsocurveHistograms, FailurePaths) {
  const Mesh m = cylinder();
  const Eigen::VectorXd K = Eigen::VectorXd::Zero(m.num_vertices());
  EXPECT_THROW(isocurve_histograms(m, Eigen::VectorXd::Constant(m.num_vertices(), 2.0), K), InvalidInput);
  EXPECT_THROW(isocurve_histograms(m, Eigen::VectorXd::Zero(3), K), InvalidInput);
  IsocurveHistogramOptions o;
  o.levels = 1;
  EXPECT_THROW(isocurve_histograms(m, m.V().col(2), K, o), InvalidInput);
}

}  // namespace
}  // namespace hskel
