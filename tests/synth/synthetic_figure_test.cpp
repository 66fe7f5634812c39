#include "hskel/synth/synthetic_figure.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "hskel/core/error.h"
#include "test_support.h"

namespace hskel {
namespace {

constexpr double kPi = 3.14159265358979323846;

SyntheticFigureOptions test_options(int limbs, int bones) {
  SyntheticFigureOptions o;
  o.num_limbs = limbs;
  o.bones_per_limb = bones;
  o.num_poses = 4;
  o.cell_size = 0.05;  // test size: a few thousand triangles per pose
  return o;
}

// Figures are built once per configuration and shared by the tests.
const SyntheticFigure& figure(int limbs, int bones) {
  static std::map<std::pair<int, int>, SyntheticFigure> cache;
  auto found = cache.find({limbs, bones});
  if (found == cache.end())
    found = cache.emplace(std::make_pair(limbs, bones), synthetic_figure(test_options(limbs, bones))).first;
  return found->second;
}

const std::vector<std::pair<int, int>> kConfigs = {{2, 2}, {3, 3}, {4, 2}, {4, 3}};

int joint_index(const SyntheticFigure& f, const std::string& name) {
  const auto it = std::find(f.joint_names.begin(), f.joint_names.end(), name);
  return it == f.joint_names.end() ? -1 : static_cast<int>(it - f.joint_names.begin());
}

int nearest_vertex(const Mesh& m, const Eigen::Vector3d& x) {
  int best = -1;
  (m.V().rowwise() - x.transpose()).rowwise().squaredNorm().minCoeff(&best);
  return best;
}

Eigen::Vector3d gradient(const SyntheticFigure& f, int pose, const Eigen::Vector3d& x) {
  Eigen::Vector3d g;
  const double h = 1e-6;
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d p = x, m = x;
    p[a] += h;
    m[a] -= h;
    g[a] = (f.signed_distance(pose, p) - f.signed_distance(pose, m)) / (2 * h);
  }
  return g;
}

double min_angle_degrees(const Mesh& m) {
  double best = 180.0;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = m.V().row(m.F()(f, k)), b = m.V().row(m.F()(f, (k + 1) % 3)),
                            c = m.V().row(m.F()(f, (k + 2) % 3));
      best = std::min(best, std::atan2((b - a).cross(c - a).norm(), (b - a).dot(c - a)) * 180.0 / kPi);
    }
  return best;
}

TEST(SyntheticFigure, EveryPoseIsAClosedGenusZeroManifold) {
  for (const auto& [limbs, bones] : kConfigs) {
    const SyntheticFigure& f = figure(limbs, bones);
    ASSERT_EQ(f.poses.size(), 4u);
    for (std::size_t k = 0; k < f.poses.size(); ++k) {
      const MeshReport& r = f.poses[k].mesh.report();
      SCOPED_TRACE("limbs " + std::to_string(limbs) + " bones " + std::to_string(bones) + " pose " +
                   std::to_string(k));
      EXPECT_EQ(r.boundary_loops, 0);
      EXPECT_EQ(r.non_manifold_edges, 0);
      EXPECT_EQ(r.non_manifold_vertices, 0);
      EXPECT_EQ(r.components, 1);
      EXPECT_EQ(r.euler_characteristic, 2);
      EXPECT_EQ(r.degenerate_faces, 0);
      EXPECT_EQ(r.unreferenced_vertices, 0);
      EXPECT_GT(f.poses[k].mesh.num_faces(), 1000);
      EXPECT_LT(f.poses[k].mesh.num_faces(), 12000);
    }
  }
}

TEST(SyntheticFigure, PosesHaveDifferentTriangulations) {
  const SyntheticFigure& f = figure(4, 2);
  std::set<int> counts;
  for (const auto& p : f.poses) counts.insert(p.mesh.num_vertices());
  EXPECT_EQ(counts.size(), f.poses.size());
}

TEST(SyntheticFigure, SkeletonNamesAndTree) {
  for (const auto& [limbs, bones] : kConfigs) {
    const SyntheticFigure& f = figure(limbs, bones);
    const std::size_t J = 4 + static_cast<std::size_t>(limbs * bones);
    ASSERT_EQ(f.joint_names.size(), J);
    ASSERT_EQ(f.parents.size(), J);
    ASSERT_EQ(f.tip_names.size(), 1u + static_cast<std::size_t>(limbs));
    ASSERT_EQ(f.tip_joints.size(), f.tip_names.size());
    EXPECT_EQ(f.joint_names[0], "pelvis");
    EXPECT_EQ(f.parents[0], -1);
    EXPECT_EQ(f.tip_names[0], "head_tip");
    EXPECT_EQ(f.tip_joints[0], joint_index(f, "head"));
    for (std::size_t j = 1; j < J; ++j) {
      EXPECT_GE(f.parents[j], 0);
      EXPECT_LT(f.parents[j], static_cast<int>(j));  // a tree in topological order
    }
    EXPECT_EQ(std::set<std::string>(f.joint_names.begin(), f.joint_names.end()).size(), J);
    EXPECT_EQ(f.parents[joint_index(f, "chest")], joint_index(f, "pelvis"));
    EXPECT_EQ(f.parents[joint_index(f, "head")], joint_index(f, "neck"));
    EXPECT_EQ(f.parents[joint_index(f, "leg_l_hip")], joint_index(f, "pelvis"));
    EXPECT_EQ(f.parents[joint_index(f, "leg_r_knee")], joint_index(f, "leg_r_hip"));
    EXPECT_EQ(joint_index(f, "leg_l_ankle") >= 0, bones == 3);
    EXPECT_EQ(joint_index(f, "arm_r_elbow") >= 0, limbs == 4);
    if (limbs == 4) {
      EXPECT_EQ(f.parents[joint_index(f, "arm_l_shoulder")], joint_index(f, "chest"));
    }
    EXPECT_EQ(joint_index(f, "tail_base") >= 0, limbs == 3);
    if (limbs == 3) {
      EXPECT_EQ(f.parents[joint_index(f, "tail_base")], joint_index(f, "pelvis"));
    }
    for (const auto& p : f.poses) {
      EXPECT_EQ(p.joints.rows(), static_cast<Eigen::Index>(J));
      EXPECT_EQ(p.tips.rows(), static_cast<Eigen::Index>(f.tip_names.size()));
      ASSERT_EQ(p.ends.rows(), p.tips.rows());
      // Each end is the end of a capsule, one capsule radius below its tip, on the line from its bone's joint.
      for (Eigen::Index t = 0; t < p.ends.rows(); ++t) {
        const Eigen::Vector3d end = p.ends.row(t).transpose(), tip = p.tips.row(t).transpose();
        const Eigen::Vector3d joint = p.joints.row(f.tip_joints[static_cast<std::size_t>(t)]).transpose();
        bool found = false;
        for (const auto& c : p.capsules)
          if ((c.b - end).norm() < 1e-12) {
            found = true;
            EXPECT_NEAR((tip - end).norm(), c.radius, 1e-12);
          }
        EXPECT_TRUE(found) << f.tip_names[static_cast<std::size_t>(t)];
        EXPECT_NEAR((tip - end).normalized().dot((end - joint).normalized()), 1.0, 1e-12);
      }
    }
  }
}

TEST(SyntheticFigure, BonesAreRigidAndPosesDiffer) {
  for (const auto& [limbs, bones] : kConfigs) {
    const SyntheticFigure& f = figure(limbs, bones);
    const SyntheticPose& rest = f.poses[0];
    for (std::size_t k = 1; k < f.poses.size(); ++k) {
      const SyntheticPose& p = f.poses[k];
      for (std::size_t j = 1; j < f.joint_names.size(); ++j) {
        const int q = f.parents[j];
        const double l0 = (rest.joints.row(static_cast<Eigen::Index>(j)) - rest.joints.row(q)).norm();
        const double lk = (p.joints.row(static_cast<Eigen::Index>(j)) - p.joints.row(q)).norm();
        EXPECT_NEAR(lk, l0, 1e-12) << f.joint_names[j];
      }
      for (std::size_t t = 0; t < f.tip_names.size(); ++t) {
        const int q = f.tip_joints[t];
        EXPECT_NEAR((p.tips.row(static_cast<Eigen::Index>(t)) - p.joints.row(q)).norm(),
                    (rest.tips.row(static_cast<Eigen::Index>(t)) - rest.joints.row(q)).norm(), 1e-12);
      }
      // The root stays, everything at the end of a limb moves.
      EXPECT_EQ((p.joints.row(0) - rest.joints.row(0)).norm(), 0.0);
      for (std::size_t t = 0; t < f.tip_names.size(); ++t)
        EXPECT_GT(
            (p.tips.row(static_cast<Eigen::Index>(t)) - rest.tips.row(static_cast<Eigen::Index>(t))).norm(),
            0.01)
            << f.tip_names[t] << " pose " << k;
    }
  }
}

TEST(SyntheticFigure, InteriorJointsBendWithinTheLimit) {
  // In the rest pose every limb is straight; in pose k >= 1 the angle between consecutive bones of a limb
  // is the joint's rotation angle: positive and at most max_bend_degrees.
  for (bool hinge : {false, true}) {
    SyntheticFigureOptions o = test_options(4, 3);
    o.hinge_joints = hinge;
    o.cell_size = 0.05;
    o.num_poses = 3;
    const SyntheticFigure f = synthetic_figure(o);
    for (const std::string limb : {"leg_l", "leg_r", "arm_l", "arm_r"}) {
      const std::vector<std::string> names = limb.rfind("leg", 0) == 0
                                                 ? std::vector<std::string>{"hip", "knee", "ankle"}
                                                 : std::vector<std::string>{"shoulder", "elbow", "wrist"};
      for (std::size_t k = 0; k < f.poses.size(); ++k) {
        const auto& J = f.poses[k].joints;
        const Eigen::Vector3d a = J.row(joint_index(f, limb + "_" + names[0])),
                              b = J.row(joint_index(f, limb + "_" + names[1])),
                              c = J.row(joint_index(f, limb + "_" + names[2]));
        const double angle =
            std::acos(std::clamp((b - a).normalized().dot((c - b).normalized()), -1.0, 1.0)) * 180 / kPi;
        if (k == 0) {
          EXPECT_NEAR(angle, 0.0, 1e-5);
        } else {
          EXPECT_GT(angle, 1.0) << limb << " pose " << k;
          EXPECT_LE(angle, o.max_bend_degrees + 1e-9) << limb << " pose " << k;
        }
      }
    }
    if (hinge) {
      // The hip is a ball joint rotated about an axis perpendicular to the thigh, i.e. the minimal rotation
      // R_hip from the rest thigh direction to the posed one; the knee is a hinge about R_hip applied to +x
      // made perpendicular to the rest thigh, and it bends backwards: thigh x shin is along +that axis.
      const auto& R = f.poses[0].joints;
      const int hip = joint_index(f, "leg_l_hip"), knee = joint_index(f, "leg_l_knee"),
                ankle = joint_index(f, "leg_l_ankle");
      const Eigen::Vector3d rest_thigh = (R.row(knee) - R.row(hip)).normalized();
      for (std::size_t k = 1; k < f.poses.size(); ++k) {
        const auto& J = f.poses[k].joints;
        const Eigen::Vector3d thigh = (J.row(knee) - J.row(hip)).normalized(),
                              shin = (J.row(ankle) - J.row(knee)).normalized();
        const Eigen::Vector3d swing = rest_thigh.cross(thigh);
        const Eigen::Matrix3d R_hip =
            Eigen::AngleAxisd(std::atan2(swing.norm(), rest_thigh.dot(thigh)), swing.normalized())
                .toRotationMatrix();
        const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
        const Eigen::Vector3d axis = R_hip * (x - x.dot(rest_thigh) * rest_thigh).normalized();
        EXPECT_NEAR(thigh.cross(shin).normalized().dot(axis), 1.0, 1e-9) << "pose " << k;
      }
    }
  }
}

TEST(SyntheticFigure, RestPoseIsSymmetricAndFacesForward) {
  const SyntheticFigure& f = figure(4, 2);
  const auto& J = f.poses[0].joints;
  for (const std::string side : {"leg", "arm"})
    for (std::size_t j = 0; j < f.joint_names.size(); ++j) {
      const std::string& name = f.joint_names[j];
      if (name.rfind(side + "_l_", 0) != 0) continue;
      const int mirror = joint_index(f, side + "_r_" + name.substr(side.size() + 3));
      ASSERT_GE(mirror, 0) << name;
      EXPECT_NEAR(J(static_cast<Eigen::Index>(j), 0), -J(mirror, 0), 1e-12);
      EXPECT_GT(J(static_cast<Eigen::Index>(j), 0), 0.0);  // left is +x
      EXPECT_NEAR(J(static_cast<Eigen::Index>(j), 1), J(mirror, 1), 1e-12);
      EXPECT_NEAR(J(static_cast<Eigen::Index>(j), 2), J(mirror, 2), 1e-12);
    }
  const Eigen::Vector3d nose = f.poses[0].tips.row(0);
  EXPECT_EQ(nose.x(), 0.0);
  EXPECT_GT(nose.z(), 0.1);  // forward
  EXPECT_GT(nose.y(), 1.0);  // the highest point
  const Eigen::MatrixX3d& V = f.poses[0].mesh.V();
  EXPECT_NEAR(V.col(1).maxCoeff(), nose.y(), 0.05);
  EXPECT_NEAR(V.col(0).maxCoeff(), -V.col(0).minCoeff(), 0.05);
  // Height ~1: from the feet to the top of the head.
  EXPECT_GT(V.col(1).maxCoeff() - V.col(1).minCoeff(), 1.0);
  EXPECT_LT(V.col(1).maxCoeff() - V.col(1).minCoeff(), 1.4);
  // Tail version: the tail tip is behind on the symmetry plane.
  const SyntheticFigure& t = figure(3, 3);
  EXPECT_EQ(t.tip_names.back(), "tail_tip");
  EXPECT_NEAR(t.poses[0].tips(3, 0), 0.0, 1e-12);
  EXPECT_LT(t.poses[0].tips(3, 2), -0.4);
}

TEST(SyntheticFigure, VerticesOnTheImplicitSurfaceWithOutwardFaces) {
  for (const auto& [limbs, bones] : kConfigs) {
    const SyntheticFigure& f = figure(limbs, bones);
    for (int k = 0; k < static_cast<int>(f.poses.size()); ++k) {
      const Mesh& m = f.poses[static_cast<std::size_t>(k)].mesh;
      double worst = 0.0;
      for (int v = 0; v < m.num_vertices(); ++v)
        worst = std::max(worst, std::abs(f.signed_distance(k, m.V().row(v))));
      EXPECT_LT(worst, 1e-8);
      int inverted = 0;
      for (int t = 0; t < m.num_faces(); ++t) {
        const Eigen::Vector3d a = m.V().row(m.F()(t, 0)), b = m.V().row(m.F()(t, 1)),
                              c = m.V().row(m.F()(t, 2));
        inverted += (b - a).cross(c - a).dot(gradient(f, k, (a + b + c) / 3.0)) <= 0.0;
      }
      EXPECT_EQ(inverted, 0) << "limbs " << limbs << " bones " << bones << " pose " << k;
    }
  }
}

TEST(SyntheticFigure, TipsOnTheSurfaceJointsInside) {
  for (const auto& [limbs, bones] : kConfigs) {
    const SyntheticFigure& f = figure(limbs, bones);
    for (int k = 0; k < static_cast<int>(f.poses.size()); ++k) {
      const SyntheticPose& p = f.poses[static_cast<std::size_t>(k)];
      for (Eigen::Index t = 0; t < p.tips.rows(); ++t) {
        const Eigen::Vector3d tip = p.tips.row(t);
        EXPECT_NEAR(f.signed_distance(k, tip), 0.0, 1e-12) << f.tip_names[static_cast<std::size_t>(t)];
        const double d = (p.mesh.V().row(nearest_vertex(p.mesh, tip)) - tip.transpose()).norm();
        EXPECT_LT(d, 1.5 * p.cell_size) << f.tip_names[static_cast<std::size_t>(t)] << " pose " << k;
      }
      for (Eigen::Index j = 0; j < p.joints.rows(); ++j)
        EXPECT_LT(f.signed_distance(k, p.joints.row(j)), -0.04) << f.joint_names[static_cast<std::size_t>(j)];
    }
  }
}

TEST(SyntheticFigure, SourceVertexIsTheNose) {
  for (const auto& [limbs, bones] : kConfigs) {
    const SyntheticFigure& f = figure(limbs, bones);
    for (const SyntheticPose& p : f.poses) {
      const Eigen::Vector3d nose = p.tips.row(0);
      ASSERT_GE(p.source_vertex, 0);
      EXPECT_EQ(p.source_vertex, nearest_vertex(p.mesh, nose));
      EXPECT_LT((p.mesh.V().row(p.source_vertex) - nose.transpose()).norm(), 1.5 * p.cell_size);
    }
  }
}

TEST(SyntheticFigure, TriangleQuality) {
  double worst = 180.0;
  for (const auto& [limbs, bones] : kConfigs)
    for (const SyntheticPose& p : figure(limbs, bones).poses)
      worst = std::min(worst, min_angle_degrees(p.mesh));
  RecordProperty("min_angle_degrees", std::to_string(worst));
  std::cout << "[ quality  ] smallest triangle angle over all test figures: " << worst << " deg\n";
  EXPECT_GT(worst, 5.0);
}

TEST(SyntheticFigure, DeterministicAndPosesIndependentOfTheGrid) {
  SyntheticFigureOptions o = test_options(4, 2);
  o.num_poses = 3;
  o.cell_size = 0.045;  // not the cached figures' 0.05
  const SyntheticFigure a = synthetic_figure(o), b = synthetic_figure(o);
  for (std::size_t k = 0; k < a.poses.size(); ++k) {
    EXPECT_EQ(a.poses[k].joints, b.poses[k].joints);
    EXPECT_EQ(a.poses[k].mesh.V(), b.poses[k].mesh.V());
    EXPECT_EQ(a.poses[k].mesh.F(), b.poses[k].mesh.F());
  }
  // Same seed, other resolution: same skeleton poses (pose angles and grids use separate streams).
  const SyntheticFigure& fine = figure(4, 2);
  for (std::size_t k = 0; k < a.poses.size(); ++k) EXPECT_EQ(a.poses[k].joints, fine.poses[k].joints);
  o.seed = 2;
  const SyntheticFigure c = synthetic_figure(o);
  EXPECT_GT((c.poses[1].joints - a.poses[1].joints).norm(), 0.01);
  EXPECT_EQ(c.poses[0].joints, a.poses[0].joints);  // the rest pose does not depend on the seed
}

TEST(SyntheticFigure, DefaultFigureSizeAndTiming) {
  const auto start = std::chrono::steady_clock::now();
  const SyntheticFigure f = synthetic_figure();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(f.poses.size(), 4u);
  std::ostringstream line;
  for (const auto& p : f.poses) {
    EXPECT_GT(p.mesh.num_faces(), 4000);
    EXPECT_LT(p.mesh.num_faces(), 30000);
    EXPECT_EQ(p.mesh.report().euler_characteristic, 2);
    EXPECT_EQ(p.mesh.report().components, 1);
    line << p.mesh.num_vertices() << "v/" << p.mesh.num_faces() << "f ";
  }
  std::cout << "[ default  ] " << line.str() << "in " << seconds << " s (" << seconds / 4 << " s per pose)\n";
  RecordProperty("seconds_per_pose", std::to_string(seconds / 4));
}

TEST(SyntheticFigure, ReportsProgressAndOneLinePerPose) {
  std::vector<double> fractions;
  int info = 0;
  Reporter r;
  r.on_progress = [&](const std::string& stage, double x) {
    EXPECT_EQ(stage, "synth");
    fractions.push_back(x);
  };
  r.on_log = [&](LogLevel level, const std::string& m) {
    if (level == LogLevel::info) {
      ++info;
      EXPECT_NE(m.find("vertices"), std::string::npos);
    }
  };
  SyntheticFigureOptions o = test_options(2, 2);
  o.num_poses = 3;
  o.cell_size = 0.05;
  synthetic_figure(o, r);
  EXPECT_EQ(info, 3);
  ASSERT_FALSE(fractions.empty());
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
}

TEST(SyntheticFigure, InvalidOptionsThrow) {
  std::vector<SyntheticFigureOptions> bad(9);
  bad[0].num_limbs = 1;
  bad[1].num_limbs = 5;
  bad[2].bones_per_limb = 1;
  bad[3].bones_per_limb = 4;
  bad[4].num_poses = 0;
  bad[5].max_bend_degrees = -1.0;
  bad[6].cell_size = 0.0;
  bad[7].cell_jitter = 0.9;
  bad[8].cell_size = std::nan("");
  bad.emplace_back();
  bad.back().cell_size = 0.05;
  bad.back().cell_jitter = 0.3;  // the largest jittered cell would not resolve the neck
  for (const auto& o : bad) {
    std::string why;
    EXPECT_FALSE(o.is_valid(&why));
    EXPECT_FALSE(why.empty());
    EXPECT_THROW(synthetic_figure(o), InvalidInput);
  }
  EXPECT_TRUE(SyntheticFigureOptions().is_valid(nullptr));
  EXPECT_THROW(figure(2, 2).signed_distance(4, Eigen::Vector3d::Zero()), InvalidInput);
  EXPECT_THROW(figure(2, 2).signed_distance(-1, Eigen::Vector3d::Zero()), InvalidInput);
}

TEST(SyntheticFigure, WritesObjAndTruthJson) {
  const SyntheticFigure& f = figure(3, 3);
  const std::string dir = test::temp_directory("hskel-synth");
  const std::string out = (std::filesystem::path(dir) / "figure").string();  // created by the writer
  write_synthetic_figure(out, f);
  for (std::size_t k = 0; k < f.poses.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "pose_%02zu.obj", k);
    std::ifstream obj(std::filesystem::path(out) / name);
    ASSERT_TRUE(obj.good()) << name;
    int v = 0, faces = 0;
    std::string line;
    bool first_vertex_checked = false;
    while (std::getline(obj, line)) {
      if (line.rfind("v ", 0) == 0) {
        if (!first_vertex_checked) {  // 17 significant digits: the coordinates round-trip exactly
          std::istringstream in(line.substr(2));
          double x, y, z;
          in >> x >> y >> z;
          EXPECT_EQ(Eigen::Vector3d(x, y, z), Eigen::Vector3d(f.poses[k].mesh.V().row(0)));
          first_vertex_checked = true;
        }
        ++v;
      }
      faces += line.rfind("f ", 0) == 0;
    }
    EXPECT_EQ(v, f.poses[k].mesh.num_vertices());
    EXPECT_EQ(faces, f.poses[k].mesh.num_faces());
  }
  std::ifstream in(std::filesystem::path(out) / "skeleton_truth.json");
  ASSERT_TRUE(in.good());
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("format"), "hskel-synthetic-truth");
  EXPECT_EQ(j.at("version"), 1);
  ASSERT_EQ(j.at("joints").size(), f.joint_names.size());
  ASSERT_EQ(j.at("tips").size(), f.tip_names.size());
  ASSERT_EQ(j.at("poses").size(), f.poses.size());
  for (std::size_t q = 0; q < f.joint_names.size(); ++q) {
    const auto& joint = j.at("joints")[q];
    EXPECT_EQ(joint.at("name"), f.joint_names[q]);
    EXPECT_EQ(joint.at("parent"), f.parents[q]);
    ASSERT_EQ(joint.at("positions").size(), f.poses.size());
    for (std::size_t k = 0; k < f.poses.size(); ++k)
      for (int a = 0; a < 3; ++a)
        EXPECT_EQ(joint.at("positions")[k][static_cast<std::size_t>(a)].get<double>(),
                  f.poses[k].joints(static_cast<Eigen::Index>(q), a));
  }
  EXPECT_EQ(j.at("tips")[0].at("name"), "head_tip");
  for (std::size_t t = 0; t < f.tip_names.size(); ++t)
    for (std::size_t k = 0; k < f.poses.size(); ++k)
      for (int a = 0; a < 3; ++a)
        EXPECT_EQ(j.at("tips")[t].at("ends")[k][static_cast<std::size_t>(a)].get<double>(),
                  f.poses[k].ends(static_cast<Eigen::Index>(t), a));
  for (std::size_t k = 0; k < f.poses.size(); ++k) {
    const auto& p = j.at("poses")[k];
    char name[32];
    std::snprintf(name, sizeof name, "pose_%02zu.obj", k);
    EXPECT_EQ(p.at("file"), name);
    EXPECT_EQ(p.at("source_vertex"), f.poses[k].source_vertex);
    EXPECT_EQ(p.at("vertices"), f.poses[k].mesh.num_vertices());
    EXPECT_EQ(p.at("faces"), f.poses[k].mesh.num_faces());
  }
  std::filesystem::remove_all(dir);
}

TEST(SyntheticFigure, WriteFailureThrowsIoError) {
  const std::string dir = test::temp_directory("hskel-synth-fail");
  const std::filesystem::path file = std::filesystem::path(dir) / "not_a_directory";
  std::ofstream(file) << "x";
  EXPECT_THROW(write_synthetic_figure((file / "sub").string(), figure(2, 2)), IoError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hskel
