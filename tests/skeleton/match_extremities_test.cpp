// The mirror test of the extremity matching against known sides: the synthetic figure's tips are known per limb
// in every pose, and each pose is meshed on its own grid.
#include "skeleton/match_extremities.h"

#include <gtest/gtest.h>

#include <set>

#include "hskel/core/assignment.h"
#include "hskel/core/error.h"
#include "hskel/skeleton/pose_geometry.h"
#include "test_support.h"

namespace hskel {
namespace {

int nearest_vertex(const Mesh& m, const Eigen::RowVector3d& x) {
  Eigen::Index v = 0;
  (m.V().rowwise() - x).rowwise().squaredNorm().minCoeff(&v);
  return static_cast<int>(v);
}

// The limb tips of pose k as extremities: legs (tips 1, 2) in symmetry group 0, arms (3, 4) in group 1; with
// `mixed`, the right leg's tip is replaced by the surface point nearest the pelvis joint (a group of two that
// are not mirror twins).
std::vector<Extremity> tips_as_extremities(const SyntheticPose& p, const Eigen::VectorXd& from_source, bool mixed) {
  std::vector<Extremity> out;
  for (int t = 1; t <= 4; ++t) {
    Extremity e;
    e.vertex = mixed && t == 2 ? nearest_vertex(p.mesh, p.joints.row(0)) : nearest_vertex(p.mesh, p.tips.row(t));
    e.geodesic = from_source[e.vertex];
    e.symmetry_group = t <= 2 ? 0 : 1;
    out.push_back(e);
  }
  return out;
}

TEST(MatchExtremities, MirrorOrientationKeepsItsSignInEveryPose) {
  // Measured on 6 figures x 4 poses x 2 pairs: at the radius each pair's reference chooses, 0 wrong; at a fixed
  // 0.5 of the pair's distance to the source (this stage's first version), 17 of 48 wrong, 2 of 8 on this figure.
  for (unsigned seed : {1u, 3u}) {
    const SyntheticFigure& fig = test::cached_synthetic_figure(5, 0.03, seed);
    const PoseGeometry g0 = pose_geometry(fig.poses[0].mesh);
    const Eigen::VectorXd s0 = g0.geodesic->distance({fig.poses[0].source_vertex});
    const ReferenceExtremities ref =
        reference_extremities(g0, fig.poses[0].source_vertex, tips_as_extremities(fig.poses[0], s0, false));
    ASSERT_EQ(ref.mirror_pairs.size(), 2u);
    for (size_t k = 1; k < fig.poses.size(); ++k) {
      const SyntheticPose& p = fig.poses[k];
      const PoseGeometry g = pose_geometry(p.mesh);
      const Eigen::VectorXd s = g.geodesic->distance({p.source_vertex});
      const std::vector<Extremity> e = tips_as_extremities(p, s, false);
      for (const MirrorPair& mp : ref.mirror_pairs) {
        EXPECT_GT(mp.orientation.confidence, 0.3);
        const double radius = mp.scale * std::min(e[mp.a].geodesic, e[mp.b].geodesic);
        const MirrorOrientation o = mirror_orientation(g, s, g.geodesic->distance({e[mp.a].vertex}),
                                                       g.geodesic->distance({e[mp.b].vertex}), {radius})[0];
        EXPECT_GT(o.value * mp.orientation.value, 0.0) << "seed " << seed << ", pose " << k << ", pair " << mp.a
                                                       << "-" << mp.b << ": left and right swapped";
        // Swapping the twins flips the sign: the test tells the two assignments apart.
        const MirrorOrientation flipped = mirror_orientation(g, s, g.geodesic->distance({e[mp.b].vertex}),
                                                             g.geodesic->distance({e[mp.a].vertex}), {radius})[0];
        EXPECT_NEAR(flipped.value, -o.value, 1e-12 + 1e-9 * std::abs(o.value));
      }
    }
  }
}

TEST(MatchExtremities, OnlyMirrorTwinsArePairs) {
  // A leg's tip and a point on the pelvis in one symmetry group are not twins: their distance descriptors
  // differ, and the orientation test must not swap them. The arms stay a pair.
  const SyntheticFigure& fig = test::cached_synthetic_figure(5, 0.03, 3);
  const PoseGeometry g0 = pose_geometry(fig.poses[0].mesh);
  const Eigen::VectorXd s0 = g0.geodesic->distance({fig.poses[0].source_vertex});
  const ReferenceExtremities mixed =
      reference_extremities(g0, fig.poses[0].source_vertex, tips_as_extremities(fig.poses[0], s0, true));
  ASSERT_EQ(mixed.mirror_pairs.size(), 1u);
  EXPECT_EQ(mixed.mirror_pairs[0].a, 2);
  EXPECT_EQ(mixed.mirror_pairs[0].b, 3);
  EXPECT_EQ(reference_extremities(g0, fig.poses[0].source_vertex, tips_as_extremities(fig.poses[0], s0, false))
                .mirror_pairs.size(),
            2u);
}

TEST(MatchExtremities, TwinsArePairedInsideALargerSymmetryGroup) {
  // A group of more than two (a horse's tail shares its hind hooves' distance to the nose) still holds twins:
  // with the legs and the arms in one group, the legs pair up and the arms pair up, by their descriptors. Each
  // pair is also read from the other two tips (on this figure only faintly: seen from a hand, both feet lie down
  // the same arm, so their distance gradients there are parallel; measured confidence 0.04-0.08).
  const SyntheticFigure& fig = test::cached_synthetic_figure(5, 0.03, 3);
  const PoseGeometry g0 = pose_geometry(fig.poses[0].mesh);
  const Eigen::VectorXd s0 = g0.geodesic->distance({fig.poses[0].source_vertex});
  std::vector<Extremity> e = tips_as_extremities(fig.poses[0], s0, false);
  for (Extremity& x : e) x.symmetry_group = 0;
  const ReferenceExtremities ref = reference_extremities(g0, fig.poses[0].source_vertex, e);
  ASSERT_EQ(ref.mirror_pairs.size(), 2u);
  std::set<std::pair<int, int>> pairs;
  for (const MirrorPair& mp : ref.mirror_pairs) {
    pairs.insert({mp.a, mp.b});
    ASSERT_EQ(mp.cues.size(), 2u);
    for (const MirrorCue& cue : mp.cues) {
      EXPECT_NE(cue.landmark, mp.a);
      EXPECT_NE(cue.landmark, mp.b);
      EXPECT_GE(cue.orientation.confidence, 0.0);
      EXPECT_LE(cue.orientation.confidence, 1.0);
    }
  }
  EXPECT_EQ(pairs, (std::set<std::pair<int, int>>{{0, 1}, {2, 3}}));
}

TEST(MatchExtremities, RadiiGiveOneOrientationEach) {
  const SyntheticFigure& fig = test::cached_synthetic_figure(5, 0.03, 3);
  const PoseGeometry g = pose_geometry(fig.poses[0].mesh);
  const Eigen::VectorXd s = g.geodesic->distance({fig.poses[0].source_vertex});
  const std::vector<Extremity> e = tips_as_extremities(fig.poses[0], s, false);
  const Eigen::VectorXd da = g.geodesic->distance({e[0].vertex}), db = g.geodesic->distance({e[1].vertex});
  const std::vector<MirrorOrientation> o = mirror_orientation(g, s, da, db, {0.0, 0.1, 0.3, 10.0});
  ASSERT_EQ(o.size(), 4u);
  EXPECT_EQ(o[0].value, 0.0);  // an empty ball
  EXPECT_EQ(o[0].confidence, 0.0);
  for (const auto& x : o) EXPECT_LE(x.confidence, 1.0);
  // The whole closed surface: the integral of d(d_a) ^ d(d_b) vanishes (Stokes), up to discretisation.
  EXPECT_LT(o[3].confidence, 0.1);
}

TEST(MatchExtremities, TwoExtremitiesOnOneLimbAreSeparated) {
  // Two reference hands 1.0 apart; candidates 0 and 1 are two maxima of one hand (0.1 apart), candidate 2 is the
  // other hand. Each hand alone prefers a candidate on the first hand, so the assignment takes both.
  Eigen::MatrixXd cost(2, 3);
  cost << 0.10, 0.15, 0.30,  //
      0.20, 0.12, 0.25;
  Eigen::MatrixXd ref(2, 2), cand(3, 3);
  ref << 0.0, 1.0, 1.0, 0.0;
  cand << 0.0, 0.1, 0.95,  //
      0.1, 0.0, 0.9,       //
      0.95, 0.9, 0.0;
  std::vector<int> a = min_cost_assignment(cost);
  ASSERT_EQ(a, (std::vector<int>{0, 1}));
  EXPECT_EQ(separate_collapsed_matches(cost, ref, cand, 0.5, "pose 3", a), 1);
  // The costlier of the pair (hand 1, 0.12 against 0.10) moves to the other hand.
  EXPECT_EQ(a, (std::vector<int>{0, 2}));
  // Already apart: unchanged.
  EXPECT_EQ(separate_collapsed_matches(cost, ref, cand, 0.5, "pose 3", a), 0);
  EXPECT_EQ(a, (std::vector<int>{0, 2}));
  // No candidate left within max_mismatch (the other hand costs 0.25 and 0.30): a clear error naming the pose.
  a = {0, 1};
  try {
    separate_collapsed_matches(cost, ref, cand, 0.2, "pose 3", a);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("pose 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("one limb"), std::string::npos) << e.what();
  }
  // Mismatched sizes are refused.
  EXPECT_THROW(separate_collapsed_matches(cost, ref, Eigen::MatrixXd::Zero(2, 2), 0.5, "pose 3", a), InvalidInput);
}

}  // namespace
}  // namespace hskel
