// Tests of gltf_animation.h: a hand-built two-joint glTF with analytically known poses (LINEAR/slerp, STEP,
// CUBICSPLINE), failure paths, and the rigged Fox of ../shared/data (rest pose reproduction, joints and
// animations, an 8-frame Run written through write_posed_frames()).
#include "hskel/io/gltf_animation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hskel/core/error.h"
#include "hskel/io/read_mesh.h"
#include "test_support.h"

namespace hskel {
namespace {

using test::TempDir;

template <typename T>
void append(std::vector<unsigned char>* buf, std::initializer_list<T> values) {
  for (T v : values) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    buf->insert(buf->end(), b, b + sizeof(T));
  }
}

// Two joints: "root" at the origin and its child "child" at (1,0,0). One triangle: v0 = (0,0,0) on root,
// v1 = (2,0,0) and v2 = (2,1,0) on child. The mesh node is translated by (5,5,5), which skinning must
// ignore. Animations rotate the child by 0 -> 90 degrees about z over t in [0, 2]: "Linear" (LINEAR),
// "Step" (STEP), "Cubic" (CUBICSPLINE with zero tangents). Without `with_skin` the mesh node has no skin.
std::string write_tiny_gltf(const TempDir& dir, bool with_skin = true) {
  std::vector<unsigned char> b;
  append<float>(&b, {0, 0, 0, 2, 0, 0, 2, 1, 0});                      // 0: positions, 36
  append<uint8_t>(&b, {0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0});           // 36: joints, 12
  append<float>(&b, {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0});             // 48: weights, 48
  append<float>(&b, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0,  0, 0, 1,  // 96: IBMs, 128
                     1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1});
  append<float>(&b, {0, 2});  // 224: times, 8
  const float h = static_cast<float>(std::sqrt(0.5));
  append<float>(&b, {0, 0, 0, 1, 0, 0, h, h});  // 232: rotations, 32
  append<float>(&b,
                {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, h, h, 0, 0, 0, 0});  // 264: cubic, 96
  std::ofstream(dir.file("tiny.bin"), std::ios::binary)
      .write(reinterpret_cast<const char*>(b.data()), b.size());

  using nlohmann::json;
  auto view = [](int offset, int length) {
    return json{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
  };
  json g;
  g["asset"] = {{"version", "2.0"}};
  g["buffers"] = json::array({{{"uri", "tiny.bin"}, {"byteLength", b.size()}}});
  g["bufferViews"] = json::array(
      {view(0, 36), view(36, 12), view(48, 48), view(96, 128), view(224, 8), view(232, 32), view(264, 96)});
  g["accessors"] = json::array({
      {{"bufferView", 0},
       {"componentType", 5126},
       {"count", 3},
       {"type", "VEC3"},
       {"min", {0, 0, 0}},
       {"max", {2, 1, 0}}},
      {{"bufferView", 1}, {"componentType", 5121}, {"count", 3}, {"type", "VEC4"}},
      {{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC4"}},
      {{"bufferView", 3}, {"componentType", 5126}, {"count", 2}, {"type", "MAT4"}},
      {{"bufferView", 4},
       {"componentType", 5126},
       {"count", 2},
       {"type", "SCALAR"},
       {"min", {0}},
       {"max", {2}}},
      {{"bufferView", 5}, {"componentType", 5126}, {"count", 2}, {"type", "VEC4"}},
      {{"bufferView", 6}, {"componentType", 5126}, {"count", 6}, {"type", "VEC4"}},
  });
  g["meshes"] = json::array(
      {{{"primitives",
         json::array({{{"attributes", {{"POSITION", 0}, {"JOINTS_0", 1}, {"WEIGHTS_0", 2}}}}})}}});
  json mesh_node = {{"name", "body"}, {"mesh", 0}, {"translation", {5, 5, 5}}};
  if (with_skin) mesh_node["skin"] = 0;
  g["nodes"] = json::array(
      {{{"name", "root"}, {"children", {1}}}, {{"name", "child"}, {"translation", {1, 0, 0}}}, mesh_node});
  g["skins"] = json::array({{{"joints", {0, 1}}, {"inverseBindMatrices", 3}}});
  g["scenes"] = json::array({{{"nodes", {0, 2}}}});
  g["scene"] = 0;
  auto anim = [](const std::string& name, const std::string& interp, int output) {
    return json{
        {"name", name},
        {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 1}, {"path", "rotation"}}}}})},
        {"samplers", json::array({{{"input", 4}, {"output", output}, {"interpolation", interp}}})}};
  };
  g["animations"] =
      json::array({anim("Linear", "LINEAR", 5), anim("Step", "STEP", 5), anim("Cubic", "CUBICSPLINE", 6)});
  const std::string path = dir.file(with_skin ? "tiny.gltf" : "noskin.gltf");
  std::ofstream(path) << g.dump(1);
  return path;
}

// The child's vertices rotated by `degrees` about z around the child joint (1,0,0).
Eigen::MatrixX3d expected_tiny(double degrees) {
  const double a = degrees * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
  auto rot = [&](double x, double y) { return Eigen::RowVector3d(1 + c * x - s * y, s * x + c * y, 0); };
  Eigen::MatrixX3d V(3, 3);
  V.row(0) << 0, 0, 0;
  V.row(1) = rot(1, 0);
  V.row(2) = rot(1, 1);
  return V;
}

TEST(GltfAnimation, TinyHandBuiltFileReads) {
  TempDir dir("hskel-gltf-tiny");
  const GltfSkinnedMesh s = read_gltf_skin(write_tiny_gltf(dir));
  ASSERT_EQ(s.rest_vertices.rows(), 3);
  ASSERT_EQ(s.faces.rows(), 1);
  EXPECT_EQ(s.joint_names, (std::vector<std::string>{"root", "child"}));
  EXPECT_EQ(s.joint_parent, (std::vector<int>{-1, 0}));
  EXPECT_EQ(s.animations, (std::vector<std::string>{"Linear", "Step", "Cubic"}));
  EXPECT_DOUBLE_EQ(s.clips[0].start, 0.0);
  EXPECT_DOUBLE_EQ(s.clips[0].end, 2.0);
  // Rest transforms reproduce the stored vertices (the mesh node's (5,5,5) is ignored).
  EXPECT_LT((pose_gltf_at(s, -1, 0.0).vertices - s.rest_vertices).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(GltfAnimation, TinyLinearSlerpIsAnalytic) {
  TempDir dir("hskel-gltf-tiny");
  const GltfSkinnedMesh s = read_gltf_skin(write_tiny_gltf(dir));
  const int a = find_gltf_animation(s, "Linear");
  for (const auto& [t, deg] :
       std::vector<std::pair<double, double>>{{0.0, 0.0}, {1.0, 45.0}, {2.0, 90.0}, {0.5, 22.5}}) {
    const PosedFrame f = pose_gltf_at(s, a, t);
    EXPECT_LT((f.vertices - expected_tiny(deg)).cwiseAbs().maxCoeff(), 1e-6) << "t = " << t;
    EXPECT_LT((f.joint_positions.row(1) - Eigen::RowVector3d(1, 0, 0)).norm(), 1e-12);
  }
  // Times past the last key hold it.
  EXPECT_LT((pose_gltf_at(s, a, 3.0).vertices - expected_tiny(90)).cwiseAbs().maxCoeff(), 1e-6);
  // Sampling: 4 frames at 0, 0.5, 1, 1.5.
  const auto frames = pose_gltf_animation(s, "Linear", 4);
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_DOUBLE_EQ(frames[2].time, 1.0);
  EXPECT_LT((frames[2].vertices - expected_tiny(45)).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(GltfAnimation, TinyStepHoldsFirstKey) {
  TempDir dir("hskel-gltf-tiny");
  const GltfSkinnedMesh s = read_gltf_skin(write_tiny_gltf(dir));
  const int a = find_gltf_animation(s, "Step");
  for (double t : {0.0, 0.5, 1.0, 1.999})
    EXPECT_LT((pose_gltf_at(s, a, t).vertices - expected_tiny(0)).cwiseAbs().maxCoeff(), 1e-6) << "t = " << t;
  EXPECT_LT((pose_gltf_at(s, a, 2.0).vertices - expected_tiny(90)).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(GltfAnimation, TinyCubicSplineWithZeroTangents) {
  TempDir dir("hskel-gltf-tiny");
  const GltfSkinnedMesh s = read_gltf_skin(write_tiny_gltf(dir));
  const int a = find_gltf_animation(s, "Cubic");
  EXPECT_LT((pose_gltf_at(s, a, 0.0).vertices - expected_tiny(0)).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((pose_gltf_at(s, a, 2.0).vertices - expected_tiny(90)).cwiseAbs().maxCoeff(), 1e-6);
  // Zero tangents, midpoint: the normalised average of the keys, i.e. 45 degrees by symmetry.
  EXPECT_LT((pose_gltf_at(s, a, 1.0).vertices - expected_tiny(45)).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(GltfAnimation, FailurePaths) {
  TempDir dir("hskel-gltf-tiny");
  const std::string noskin = write_tiny_gltf(dir, false);
  try {
    read_gltf_skin(noskin);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(noskin), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("skin"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_gltf_skin(dir.file("missing.glb")), IoError);
  const GltfSkinnedMesh s = read_gltf_skin(write_tiny_gltf(dir));
  EXPECT_THROW(pose_gltf_animation(s, "Linear", 0), InvalidInput);
  EXPECT_THROW(pose_gltf_animation(s, "Dance", 2), IoError);
}

TEST(GltfAnimation, FoxRestPoseReproducesStoredVertices) {
  HSKEL_REQUIRE_SHARED(fox, "gltf-rigged/Fox.glb");
  const GltfSkinnedMesh s = read_gltf_skin(fox);
  EXPECT_EQ(s.rest_vertices.rows(), 1728);
  EXPECT_EQ(s.faces.rows(), 576);
  const double diag = (s.rest_vertices.colwise().maxCoeff() - s.rest_vertices.colwise().minCoeff()).norm();
  const PosedFrame rest = pose_gltf_at(s, -1, 0.0);
  const double err = (rest.vertices - s.rest_vertices).rowwise().norm().maxCoeff() / diag;
  std::cout << "Fox rest-pose reproduction: max error " << err << " x bbox diagonal (" << diag << ")\n";
  EXPECT_LT(err, 1e-4);
}

TEST(GltfAnimation, FoxJointsAndAnimations) {
  HSKEL_REQUIRE_SHARED(fox, "gltf-rigged/Fox.glb");
  const GltfSkinnedMesh s = read_gltf_skin(fox);
  EXPECT_EQ(s.joint_names.size(), 24u);
  EXPECT_EQ(s.joint_parent.size(), 24u);
  EXPECT_EQ(s.inverse_bind.size(), 24u);
  EXPECT_EQ(s.animations, (std::vector<std::string>{"Survey", "Walk", "Run"}));
  // The joints form one tree: valid parent indices and a single root.
  int roots = 0;
  for (int p : s.joint_parent) {
    EXPECT_GE(p, -1);
    EXPECT_LT(p, 24);
    roots += p < 0;
  }
  EXPECT_EQ(roots, 1);
}

TEST(GltfAnimation, FoxMissingAnimationListsAvailable) {
  HSKEL_REQUIRE_SHARED(fox, "gltf-rigged/Fox.glb");
  const GltfSkinnedMesh s = read_gltf_skin(fox);
  try {
    pose_gltf_animation(s, "Dance", 4);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    const std::string m = e.what();
    for (const char* name : {"Fox.glb", "Dance", "Survey", "Walk", "Run"})
      EXPECT_NE(m.find(name), std::string::npos) << m;
  }
}

TEST(GltfAnimation, FoxRunEightFramesWritten) {
  HSKEL_REQUIRE_SHARED(fox, "gltf-rigged/Fox.glb");
  const GltfSkinnedMesh s = read_gltf_skin(fox);
  const auto frames = pose_gltf_animation(s, "Run", 8);
  ASSERT_EQ(frames.size(), 8u);
  const double diag = (s.rest_vertices.colwise().maxCoeff() - s.rest_vertices.colwise().minCoeff()).norm();
  for (size_t k = 0; k < frames.size(); ++k) {
    const auto& f = frames[k];
    ASSERT_EQ(f.vertices.rows(), s.rest_vertices.rows());
    EXPECT_TRUE(f.vertices.allFinite()) << "frame " << k;
    EXPECT_TRUE(f.joint_positions.allFinite()) << "frame " << k;
    const Eigen::RowVector3d lo = f.vertices.colwise().minCoeff(), hi = f.vertices.colwise().maxCoeff();
    const Eigen::RowVector3d c = 0.5 * (lo + hi), half = 0.6 * (hi - lo);  // box enlarged by 20%
    for (Eigen::Index j = 0; j < f.joint_positions.rows(); ++j)
      EXPECT_TRUE(((f.joint_positions.row(j) - c).cwiseAbs() - half).maxCoeff() <= 0.0)
          << "frame " << k << " joint " << s.joint_names[j] << " at " << f.joint_positions.row(j);
    for (size_t l = 0; l < k; ++l)
      EXPECT_GT((f.vertices - frames[l].vertices).rowwise().norm().maxCoeff(), 1e-3 * diag)
          << "frames " << l << " and " << k << " are the same";
  }

  TempDir dir("hskel-gltf-fox");
  const auto files = write_posed_frames(dir.path, s, "Run", frames);
  ASSERT_EQ(files.size(), 8u);
  const WeldedSkin welded = weld_gltf_skin(s);
  EXPECT_LT(welded.mesh.num_vertices(), 1728);
  ReadMeshOptions no_clean;
  no_clean.weld_tolerance = -1.0;
  no_clean.remove_degenerate_faces = false;
  for (size_t k = 0; k < files.size(); ++k) {
    const Mesh m = read_mesh(files[k], no_clean);
    ASSERT_EQ(m.num_vertices(), welded.mesh.num_vertices()) << files[k];
    EXPECT_EQ(m.F(), welded.mesh.F());
    Eigen::MatrixX3d expected(welded.source_vertex.size(), 3);
    for (size_t v = 0; v < welded.source_vertex.size(); ++v)
      expected.row(v) = frames[k].vertices.row(welded.source_vertex[v]);
    EXPECT_LT((m.V() - expected).cwiseAbs().maxCoeff(), 1e-9 * diag);
  }
  std::ifstream in(dir.file("skeleton_truth.json"));
  ASSERT_TRUE(in.good());
  nlohmann::json j;
  in >> j;
  EXPECT_EQ(j["format"], "hskel-gltf-truth");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["animation"], "Run");
  ASSERT_EQ(j["joints"].size(), 24u);
  ASSERT_EQ(j["poses"].size(), 8u);
  EXPECT_EQ(j["poses"][3]["file"], "pose_03.obj");
  for (const auto& jt : j["joints"]) EXPECT_EQ(jt["positions"].size(), 8u);
}

}  // namespace
}  // namespace hskel
