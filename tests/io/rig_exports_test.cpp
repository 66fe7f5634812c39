// Tests of the rig's exports (rig_export.h, write_gltf_rig.h, write_bvh.h, write_rignet_rig.h) on a
// hand-built rig whose poses are known: a pelvis with three bones (spine, two legs), each bone turned on its
// own, so that the junction is where BVH must approximate. The GLB is read back with our own reader
// (gltf_animation.h) and must skin as the rig's LBS does; the BVH is parsed here and its joints recomposed
// from the file's numbers.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "hskel/core/error.h"
#include "hskel/io/gltf_animation.h"
#include "hskel/io/rig_export.h"
#include "hskel/io/write_bvh.h"
#include "hskel/io/write_gltf_rig.h"
#include "hskel/io/write_rignet_rig.h"
#include "hskel/rig/linear_blend_skinning.h"
#include "hskel/rig/reroot_skeleton.h"
#include "test_support.h"

namespace hskel {
namespace {

using test::TempDir;

Eigen::Matrix3d rot(double degrees, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(degrees * M_PI / 180.0, axis.normalized()).toRotationMatrix();
}

struct Fixture {
  Rig rig;
  Mesh reference;
};

// Joints: 0 pelvis (root), 1 spine, 2 head, 3 knee_l, 4 foot_l, 5 knee_r, 6 foot_r. Pose 0 is the reference;
// in poses 1 and 2 every bone turns by its own rotation, composed down the chains. `rigid`: every bone of a
// pose turns by the same rotation (the whole figure turned), which BVH represents exactly. The mesh is an
// icosphere around the figure, each vertex weighted to its two nearest bones.
Fixture make_fixture(bool rigid = false) {
  Fixture f;
  RigSkeleton& s = f.rig.skeleton;
  s.names = {"pelvis", "spine", "head", "knee l", "foot_l", "knee_r", "foot_r"};
  s.parent = {-1, 0, 1, 0, 3, 0, 5};
  Eigen::MatrixX3d J0(7, 3);
  J0 << 0, 1, 0, 0, 1.5, 0.1, 0, 2, 0, 0.2, 0.6, 0, 0.25, 0.1, 0.05, -0.2, 0.6, 0, -0.25, 0.1, 0.05;
  const int N = 3;
  f.rig.root = 0;
  f.rig.reference = 0;
  f.rig.bone_joint = {1, 2, 3, 4, 5, 6};  // bone b ends at joint b + 1
  const std::vector<Eigen::Vector3d> axes = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                                             {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
  s.joints.assign(N, J0);
  f.rig.transforms.assign(N, std::vector<RigidTransform>(6));
  for (int k = 1; k < N; ++k) {
    std::vector<Eigen::Matrix3d> R(7, Eigen::Matrix3d::Identity());
    s.joints[k].row(0) = J0.row(0) + Eigen::RowVector3d(0.1 * k, -0.05 * k, 0.02);
    for (int j = 1; j < 7; ++j) {  // parents come first
      const int p = s.parent[j];
      const Eigen::Matrix3d own = rigid ? rot(20.0 * k, {1, 2, 3}) : rot(15.0 * k + 7.0 * j, axes[j - 1]);
      R[j] = rigid || p == 0 ? own : Eigen::Matrix3d(R[p] * own);
      s.joints[k].row(j) = s.joints[k].row(p) + (R[j] * (J0.row(j) - J0.row(p)).transpose()).transpose();
      f.rig.transforms[k][j - 1].R = R[j];
      f.rig.transforms[k][j - 1].t = s.joints[k].row(j).transpose() - R[j] * J0.row(j).transpose();
    }
  }
  f.rig.bfs_order = breadth_first_order(s);
  Mesh sphere = test::icosphere(2, 1.2);
  Eigen::MatrixX3d V = sphere.V();
  V.col(1).array() += 1.0;
  f.reference = Mesh(V, sphere.F());
  SkinWeights w;
  w.influence.setConstant(V.rows(), 4, -1);
  w.weight.setZero(V.rows(), 4);
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    std::vector<std::pair<double, int>> d;
    for (int b = 0; b < 6; ++b) {
      const Eigen::Vector3d a = J0.row(s.parent[b + 1]), c = J0.row(b + 1), x = V.row(v);
      const double t = std::clamp((x - a).dot(c - a) / (c - a).squaredNorm(), 0.0, 1.0);
      d.push_back({(x - a - t * (c - a)).norm(), b});
    }
    std::sort(d.begin(), d.end());
    w.influence(v, 0) = d[0].second, w.weight(v, 0) = 0.7;
    w.influence(v, 1) = d[1].second, w.weight(v, 1) = 0.3;
  }
  f.rig.weights = w;
  f.rig.heat_weights = w;
  return f;
}

double diagonal(const Fixture& f) { return f.reference.bbox_diagonal(); }

TEST(RigExport, JointFramesTimesInverseBindAreTheBoneTransforms) {
  const Fixture f = make_fixture();
  const std::vector<int> of = bone_of_joint(f.rig);
  for (int k = 0; k < 3; ++k) {
    const auto frames = joint_frames(f.rig, k);
    for (int c = 0; c < 7; ++c) {
      EXPECT_LT((frames[c].t - f.rig.skeleton.joints[k].row(c).transpose()).norm(), 1e-12);
      if (of[c] < 0) continue;
      // M_c [I | -J_c^0] = [R | t - R J_c^0]
      const Eigen::Vector3d t = frames[c].t - frames[c].R * f.rig.skeleton.joints[0].row(c).transpose();
      EXPECT_LT((frames[c].R - f.rig.transforms[k][of[c]].R).norm(), 1e-12);
      EXPECT_LT((t - f.rig.transforms[k][of[c]].t).norm(), 1e-12);
    }
  }
}

TEST(RigExport, RerootKeepsTheBonesAndTheirTransforms) {
  const Fixture f = make_fixture();
  const Rig r = reroot_rig(f.rig, 4);  // foot_l
  EXPECT_EQ(r.root, 4);
  EXPECT_EQ(r.skeleton.parent[4], -1);
  EXPECT_EQ(r.skeleton.parent[3], 4);
  EXPECT_EQ(r.skeleton.parent[0], 3);
  for (size_t b = 0; b < r.bone_joint.size(); ++b) {
    const int c = r.bone_joint[b], oc = f.rig.bone_joint[b], op = f.rig.skeleton.parent[oc];
    const std::set<int> now{c, r.skeleton.parent[c]}, before{oc, op};
    EXPECT_EQ(now, before) << "bone " << b;
  }
  EXPECT_EQ(r.bone_joint[2], 0);  // the bone pelvis-knee_l now ends at the pelvis
  EXPECT_EQ(r.bone_joint[3], 3);  // knee_l-foot_l at knee_l
  EXPECT_EQ(static_cast<int>(r.pose_parameters.size()), 3);
  EXPECT_THROW(reroot_rig(f.rig, 7), InvalidInput);
}

TEST(RigExport, TokenNames) {
  EXPECT_EQ(token_names({"knee l", "a\tb  c", "", "x", "x"}),
            (std::vector<std::string>{"knee_l", "a_b_c", "joint", "x", "x_4"}));
}

// The GLB read back: names and hierarchy, the keyframes at k / fps, and skinning by the file equal to the
// rig's LBS.
void expect_glb_reproduces(const Fixture& f, const std::string& path) {
  const GltfSkinnedMesh g = read_gltf_skin(path);
  const RigSkeleton& s = f.rig.skeleton;
  ASSERT_EQ(g.joint_names.size(), 7u);
  // The skin's joints: the root first, then the others in index order.
  std::vector<int> ours{f.rig.root}, skin_of(7);
  for (int j = 0; j < 7; ++j)
    if (j != f.rig.root) ours.push_back(j);
  for (int i = 0; i < 7; ++i) skin_of[ours[i]] = i;
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(g.joint_names[i], s.names[ours[i]]);
    const int p = s.parent[ours[i]];
    EXPECT_EQ(g.joint_parent[i], p < 0 ? -1 : skin_of[p]);
  }
  EXPECT_EQ(g.rest_vertices.rows(), f.reference.num_vertices());
  EXPECT_TRUE(g.faces == f.reference.F());
  for (Eigen::Index v = 0; v < g.joints4.rows(); ++v) {
    std::set<int> used;
    for (int c = 0; c < 4; ++c)
      if (g.weights4(v, c) > 0.0) {
        EXPECT_TRUE(used.insert(g.joints4(v, c)).second) << "vertex " << v << " repeats a joint";
        EXPECT_NE(g.joints4(v, c), 0);  // the root
      } else {
        EXPECT_EQ(g.joints4(v, c), 0);  // glTF: an unused slot is joint 0
      }
    EXPECT_NEAR(g.weights4.row(v).sum(), 1.0, 1e-6);
  }
  ASSERT_EQ(g.animations, std::vector<std::string>{"poses"});
  const auto frames = pose_gltf_keys(g, "poses");
  ASSERT_EQ(frames.size(), 3u);
  const double d = diagonal(f);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(frames[k].time, k / 24.0, 1e-6);
    const Eigen::MatrixX3d lbs = linear_blend_skinning(f.reference.V(), f.rig.weights, f.rig.transforms[k]);
    EXPECT_LT((frames[k].vertices - lbs).rowwise().norm().maxCoeff() / d, 1e-6) << "pose " << k;
    for (int i = 0; i < 7; ++i)
      EXPECT_LT((frames[k].joint_positions.row(i) - s.joints[k].row(ours[i])).norm() / d, 1e-6)
          << "pose " << k;
  }
}

TEST(WriteGltfRig, OurReaderReproducesTheRigsSkinning) {
  const Fixture f = make_fixture();
  TempDir dir("hskel_glb");
  write_gltf_rig(dir.file("rig.glb"), f.rig, f.reference);
  expect_glb_reproduces(f, dir.file("rig.glb"));
  for (const auto& e : std::filesystem::directory_iterator(dir.path))  // the temporary file was renamed
    EXPECT_EQ(e.path().filename(), "rig.glb");
}

TEST(WriteGltfRig, RerootedRigReproducesTheSameSkinning) {
  Fixture f = make_fixture();
  f.rig = reroot_rig(f.rig, 2);  // head
  TempDir dir("hskel_glb");
  write_gltf_rig(dir.file("rig.glb"), f.rig, f.reference);
  expect_glb_reproduces(f, dir.file("rig.glb"));
}

TEST(WriteGltfRig, FailurePaths) {
  Fixture f = make_fixture();
  TempDir dir("hskel_glb");
  EXPECT_THROW(write_gltf_rig(dir.file("no/such/dir/rig.glb"), f.rig, f.reference), IoError);
  GltfRigOptions o;
  o.frames_per_second = 0.0;
  EXPECT_THROW(write_gltf_rig(dir.file("rig.glb"), f.rig, f.reference, o), InvalidInput);
  const Mesh small = test::icosphere(0);
  EXPECT_THROW(write_gltf_rig(dir.file("rig.glb"), f.rig, small), InvalidInput);  // weights of another mesh
  f.rig.transforms.pop_back();
  EXPECT_THROW(write_gltf_rig(dir.file("rig.glb"), f.rig, f.reference), InvalidInput);
  EXPECT_FALSE(std::filesystem::exists(dir.file("rig.glb")));
}

// A BVH parsed back: per joint its name, parent, offset and channel count; the frames' numbers.
struct ParsedBvh {
  std::vector<std::string> names;
  std::vector<int> parent;
  std::vector<Eigen::Vector3d> offset;
  std::vector<int> channels;
  int end_sites = 0;
  double frame_time = 0.0;
  std::vector<std::vector<double>> frames;
};

ParsedBvh parse_bvh(const std::string& path) {
  std::ifstream in(path);
  ParsedBvh b;
  std::string w;
  std::vector<int> open;  // joints whose '{' is open; -2 for an End Site
  in >> w;
  EXPECT_EQ(w, "HIERARCHY");
  while (in >> w && w != "MOTION") {
    if (w == "ROOT" || w == "JOINT") {
      std::string name;
      in >> name;
      b.parent.push_back(open.empty() ? -1 : open.back());
      b.names.push_back(name);
      in >> w;  // {
      open.push_back(static_cast<int>(b.names.size()) - 1);
      in >> w;  // OFFSET
      Eigen::Vector3d o;
      in >> o.x() >> o.y() >> o.z();
      b.offset.push_back(o);
      int n = 0;
      in >> w >> n;  // CHANNELS n
      for (int i = 0; i < n; ++i) in >> w;
      b.channels.push_back(n);
    } else if (w == "End") {
      in >> w >> w >> w;  // Site { OFFSET
      double x;
      in >> x >> x >> x >> w;  // }
      ++b.end_sites;
    } else if (w == "}") {
      open.pop_back();
    }
  }
  int frames = 0;
  in >> w >> frames >> w >> w >> b.frame_time;  // Frames: n Frame Time: dt
  int per = 0;
  for (int c : b.channels) per += c;
  for (int k = 0; k < frames; ++k) {
    std::vector<double> v(per);
    for (double& x : v) in >> x;
    b.frames.push_back(v);
  }
  EXPECT_TRUE(open.empty());
  return b;
}

// The joints' positions in every frame of a parsed BVH, as Blender composes them: world = parent world x
// [R | offset], R = Rz Rx Ry of the channels; the root's position channels are absolute.
std::vector<Eigen::MatrixX3d> bvh_positions(const ParsedBvh& b) {
  std::vector<Eigen::MatrixX3d> out;
  const int J = static_cast<int>(b.names.size());
  for (const auto& f : b.frames) {
    Eigen::MatrixX3d P(J, 3);
    std::vector<Eigen::Matrix3d> R(J);
    size_t i = 0;
    for (int j = 0; j < J; ++j) {
      Eigen::Vector3d pos = Eigen::Vector3d::Zero();
      if (b.channels[j] == 6) pos = {f[i], f[i + 1], f[i + 2]}, i += 3;
      const double z = f[i], x = f[i + 1], y = f[i + 2];
      i += 3;
      const Eigen::Matrix3d local = rot(z, {0, 0, 1}) * rot(x, {1, 0, 0}) * rot(y, {0, 1, 0});
      const int p = b.parent[j];
      R[j] = p < 0 ? local : Eigen::Matrix3d(R[p] * local);
      P.row(j) = p < 0 ? pos.transpose() : Eigen::RowVector3d(P.row(p) + (R[p] * b.offset[j]).transpose());
    }
    out.push_back(P);
  }
  return out;
}

TEST(WriteBvh, EulerZxyRoundTrip) {
  for (int i = 0; i < 50; ++i) {
    const Eigen::Matrix3d R = Eigen::Quaterniond(Eigen::Vector4d::Random()).normalized().toRotationMatrix();
    const Eigen::Vector3d e = euler_zxy_degrees(R);
    EXPECT_LE(std::abs(e[1]), 90.0);
    const Eigen::Matrix3d back = rot(e[0], {0, 0, 1}) * rot(e[1], {1, 0, 0}) * rot(e[2], {0, 1, 0});
    EXPECT_LT((back - R).norm(), 1e-9);
  }
  const Eigen::Matrix3d lock = rot(30, {0, 0, 1}) * rot(90, {1, 0, 0});
  const Eigen::Vector3d e = euler_zxy_degrees(lock);
  EXPECT_LT((rot(e[0], {0, 0, 1}) * rot(e[1], {1, 0, 0}) * rot(e[2], {0, 1, 0}) - lock).norm(), 1e-6);
}

TEST(WriteBvh, FileHoldsTheHierarchyAndTheMotionItDescribes) {
  const Fixture f = make_fixture();
  TempDir dir("hskel_bvh");
  write_bvh(dir.file("rig.bvh"), f.rig);
  const ParsedBvh b = parse_bvh(dir.file("rig.bvh"));
  ASSERT_EQ(b.names.size(), 7u);
  EXPECT_EQ(b.names[0], "pelvis");
  EXPECT_EQ(b.channels[0], 6);
  for (size_t j = 1; j < 7; ++j) EXPECT_EQ(b.channels[j], 3);
  EXPECT_EQ(b.end_sites, 3);  // head, foot_l, foot_r
  EXPECT_NEAR(b.frame_time, 1.0 / 24.0, 1e-9);
  ASSERT_EQ(b.frames.size(), 3u);
  std::map<std::string, int> ours;
  const auto names = token_names(f.rig.skeleton.names);
  for (int j = 0; j < 7; ++j) ours[names[j]] = j;
  const BvhMotion m = bvh_motion(f.rig);
  const auto P = bvh_positions(b);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 7; ++j)
      EXPECT_LT((P[k].row(j) - m.joints[k].row(ours.at(b.names[j]))).norm(), 1e-6)
          << "pose " << k << " " << b.names[j];
  // The reference pose and a chain's joints land exactly; below the junction only near.
  const auto dev = bvh_joint_deviation(f.rig, m, diagonal(f));
  EXPECT_LT(dev[0], 1e-12);
  EXPECT_GT(dev[1], 1e-4);
  EXPECT_LT(dev[1], 0.2);
  for (int k = 0; k < 3; ++k) {
    // head's parent (spine) has one child: its offset turns by the spine bone's rotation exactly relative to
    // spine.
    const Eigen::RowVector3d spine_to_head = m.joints[k].row(2) - m.joints[k].row(1);
    const Eigen::RowVector3d truth = f.rig.skeleton.joints[k].row(2) - f.rig.skeleton.joints[k].row(1);
    EXPECT_LT((spine_to_head - truth).norm(), 1e-12);
  }
}

TEST(WriteBvh, RigidMotionIsExact) {
  const Fixture f = make_fixture(true);
  const auto dev = bvh_joint_deviation(f.rig, bvh_motion(f.rig), diagonal(f));
  for (double d : dev) EXPECT_LT(d, 1e-12);
}

TEST(WriteRigNetRig, LinesAsRigNetReadsThem) {
  const Fixture f = make_fixture();
  std::istringstream in(rignet_rig_text(f.rig));
  std::map<std::string, Eigen::Vector3d> joints;
  std::map<std::string, std::string> parent;
  std::string root, line;
  int skins = 0;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string kind;
    l >> kind;
    if (kind == "joints") {
      std::string n;
      Eigen::Vector3d p;
      l >> n >> p.x() >> p.y() >> p.z();
      EXPECT_TRUE(joints.emplace(n, p).second) << n;
    } else if (kind == "root") {
      l >> root;
    } else if (kind == "hier") {
      std::string p, c;
      l >> p >> c;
      EXPECT_TRUE(joints.count(p) && joints.count(c)) << line;
      EXPECT_TRUE(parent.emplace(c, p).second) << c << " has two parents";
    } else if (kind == "skin") {
      int v = -1;
      l >> v;
      EXPECT_EQ(v, skins++);
      std::string n;
      double w, sum = 0.0;
      while (l >> n >> w) {
        EXPECT_TRUE(joints.count(n)) << n;
        sum += w;
      }
      EXPECT_NEAR(sum, 1.0, 1e-5);
    } else {
      ADD_FAILURE() << "unknown line: " << line;
    }
  }
  EXPECT_EQ(root, "pelvis");
  EXPECT_EQ(skins, f.reference.num_vertices());
  // The pelvis's three bones each start at a duplicate of it.
  EXPECT_EQ(joints.size(), 10u);
  EXPECT_EQ(parent.size(), 9u);
  EXPECT_EQ(parent.at("knee_l"), "pelvis_dup_1");
  EXPECT_EQ(parent.at("pelvis_dup_1"), "pelvis");
  EXPECT_LT((joints.at("pelvis_dup_1") - joints.at("pelvis")).norm(), 1e-12);
  EXPECT_EQ(parent.at("head"), "spine");
}

}  // namespace
}  // namespace hskel
