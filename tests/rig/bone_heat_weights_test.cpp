// Bone-heat weights: their invariants (non-negative, at most four, summing to one, every vertex on a bone) on a figure
// with many extra shells and over scales 1e-4 to 1e4, the heat's shape along a tube, and visibility.
#include "hskel/rig/bone_heat_weights.h"

#include <gtest/gtest.h>

#include "hskel/core/error.h"
#include "hskel/mesh/icosphere.h"
#include "hskel/mesh/ray_caster.h"
#include "rig_fixtures.h"

namespace hskel {
namespace {

void expect_valid(const SkinWeights& w, int vertices, int bones, const std::string& label) {
  ASSERT_EQ(w.num_vertices(), vertices) << label;
  for (int v = 0; v < vertices; ++v) {
    double sum = 0.0;
    int nonzero = 0;
    for (int c = 0; c < SkinWeights::kMaxInfluences; ++c) {
      const int b = w.influence(v, c);
      EXPECT_GE(w.weight(v, c), 0.0) << label << " vertex " << v;
      if (b < 0) {
        EXPECT_EQ(w.weight(v, c), 0.0) << label;
        continue;
      }
      EXPECT_LT(b, bones) << label;
      for (int d = 0; d < c; ++d) EXPECT_NE(w.influence(v, d), b) << label << ": a bone twice at vertex " << v;
      sum += w.weight(v, c), nonzero += w.weight(v, c) > 0.0;
    }
    EXPECT_NEAR(sum, 1.0, 1e-6) << label << " vertex " << v;
    EXPECT_GE(nonzero, 1) << label << ": vertex " << v << " has no bone";
  }
}

Eigen::MatrixXd dense(const SkinWeights& w, int bones) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(w.num_vertices(), bones);
  for (int v = 0; v < w.num_vertices(); ++v)
    for (int c = 0; c < SkinWeights::kMaxInfluences; ++c)
      if (w.influence(v, c) >= 0) d(v, w.influence(v, c)) += w.weight(v, c);
  return d;
}

// Two bones along a tube: x in [0, 1] and [1, 2].
std::vector<BoneSegments> tube_bones(double s = 1.0) {
  return {{{Eigen::Vector3d(0, 0, 0) * s, Eigen::Vector3d(1, 0, 0) * s}},
          {{Eigen::Vector3d(1, 0, 0) * s, Eigen::Vector3d(2, 0, 0) * s}}};
}

TEST(BoneHeatWeights, FollowTheBonesAlongATube) {
  const Mesh tube = test::closed_tube(0.2, 2.0, 24, 40);
  const SkinWeights w = bone_heat_weights(tube, tube_bones());
  expect_valid(w, tube.num_vertices(), 2, "tube");
  auto weight_of = [&](int v, int b) {
    for (int c = 0; c < SkinWeights::kMaxInfluences; ++c)
      if (w.influence(v, c) == b) return w.weight(v, c);
    return 0.0;
  };
  for (int v = 0; v < tube.num_vertices(); ++v) {
    const double x = tube.V()(v, 0);
    if (x < 0.6) {
      EXPECT_GT(weight_of(v, 0), 0.9) << "x " << x;
    } else if (x > 1.4) {
      EXPECT_GT(weight_of(v, 1), 0.9) << "x " << x;
    } else if (std::abs(x - 1.0) < 0.03) {
      EXPECT_NEAR(weight_of(v, 0), 0.5, 0.15) << "x " << x;
    }
  }
}

TEST(BoneHeatWeights, EveryVertexOfFiftyExtraShellsHasABone) {
  const Mesh m = test::with_shells(test::closed_tube(0.2, 2.0, 16, 24), 50, 0.02);
  ASSERT_GE(m.num_components(), 51);
  expect_valid(bone_heat_weights(m, tube_bones()), m.num_vertices(), 2, "50 shells");
}

TEST(BoneHeatWeights, DoNotDependOnTheScale) {
  const Mesh tube = test::closed_tube(0.2, 2.0, 16, 24);
  const SkinWeights w1 = bone_heat_weights(tube, tube_bones());
  for (const double s : {1e-4, 1e-2, 1e2, 1e4}) {
    const Mesh m = test::scaled(tube, s);
    const SkinWeights w = bone_heat_weights(m, tube_bones(s));
    expect_valid(w, m.num_vertices(), 2, "scale " + std::to_string(s));
    EXPECT_LT((dense(w, 2) - dense(w1, 2)).cwiseAbs().maxCoeff(), 1e-6) << "scale " << s;
  }
}

TEST(BoneHeatWeights, BadInputThrows) {
  const Mesh tube = test::closed_tube(0.2, 2.0, 8, 8);
  EXPECT_THROW(bone_heat_weights(tube, {}), InvalidInput);
  EXPECT_THROW(bone_heat_weights(tube, {{}}), InvalidInput);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(bone_heat_weights(tube, {{{Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d(1, 0, 0)}}}), InvalidInput);
}

TEST(RayCaster, SegmentsThroughTheSurfaceAreBlocked) {
  const RayCaster rays(icosphere(3, 1.0));
  EXPECT_TRUE(rays.segment_free(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.5, 0.2, 0), 1e-6));
  EXPECT_FALSE(rays.segment_free(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 0, 0), 1e-6));
  EXPECT_FALSE(rays.segment_free(Eigen::Vector3d(-2, 0.1, 0), Eigen::Vector3d(2, 0.1, 0), 1e-6));
  EXPECT_TRUE(rays.segment_free(Eigen::Vector3d(-2, 2, 0), Eigen::Vector3d(2, 2, 0), 1e-6));
  // From a surface vertex inwards, the margin skips the vertex's own faces.
  const Mesh s = icosphere(3, 1.0);
  EXPECT_TRUE(rays.segment_free(s.V().row(0).transpose(), Eigen::Vector3d::Zero(), 1e-5));
}

}  // namespace
}  // namespace hskel
