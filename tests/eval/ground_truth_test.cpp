#include "hskel/eval/ground_truth.h"

#include <gtest/gtest.h>

#include <fstream>

#include "hskel/core/error.h"
#include "hskel/io/read_mesh.h"
#include "test_support.h"

namespace hskel {
namespace {

TEST(GroundTruth, TgfAndTmatRoundTripByHand) {
  const test::TempDir tmp("gt");
  const std::string dir = tmp.path;
  {
    std::ofstream(dir + "/a.tgf") << "1 0 0 0\n2 1 0 0\n3 1 1 0\n#\n1 2\n2 3\n#\n";
    // Bone 0: identity; bone 1: translation by (0, 0, 2) in the row-vector convention.
    std::ofstream(dir + "/a.Tmat") << "1 0 0\n0 1 0\n0 0 1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 2\n";
  }
  const Skeleton s = read_tgf(dir + "/a.tgf");
  ASSERT_EQ(s.joints.rows(), 3);
  ASSERT_EQ(s.bones.size(), 2u);
  EXPECT_EQ(s.bones[1], (std::pair<int, int>(1, 2)));
  const auto T = read_tmat(dir + "/a.Tmat");
  ASSERT_EQ(T.size(), 2u);
  const Eigen::MatrixX3d P = posed_joints(s, T);
  EXPECT_TRUE(P.row(1).isApprox(Eigen::RowVector3d(1, 0, 0)));  // from bone 0, the first touching it
  EXPECT_TRUE(P.row(2).isApprox(Eigen::RowVector3d(1, 1, 2)));
}

TEST(GroundTruth, BrokenFilesThrowIoError) {
  const test::TempDir tmp("gtbad");
  const std::string dir = tmp.path;
  std::ofstream(dir + "/e.tgf") << "";
  std::ofstream(dir + "/b.tgf") << "1 0 0\n#\n";
  std::ofstream(dir + "/c.Tmat") << "1 0 0\n0 1\n";
  std::ofstream(dir + "/d.Tmat") << "1 0 x\n";
  std::ofstream(dir + "/e.DMAT") << "2 3\n0.1 0.2\n";
  EXPECT_THROW(read_tgf(dir + "/missing.tgf"), IoError);
  EXPECT_THROW(read_tgf(dir + "/e.tgf"), IoError);
  EXPECT_THROW(read_tgf(dir + "/b.tgf"), IoError);
  EXPECT_THROW(read_tmat(dir + "/c.Tmat"), IoError);
  EXPECT_THROW(read_tmat(dir + "/d.Tmat"), IoError);
  EXPECT_THROW(read_dmat(dir + "/e.DMAT"), IoError);
}

// The data set's own consistency: posing the rest mesh by LBS with the GT weights and transforms reproduces
// the posed OBJ (checked in SOURCES.md to ~1e-4 of the size for cheburashka).
TEST(GroundTruth, CheburashkaLbsReproducesPosedMesh) {
  HSKEL_REQUIRE_SHARED(dir, "hyperspectral-skinning-gt/cheburashka-all");
  ReadMeshOptions raw;
  raw.weld_tolerance = -1.0;  // keep the vertex order and count of the OBJ
  raw.remove_degenerate_faces = false;
  raw.remove_unreferenced_vertices = false;
  const Mesh rest = read_mesh(dir + "/cheburashka.obj", raw);
  const Mesh posed = read_mesh(dir + "/poses-2/cheburashka-01.obj", raw);
  const Eigen::MatrixXd W = read_dmat(dir + "/cheburashka.DMAT");
  const auto T = read_tmat(dir + "/poses-2/cheburashka-01.Tmat");
  const Skeleton s = read_tgf(dir + "/cheburashka.tgf");
  ASSERT_EQ(W.rows(), rest.num_vertices());
  ASSERT_EQ(W.cols(), static_cast<long>(T.size()));
  ASSERT_EQ(s.bones.size(), T.size());
  double worst = 0.0;
  for (int v = 0; v < rest.num_vertices(); ++v) {
    Eigen::RowVector4d h;
    h << rest.V().row(v), 1.0;
    Eigen::RowVector3d p = Eigen::RowVector3d::Zero();
    for (int b = 0; b < W.cols(); ++b) p += W(v, b) * (h * T[b]);
    worst = std::max(worst, (p - posed.V().row(v)).norm());
  }
  EXPECT_LT(worst, 1e-3 * rest.bbox_diagonal());
}

}  // namespace
}  // namespace hskel
