// The shape signature end to end: a mesh and its remeshed, rescaled, rotated, relabelled copy have signatures
// closer than those of two different shapes (synthetic characters, generated objects, and shared-data
// characters when
// ../shared/data is present); a sphere's conformal-factor histogram is one bin; loose components are left
// out.
#include "hskel/signature/shape_signature.h"

#include <gtest/gtest.h>

#include "hskel/core/error.h"
#include "hskel/io/read_mesh.h"
#include "hskel/signature/signature_distances.h"
#include "hskel/synth/synthetic_figure.h"
#include "signature/signature_shapes.h"
#include "test_support.h"

namespace hskel {
namespace {

const std::vector<Descriptor> kSingle{Descriptor::nl, Descriptor::igc, Descriptor::cf, Descriptor::nl_cf,
                                      Descriptor::igc_cf};

double distance(const ShapeSignature& a, const ShapeSignature& b, Descriptor d) {
  return histogram_distance(descriptor_histogram(a, d), descriptor_histogram(b, d), HistogramDistance::l1);
}

// The synthetic figure's rest pose with four limbs (two legs, two arms) or three (two legs and a tail),
// meshed on a grid of the given cell (another cell: another triangulation of the same surface).
Mesh figure(int limbs, double cell) {
  SyntheticFigureOptions o;
  o.num_limbs = limbs;
  o.num_poses = 1;
  o.cell_size = cell;
  return synthetic_figure(o).poses[0].mesh;
}

TEST(ShapeSignature, RemeshedRescaledRotatedCopyIsCloserThanAnotherCharacter) {
  const Mesh a = figure(4, 0.03);
  const Mesh copy = test::moved_and_relabelled(figure(4, 0.037), 65.0, {1, 0.2, -0.5}, 3.5);
  ASSERT_NE(copy.num_vertices(), a.num_vertices());
  const Mesh other = figure(3, 0.03);
  const ShapeSignature sa = shape_signature(a), sc = shape_signature(copy), so = shape_signature(other);
  for (Descriptor d : kSingle) {
    SCOPED_TRACE(to_string(d));
    EXPECT_LT(distance(sa, sc, d), 0.5 * distance(sa, so, d));
  }
}

TEST(ShapeSignature, EachGeneratedShapeIsNearestToItsOwnRemeshedCopy) {
  std::vector<ShapeSignature> first, second;
  for (const auto& name : test::shape_names()) {
    first.push_back(shape_signature(test::implicit_shape(name, 0.03)));
    const Mesh other = test::implicit_shape(name, 0.036, {0.4, 0.7, 0.2});
    second.push_back(shape_signature(test::moved_and_relabelled(other, 200.0, {0, 1, 1}, 0.2)));
  }
  const size_t n = first.size();
  for (Descriptor d : kSingle)
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j) {
        if (i == j) continue;
        EXPECT_LT(distance(first[i], second[i], d), distance(first[i], second[j], d))
            << to_string(d) << ": " << test::shape_names()[i] << " vs " << test::shape_names()[j];
      }
}

TEST(ShapeSignature, ASpheresConformalFactorIsOneBin) {
  const ShapeSignature s = shape_signature(test::icosphere(4, 3.0));
  ASSERT_EQ(s.cf.size(), 65);
  EXPECT_NEAR(s.cf.sum(), 1.0, 1e-12);
  EXPECT_GT(s.cf[32], 0.999);  // the middle bin, centred on phi = 0
  EXPECT_LT(s.cf_max - s.cf_min, 0.02);
}

TEST(ShapeSignature, PosesOfASharedCharacterAreCloserThanAnotherCharacter) {
  HSKEL_REQUIRE_SHARED(horse_a, "sumner-deftransfer/horse-poses/horse-poses.obj");
  HSKEL_REQUIRE_SHARED(horse_b, "sumner-deftransfer/horse-gallop/0013.obj");
  HSKEL_REQUIRE_SHARED(cat, "sumner-deftransfer/cat-poses/cat-reference.obj");
  const ShapeSignature a = shape_signature(read_mesh(horse_a)), b = shape_signature(read_mesh(horse_b)),
                       c = shape_signature(read_mesh(cat));
  for (Descriptor d : {Descriptor::nl, Descriptor::cf, Descriptor::nl_cf}) {
    SCOPED_TRACE(to_string(d));
    EXPECT_LT(distance(a, b, d), distance(a, c, d));
  }
}

TEST(ShapeSignature, LooseComponentsAreLeftOutAndCounted) {
  const Mesh big = test::implicit_shape("vase", 0.04), small = test::icosphere(2, 0.05);
  Eigen::MatrixX3d V(big.num_vertices() + small.num_vertices(), 3);
  V << big.V(), small.V().rowwise() + Eigen::RowVector3d(2, 0, 0);
  Eigen::MatrixX3i F(big.num_faces() + small.num_faces(), 3);
  F << big.F(), small.F().array() + big.num_vertices();
  const Mesh both(V, F);
  const ShapeSignature s = shape_signature(both), alone = shape_signature(big);
  EXPECT_EQ(s.dropped_components, 1);
  EXPECT_EQ(alone.dropped_components, 0);
  EXPECT_NEAR(s.area, big.area(), 1e-9 * big.area());
  for (Descriptor d : kSingle) EXPECT_NEAR(distance(s, alone, d), 0.0, 1e-9) << to_string(d);
  // The constraints are reported as vertices of the mesh as given: the vase's vertices come first.
  EXPECT_LT(s.source, big.num_vertices());
}

TEST(ShapeSignature, InvalidOptionsThrow) {
  const Mesh m = test::icosphere(2);
  ShapeSignatureOptions o;
  o.cf_range = 0.0;
  EXPECT_THROW(shape_signature(m, o), InvalidInput);
  o = {};
  o.isocurves.levels = 0;
  EXPECT_THROW(shape_signature(m, o), InvalidInput);
}

}  // namespace
}  // namespace hskel
