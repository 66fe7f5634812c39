// The source's side of the body (correct_source_side.h) on the synthetic figure: the front and the back of its
// torso are twin places on its symmetry plane, and the limb tips' mirror pairs tell them apart.
#include "skeleton/correct_source_side.h"

#include <gtest/gtest.h>

#include "hskel/core/error.h"
#include "test_support.h"

namespace hskel {
namespace {

// The torso's surface points on the figure's symmetry plane halfway up the spine: in front (largest z) and behind.
std::pair<int, int> front_and_back(const SyntheticPose& p) {
  const Eigen::RowVector3d mid = 0.5 * (p.joints.row(0) + p.joints.row(1));
  int front = -1, back = -1;
  for (int v = 0; v < p.mesh.num_vertices(); ++v) {
    const Eigen::RowVector3d x = p.mesh.V().row(v);
    if (std::abs(x.x() - mid.x()) > 0.04 || std::abs(x.y() - mid.y()) > 0.04) continue;
    if (front < 0 || x.z() > p.mesh.V()(front, 2)) front = v;
    if (back < 0 || x.z() < p.mesh.V()(back, 2)) back = v;
  }
  return {front, back};
}

int nearest_vertex(const Mesh& m, const Eigen::RowVector3d& x) {
  Eigen::Index v = 0;
  (m.V().rowwise() - x).rowwise().squaredNorm().minCoeff(&v);
  return static_cast<int>(v);
}

// The limb tips (legs, then arms) as matched extremities of pose p, with their sides known.
ExtremityMatch known_match(const SyntheticPose& p, const PoseGeometry& g) {
  ExtremityMatch m;
  for (int t = 1; t <= 4; ++t) {
    m.vertices.push_back(nearest_vertex(p.mesh, p.tips.row(t)));
    m.distance.push_back(g.geodesic->distance({m.vertices.back()}));
  }
  return m;
}

TEST(CorrectSourceSide, SourceOnTheBackMovesToTheFront) {
  const SyntheticFigure& fig = test::cached_synthetic_figure(5, 0.03, 1);
  const PoseGeometry g0 = pose_geometry(fig.poses[0].mesh);
  const int front0 = front_and_back(fig.poses[0]).first;
  const Eigen::VectorXd s0 = g0.geodesic->distance({front0});
  const ExtremityMatch m0 = known_match(fig.poses[0], g0);
  std::vector<Extremity> ext;
  for (int t = 0; t < 4; ++t) {
    Extremity e;
    e.vertex = m0.vertices[t];
    e.geodesic = s0[e.vertex];
    e.symmetry_group = t / 2;
    ext.push_back(e);
  }
  const ReferenceExtremities ref = reference_extremities(g0, front0, ext);
  ASSERT_EQ(ref.mirror_pairs.size(), 2u);
  for (size_t k = 1; k < fig.poses.size(); ++k) {
    const SyntheticPose& p = fig.poses[k];
    const PoseGeometry g = pose_geometry(p.mesh);
    const ExtremityMatch m = known_match(p, g);
    const auto [front, back] = front_and_back(p);
    // From the front: the reference's side, kept.
    const SourceSide kept = correct_source_side(ref, g, front, m);
    EXPECT_FALSE(kept.moved) << "pose " << k;
    EXPECT_GT(kept.vote, 0.5) << "pose " << k;
    EXPECT_EQ(kept.vertex, front);
    // From the back: every pair seen the other way round; moved to the front.
    const SourceSide moved = correct_source_side(ref, g, back, m);
    EXPECT_LT(moved.vote, -0.5) << "pose " << k;
    ASSERT_TRUE(moved.moved) << "pose " << k;
    EXPECT_GT(moved.replacement_vote, 0.5);
    const double off = (p.mesh.V().row(moved.vertex) - p.mesh.V().row(front)).norm();
    std::printf("pose %zu: votes %.2f (front) and %.2f (back); moved %.3f from the front point\n", k, kept.vote,
                moved.vote, off);
    EXPECT_LT(off, 0.1) << "pose " << k;  // the figure is 1.2 tall, its torso 0.24 thick
  }
}

TEST(CorrectSourceSide, MatchOfAnotherSizeThrows) {
  const SyntheticFigure& fig = test::cached_synthetic_figure(5, 0.03, 1);
  const PoseGeometry g0 = pose_geometry(fig.poses[0].mesh);
  const ExtremityMatch m0 = known_match(fig.poses[0], g0);
  std::vector<Extremity> ext(1);
  ext[0].vertex = m0.vertices[0];
  const ReferenceExtremities ref = reference_extremities(g0, fig.poses[0].source_vertex, ext);
  EXPECT_THROW(correct_source_side(ref, g0, fig.poses[0].source_vertex, m0), InvalidInput);
}

}  // namespace
}  // namespace hskel
