// Source point on every pose (SPEC stage 1): the intrinsic descriptor match across independently meshed
// poses, the identical-connectivity fast path, and the automatic choice.
#include "hskel/skeleton/map_source.h"

#include <gtest/gtest.h>

#include "hskel/core/error.h"
#include "hskel/synth/synthetic_figure.h"
#include "test_support.h"

namespace hskel {
namespace {

const SyntheticFigure& figure() {
  static const SyntheticFigure fig = [] {
    SyntheticFigureOptions o;
    o.num_poses = 3;
    o.cell_size = 0.035;
    o.seed = 7;
    return synthetic_figure(o);
  }();
  return fig;
}

TEST(MapSource, DescriptorFindsTheNoseOnDifferentTriangulations) {
  const SyntheticFigure& fig = figure();
  const PoseGeometry ref = pose_geometry(fig.poses[0].mesh);
  for (size_t k = 1; k < fig.poses.size(); ++k) {
    const SyntheticPose& pose = fig.poses[k];
    ASSERT_NE(pose.mesh.num_vertices(), fig.poses[0].mesh.num_vertices());
    const PoseGeometry g = pose_geometry(pose.mesh);
    const SourceMatch m = map_source(ref, fig.poses[0].source_vertex, g);
    EXPECT_EQ(m.method, "descriptor");
    const double err = (pose.mesh.V().row(m.vertex) - pose.tips.row(0)).norm() / pose.mesh.bbox_diagonal();
    // Measured: 0.050 and 0.052 of the diagonal (the match lands on the head, a few mesh cells from the
    // nose tip); a wrong tip (a hand, a foot) would be 0.3 or more away.
    EXPECT_LT(err, 0.07) << "pose " << k;
    EXPECT_LT(m.descriptor_error, 0.1);
  }
}

TEST(MapSource, IdenticalConnectivityKeepsTheIndex) {
  const Mesh& m = figure().poses[0].mesh;
  Eigen::MatrixX3d V = m.V() * 2.0;  // same connectivity, other embedding
  const Mesh scaled(V, m.F());
  const PoseGeometry a = pose_geometry(m), b = pose_geometry(scaled);
  const SourceMatch s = map_source(a, 17, b);
  EXPECT_EQ(s.vertex, 17);
  EXPECT_EQ(s.method, "identical-connectivity");
  EXPECT_THROW(map_source(a, -1, b), InvalidInput);
}

TEST(MapSource, AutomaticSourceIsTheHeadOfTheSymmetricFigure) {
  const SyntheticPose& pose = figure().poses[0];
  const AutoSource a = choose_source(pose_geometry(pose.mesh));
  const double err = (pose.mesh.V().row(a.vertex) - pose.tips.row(0)).norm() / pose.mesh.bbox_diagonal();
  EXPECT_LT(err, 0.05) << a.reason;
  EXPECT_FALSE(a.reason.empty());
}

}  // namespace
}  // namespace hskel
