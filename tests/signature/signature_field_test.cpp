// The automatic constraints of the signature's harmonic field: every method works on shapes without a natural
// source point (a cup, a vase, a chair, a torus) and picks the same surface points whatever the orientation,
// scale and numbering of the mesh; f is normalised to [0, 1].
#include "hskel/signature/signature_field.h"

#include <gtest/gtest.h>

#include "hskel/core/error.h"
#include "signature/signature_shapes.h"
#include "test_support.h"

namespace hskel {
namespace {

const std::vector<FieldConstraints> kMethods{FieldConstraints::diameter, FieldConstraints::centre,
                                             FieldConstraints::pipeline};

// The shapes: the generated ones and an asymmetric pose of the synthetic figure.
std::vector<std::pair<std::string, Mesh>> shapes() {
  std::vector<std::pair<std::string, Mesh>> out;
  for (const auto& name : test::shape_names()) out.emplace_back(name, test::implicit_shape(name, 0.035));
  out.emplace_back("figure pose 1", test::cached_synthetic_figure(2, 0.035).poses[1].mesh);
  return out;
}

TEST(SignatureField, NormalisedFieldOnShapesWithoutANaturalSource) {
  for (const auto& [name, m] : shapes())
    for (FieldConstraints c : kMethods) {
      SCOPED_TRACE(name + ", " + to_string(c));
      const PoseGeometry g = pose_geometry(m);
      SignatureFieldOptions o;
      o.constraints = c;
      const SignatureField f = signature_field(g, o);
      ASSERT_EQ(f.f.size(), m.num_vertices());
      EXPECT_EQ(f.f[f.source], 0.0);
      EXPECT_GE(f.f.minCoeff(), -1e-9);
      EXPECT_NEAR(f.f.maxCoeff(), 1.0, 1e-9);
      ASSERT_FALSE(f.extremities.empty());
      EXPECT_FALSE(f.reason.empty());
    }
}

TEST(SignatureField, ConstraintsInvariantToRotationScaleAndRelabelling) {
  for (const auto& [name, m] : shapes()) {
    std::vector<int> perm;
    const Mesh moved = test::moved_and_relabelled(m, 123.0, {0.3, -1.0, 0.4}, 41.0, &perm);
    const PoseGeometry g = pose_geometry(m), h = pose_geometry(moved);
    for (FieldConstraints c : kMethods) {
      // The pipeline's Poisson maxima on a surface of revolution form a ring (the cup's rim, the vase's
      // shoulder) whose members are tied up to the grid's asymmetry: which one it keeps is not a property of
      // the surface (signature_field.h).
      if (c == FieldConstraints::pipeline && (name == "cup" || name == "vase")) continue;
      SCOPED_TRACE(name + ", " + to_string(c));
      SignatureFieldOptions o;
      o.constraints = c;
      const SignatureField a = signature_field(g, o), b = signature_field(h, o);
      // The same material points: the moved mesh's constraint vertices are the images of the original's, up
      // to a neighbouring vertex where two are tied to round-off (geodesic distance under 1% of sqrt(area)).
      const double tolerance = 0.01 * std::sqrt(g.area);
      std::vector<int> back(m.num_vertices());
      for (int v = 0; v < m.num_vertices(); ++v) back[perm[v]] = v;
      EXPECT_LT(g.geodesic->distance({a.source})[back[b.source]], tolerance);
      ASSERT_EQ(a.extremities.size(), b.extremities.size());
      for (size_t k = 0; k < a.extremities.size(); ++k) {
        EXPECT_LT(g.geodesic->distance({a.extremities[k].vertex})[back[b.extremities[k].vertex]], tolerance)
            << k;
        EXPECT_NEAR(a.extremities[k].value, b.extremities[k].value, 1e-6) << k;
      }
      double largest = 0.0;
      for (int v = 0; v < m.num_vertices(); ++v) largest = std::max(largest, std::abs(a.f[v] - b.f[perm[v]]));
      EXPECT_LT(largest, 1e-6);
    }
  }
}

TEST(SignatureField, TheDiameterJoinsTheTwoFarthestPoints) {
  const Mesh m = test::implicit_shape("vase", 0.035);
  const PoseGeometry g = pose_geometry(m);
  const SignatureField f = signature_field(g);  // the default: the diameter
  ASSERT_EQ(f.extremities.size(), 1u);
  const double length = g.geodesic->distance({f.source})[f.extremities[0].vertex];
  const Eigen::VectorXd from_source = g.geodesic->distance({f.source});
  // Farthest-point sweeps approximate the diameter: the pair is within a few percent of the farthest
  // distance.
  EXPECT_GE(length, 0.97 * from_source.maxCoeff());
  // The vase is a solid of revolution: its farthest points are the centres of its base and of its top.
  const double lo = m.V().col(2).minCoeff(), hi = m.V().col(2).maxCoeff();
  const double za = m.V()(f.source, 2), zb = m.V()(f.extremities[0].vertex, 2);
  EXPECT_NEAR(std::min(za, zb), lo, 0.02);
  EXPECT_NEAR(std::max(za, zb), hi, 0.02);
}

TEST(SignatureField, NamesAndInvalidOptions) {
  for (FieldConstraints c : kMethods) EXPECT_EQ(field_constraints_from_string(to_string(c)), c);
  EXPECT_THROW(field_constraints_from_string("fiedler"), InvalidInput);
  const Mesh m = test::icosphere(2);
  const PoseGeometry g = pose_geometry(m);
  SignatureFieldOptions o;
  o.centre_samples = 0;
  EXPECT_THROW(signature_field(g, o), InvalidInput);
  const PoseGeometry empty;
  EXPECT_THROW(signature_field(empty), InvalidInput);
}

}  // namespace
}  // namespace hskel
