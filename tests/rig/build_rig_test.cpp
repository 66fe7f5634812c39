// The rig of the synthetic figure end to end: weights' invariants, every pose reconstructed within a tolerance, the
// root at the central junction, the segmentation, the rig directory round trip; and on the hyperspectral wolf, fitted
// weights that reproduce the poses better than bone heat.
#include "hskel/rig/build_rig.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "hskel/core/error.h"
#include "hskel/eval/rig_metrics.h"
#include "hskel/eval/shared_datasets.h"
#include "hskel/io/read_rig.h"
#include "hskel/io/write_rig.h"
#include "hskel/rig/linear_blend_skinning.h"
#include "hskel/rig/segment_by_bones.h"
#include "rig_fixtures.h"
#include "test_support.h"

namespace hskel {
namespace {

TEST(BuildRig, SyntheticFigureReproducesItsPoses) {
  const test::RiggedFigure& f = test::rigged_figure();
  const Rig& rig = f.rig;
  const Mesh& ref = *f.poses[0];
  EXPECT_EQ(rig.bone_joint.size(), static_cast<size_t>(rig.skeleton.num_joints() - 1));
  EXPECT_EQ(rig.skeleton.parent[rig.root], -1);
  // The root is a junction: three or more bones meet there.
  int degree = 0;
  for (int j = 0; j < rig.skeleton.num_joints(); ++j) degree += rig.skeleton.parent[j] == rig.root;
  EXPECT_GE(degree, 3);
  for (const SkinWeights* w : {&rig.weights, &rig.heat_weights})
    for (int v = 0; v < w->num_vertices(); ++v) {
      EXPECT_NEAR(w->weight.row(v).sum(), 1.0, 1e-6);
      EXPECT_GE(w->weight.row(v).minCoeff(), 0.0);
      EXPECT_GE(w->influence(v, 0), 0);
    }
  for (size_t k = 1; k < f.poses.size(); ++k) {
    const double d = f.poses[k]->bbox_diagonal();
    const auto fitted = reconstruction_error(skin_pose(rig, ref, static_cast<int>(k)), rig.correspondence[k].position, d);
    const auto heat = reconstruction_error(skin_pose(rig, ref, static_cast<int>(k), true), rig.correspondence[k].position, d);
    std::printf("synthetic pose %zu: LBS RMSE fitted %.4f, bone heat %.4f (of the diagonal)\n", k, fitted.rmse, heat.rmse);
    EXPECT_LT(fitted.rmse, 0.01) << "pose " << k;
    EXPECT_LE(fitted.rmse, heat.rmse + 1e-9) << "pose " << k;
    // The skeleton in every pose is the extraction's: both ends of every bone go to their pose positions.
    for (size_t b = 0; b < rig.bone_joint.size(); ++b) {
      const int c = rig.bone_joint[b];
      const Eigen::Vector3d x = rig.skeleton.joints[0].row(c).transpose();
      EXPECT_LT((rig.transforms[k][b].apply(x) - rig.skeleton.joints[k].row(c).transpose()).norm(), 1e-9 * d);
    }
  }
}

TEST(BuildRig, SegmentationCarriesToEveryPose) {
  const test::RiggedFigure& f = test::rigged_figure();
  const Segmentation s = segment_by_bones(f.rig);
  EXPECT_EQ(s.names.size(), f.rig.bone_joint.size());
  const Segmentation merged = segment_by_bones(f.rig, true);
  EXPECT_LT(merged.names.size(), s.names.size());
  EXPECT_GE(merged.names.size(), 4u);
  for (size_t k = 1; k < f.poses.size(); ++k) {
    const Eigen::VectorXi labels = carry_labels(s.label, f.rig.correspondence[k], *f.poses[k]);
    EXPECT_EQ(labels.size(), f.poses[k]->num_vertices());
    EXPECT_GE(labels.minCoeff(), 0);
    EXPECT_LT(labels.maxCoeff(), static_cast<int>(s.names.size()));
  }
}

TEST(BuildRig, RigDirectoryReadsBack) {
  const test::RiggedFigure& f = test::rigged_figure();
  const test::TempDir dir("hskel_rig");
  std::vector<std::string> files;
  for (size_t k = 0; k < f.poses.size(); ++k) files.push_back("pose_" + std::to_string(k) + ".obj");
  write_rig(dir.path, f.rig, f.poses, files);
  const RigFile r = read_rig(dir.path);
  EXPECT_EQ(r.poses, files);
  EXPECT_EQ(r.rig.root, f.rig.root);
  EXPECT_EQ(r.rig.skeleton.parent, f.rig.skeleton.parent);
  EXPECT_EQ(r.rig.bone_joint, f.rig.bone_joint);
  EXPECT_EQ(r.reference.num_vertices(), f.poses[0]->num_vertices());
  for (size_t k = 0; k < f.poses.size(); ++k) {
    const Eigen::MatrixX3d a = skin_pose(f.rig, *f.poses[0], static_cast<int>(k));
    const Eigen::MatrixX3d b = linear_blend_skinning(r.reference.V(), r.rig.weights, r.rig.transforms[k]);
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-9) << "pose " << k;
  }
  EXPECT_THROW(read_rig(dir.file("missing")), IoError);
}

TEST(BuildRig, BadInputThrows) {
  const test::RiggedFigure& f = test::rigged_figure();
  EXPECT_THROW(build_rig({f.poses[0]}, f.skeleton), InvalidInput);
  RigOptions bad;
  bad.alternations = -1;
  EXPECT_THROW(build_rig(f.poses, f.skeleton, bad), InvalidInput);
  RigOptions root;
  root.root = "no_such_joint";
  EXPECT_THROW(build_rig(f.poses, f.skeleton, root), InvalidInput);
}

TEST(BuildRig, HyperspectralWolfFittedBeatsBoneHeat) {
  HSKEL_REQUIRE_SHARED(dir, "hyperspectral-skinning-gt/wolf-all");
  const std::string data = std::filesystem::path(dir).parent_path().parent_path().string();
  const BenchmarkDataset d = load_shared_datasets(data, {"wolf"})[0];
  std::vector<const Mesh*> poses;
  for (const Mesh& m : d.poses) poses.push_back(&m);
  ExtractOptions o;
  o.keep_geometry = true;
  const ExtractResult x = extract_skeleton(poses, d.source_vertex, o);
  const Rig rig = build_rig(poses, x);
  const auto truth = true_correspondence(poses, *poses[0], 0);
  std::vector<double> diag;
  for (const Mesh* m : poses) diag.push_back(m->bbox_diagonal());
  const RigScore heat = reconstruction_score(rig, *poses[0], truth, diag, true);
  const RigScore fitted = reconstruction_score(rig, *poses[0], truth, diag);
  std::printf("wolf as given: LBS RMSE / diagonal fitted %.4f (max %.4f), bone heat %.4f (max %.4f)\n", fitted.rmse,
              fitted.max, heat.rmse, heat.max);
  EXPECT_LT(fitted.rmse, heat.rmse);
  EXPECT_LT(fitted.rmse, 0.01);
}

}  // namespace
}  // namespace hskel
