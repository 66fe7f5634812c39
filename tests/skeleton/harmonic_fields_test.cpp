// Stages 2-3 of the extraction on their own (src/skeleton/harmonic_fields.h): the reference's constraints matched on
// every pose, and the retry of a mapped source that the extremities do not match from, as an outcome of the stage.
#include "skeleton/harmonic_fields.h"

#include <gtest/gtest.h>

#include "hskel/core/error.h"
#include "skeleton/map_pose_sources.h"
#include "skeleton/pipeline.h"
#include "test_support.h"

namespace hskel {
namespace {

struct Figure {
  std::vector<Mesh> mesh;
  std::vector<const Mesh*> ptr;
  int source = -1;
};

const Figure& figure() {
  static const Figure f = [] {
    const SyntheticFigure& fig = test::cached_synthetic_figure(3, 0.035, 3);
    Figure out;
    for (const auto& p : fig.poses) out.mesh.push_back(p.mesh);
    for (const Mesh& m : out.mesh) out.ptr.push_back(&m);
    out.source = fig.poses[0].source_vertex;
    return out;
  }();
  return f;
}

// The vertex of pose k nearest its centroid: on the body's middle, where no extremity's distance fits.
int middle(const Mesh& m) {
  const Eigen::RowVector3d c = m.V().colwise().mean();
  int best = 0;
  for (int v = 0; v < m.num_vertices(); ++v)
    if ((m.V().row(v) - c).squaredNorm() < (m.V().row(best) - c).squaredNorm()) best = v;
  return best;
}

TEST(HarmonicFields, EveryPoseTakesTheReferencesConstraints) {
  const ExtractOptions o;
  const PipelinePoses p = pipeline_poses(figure().ptr, o);
  const PoseSources s = map_pose_sources(p, figure().source, o, silent_reporter());
  const HarmonicFields h = harmonic_fields(p, s, o, silent_reporter());
  ASSERT_FALSE(h.constraints.empty());
  for (int k = 0; k < p.N; ++k) {
    ASSERT_EQ(h.pose[k].extremity_vertices.size(), h.constraints.size()) << "pose " << k;
    EXPECT_NEAR(h.f[k].maxCoeff(), 1.0, 1e-12) << "pose " << k;
    EXPECT_NEAR(h.f[k][h.pose[k].source.vertex], 0.0, 1e-6) << "pose " << k;
    EXPECT_EQ(h.pose[k].remapped_from, -1) << "pose " << k;
  }
}

TEST(HarmonicFields, AMappedSourceTheExtremitiesDoNotMatchFromIsMappedAgain) {
  const ExtractOptions o;
  const PipelinePoses p = pipeline_poses(figure().ptr, o);
  PoseSources s = map_pose_sources(p, figure().source, o, silent_reporter());
  const int good = s.pose[1].vertex;
  ASSERT_EQ(s.pose[1].method, SourceMethod::descriptor);
  const int wrong = middle(*p.mesh[1]);
  s.pose[1].vertex = wrong;
  std::string warned;
  Reporter r;
  r.on_log = [&](LogLevel level, const std::string& m) {
    if (level == LogLevel::warning) warned += m + "\n";
  };
  const HarmonicFields h = harmonic_fields(p, s, o, r);
  EXPECT_EQ(h.pose[1].remapped_from, wrong);
  EXPECT_EQ(h.pose[1].source.method, SourceMethod::descriptor_mapped_again);
  const double off = (p.mesh[1]->V().row(h.pose[1].source.vertex) - p.mesh[1]->V().row(good)).norm() /
                     p.mesh[1]->bbox_diagonal();
  EXPECT_LT(off, 0.03) << "mapped again onto the head";
  EXPECT_NE(warned.find("mapped again"), std::string::npos) << warned;

  ExtractOptions no_retry;
  no_retry.source.retry = false;
  EXPECT_THROW(harmonic_fields(p, s, no_retry, silent_reporter()), InvalidInput);
}

}  // namespace
}  // namespace hskel
