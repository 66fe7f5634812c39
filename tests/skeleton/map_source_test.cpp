// Source point on every pose (SPEC stage 1): the intrinsic descriptor match across independently meshed
// poses, the identical-connectivity fast path, and the automatic choice.
#include "hskel/skeleton/map_source.h"

#include <gtest/gtest.h>

#include "hskel/core/error.h"
#include "hskel/synth/synthetic_figure.h"
#include "hskel/io/read_mesh.h"
#include "test_support.h"
#ifdef HSKEL_HAVE_CGAL
#include "hskel/remesh/isotropic_remesh.h"
#endif

namespace hskel {
namespace {

const SyntheticFigure& figure() { return test::cached_synthetic_figure(3, 0.035, 7); }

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

#ifdef HSKEL_HAVE_CGAL
// Real poses, each remeshed to its own triangulation: the horse's nose (the vertex of largest z of the Sumner
// reference) mapped onto 8 poses, checked against the same material point (vertex 5229 of the pose as shipped,
// which shares the reference's connectivity). Before tips were matched by their mutual distances and bulk and the
// trilateration trimmed, 5 of these 8 poses (on the benchmark's triangulations) landed on a hoof, 0.9-1.3 away.
TEST(MapSource, HorseNoseOnRemeshedPoses) {
  HSKEL_REQUIRE_SHARED(dir, "sumner-deftransfer/horse-poses");
  const Mesh ref_given = read_mesh(dir + "/horse-poses.obj");
  IsotropicRemeshOptions o;
  o.target_edge_length = 0.012;  // ~19k triangles
  const Mesh ref = isotropic_remesh(ref_given, o);
  int source = 0;
  (ref.V().rowwise() - ref_given.V().row(5229)).rowwise().squaredNorm().minCoeff(&source);
  const PoseGeometry gr = pose_geometry(ref);
  for (int k = 1; k <= 8; ++k) {
    const Mesh given = read_mesh(dir + "/" + std::to_string(k) + ".obj");
    o.target_edge_length = 0.012 * (1.0 + 0.03 * (k % 5 - 2));  // a triangulation of its own
    const Mesh pose = isotropic_remesh(given, o);
    const SourceMatch m = map_source(gr, source, pose_geometry(pose));
    const double err = (pose.V().row(m.vertex) - given.V().row(5229)).norm() / given.bbox_diagonal();
    EXPECT_LT(err, 0.03) << "pose " << k;  // measured 0.012-0.018; an ear is 0.16 away, a hoof 0.35+
  }
}
#endif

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
