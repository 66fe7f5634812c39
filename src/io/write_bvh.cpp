#include "hskel/io/write_bvh.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "atomic_file.h"
#include "hskel/core/error.h"
#include "hskel/io/rig_export.h"
#include "hskel/rig/reroot_skeleton.h"

namespace hskel {

bool BvhOptions::is_valid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(frames_per_second > 0.0 && std::isfinite(frames_per_second)))
    return fail("frames_per_second must be positive");
  if (!(end_site > 0.0 && std::isfinite(end_site))) return fail("end_site must be positive");
  if (!(junction_rotation_pull >= 0.0 && std::isfinite(junction_rotation_pull)))
    return fail("junction_rotation_pull must be >= 0");
  return true;
}

namespace {

// The rotation R maximising trace(R^T M) (a proper rotation: the SVD's smallest direction flips when needed).
Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& M) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0) D(2, 2) = -1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

std::string number(double x) {
  char s[40];
  std::snprintf(s, sizeof s, "%.10g", std::abs(x) < 1e-300 ? 0.0 : x);
  return s;
}

std::string triple(const Eigen::Vector3d& v) {
  return number(v.x()) + " " + number(v.y()) + " " + number(v.z());
}

}  // namespace

Eigen::Vector3d euler_zxy_degrees(const Eigen::Matrix3d& R) {
  // R = Rz Rx Ry: its last row is (-cos x sin y, sin x, cos x cos y), its second column (-sin z cos x, cos z
  // cos x, .).
  const double sx = std::clamp(R(2, 1), -1.0, 1.0);
  const double x = std::asin(sx);
  double y, z;
  if (std::abs(sx) < 1.0 - 1e-12) {
    y = std::atan2(-R(2, 0), R(2, 2));
    z = std::atan2(-R(0, 1), R(1, 1));
  } else {  // gimbal lock: only z + y (or z - y) is defined; y = 0
    y = 0.0;
    z = std::atan2(R(1, 0), R(0, 0));
  }
  return Eigen::Vector3d(z, x, y) * (180.0 / M_PI);
}

BvhMotion bvh_motion(const Rig& rig, const BvhOptions& options) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("BVH export options: " + why);
  check_exportable_rig(rig);
  const RigSkeleton& s = rig.skeleton;
  const int J = s.num_joints(), N = s.num_poses();
  const auto children = s.children();
  const std::vector<int> of = bone_of_joint(rig);
  const Eigen::MatrixX3d& J0 = s.joints[rig.reference];
  BvhMotion m;
  for (int k = 0; k < N; ++k) {
    const Eigen::MatrixX3d& Jk = s.joints[k];
    std::vector<Eigen::Matrix3d> R(J, Eigen::Matrix3d::Identity());
    for (int j = 0; j < J; ++j) {
      const auto& ch = children[j];
      if (ch.empty()) {
        if (of[j] >= 0) R[j] = rig.transforms[k][of[j]].R;
      } else if (ch.size() == 1) {
        R[j] = rig.transforms[k][of[ch[0]]].R;
      } else {
        // Kabsch: max trace(R^T sum b a^T) over the outgoing bones (a rest, b pose), plus the pull towards
        // each bone's rotation weighted by its squared length (the same units).
        Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
        for (int c : ch) {
          const Eigen::Vector3d a = J0.row(c) - J0.row(j), b = Jk.row(c) - Jk.row(j);
          M += b * a.transpose() +
               options.junction_rotation_pull * a.squaredNorm() * rig.transforms[k][of[c]].R;
        }
        R[j] = nearest_rotation(M);
      }
    }
    Eigen::MatrixX3d P(J, 3);
    for (int j : breadth_first_order(s)) {
      const int p = s.parent[j];
      P.row(j) =
          p < 0 ? Jk.row(j)
                : Eigen::RowVector3d(P.row(p) + (R[p] * (J0.row(j) - J0.row(p)).transpose()).transpose());
    }
    m.rotation.push_back(R);
    m.joints.push_back(P);
  }
  return m;
}

std::vector<double> bvh_joint_deviation(const Rig& rig, const BvhMotion& motion, double diagonal) {
  if (motion.joints.size() != rig.skeleton.joints.size())
    throw InvalidInput("bvh_joint_deviation: the motion has not one set of joints per pose of the rig");
  std::vector<double> out;
  for (size_t k = 0; k < motion.joints.size(); ++k)
    out.push_back((motion.joints[k] - rig.skeleton.joints[k]).rowwise().norm().maxCoeff() / diagonal);
  return out;
}

void write_bvh(const std::string& path, const Rig& rig, const BvhOptions& options) {
  const BvhMotion m = bvh_motion(rig, options);
  const RigSkeleton& s = rig.skeleton;
  const auto children = s.children();
  const std::vector<std::string> names = token_names(s.names);
  const Eigen::MatrixX3d& J0 = s.joints[rig.reference];
  std::string text = "HIERARCHY\n";
  std::vector<int> order;  // depth first, the order of the channels in a frame
  // An explicit stack of (joint, depth, next child) keeps deep chains off the call stack.
  struct Open {
    int joint, depth;
    size_t next;
  };
  std::vector<Open> stack{{rig.root, 0, 0}};
  auto indent = [](int d) { return std::string(2 * d, ' '); };
  auto open = [&](int j, int d) {
    const int p = s.parent[j];
    const Eigen::Vector3d off = p < 0 ? Eigen::Vector3d(J0.row(j)) : Eigen::Vector3d(J0.row(j) - J0.row(p));
    text += indent(d) + (p < 0 ? "ROOT " : "JOINT ") + names[j] + "\n" + indent(d) + "{\n";
    text += indent(d + 1) + "OFFSET " + triple(off) + "\n";
    text +=
        indent(d + 1) + (p < 0 ? "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                               : "CHANNELS 3 Zrotation Xrotation Yrotation\n");
    if (children[j].empty()) {
      const Eigen::Vector3d tip = options.end_site * (p < 0 ? Eigen::Vector3d(0.0, 1.0, 0.0) : off);
      text += indent(d + 1) + "End Site\n" + indent(d + 1) + "{\n" + indent(d + 2) + "OFFSET " + triple(tip) +
              "\n" + indent(d + 1) + "}\n";
    }
    order.push_back(j);
  };
  open(rig.root, 0);
  while (!stack.empty()) {
    Open& top = stack.back();
    if (top.next < children[top.joint].size()) {
      const int c = children[top.joint][top.next++];
      const int d = top.depth + 1;
      open(c, d);
      stack.push_back({c, d, 0});
    } else {
      text += indent(top.depth) + "}\n";
      stack.pop_back();
    }
  }
  char line[64];
  std::snprintf(line, sizeof line, "MOTION\nFrames: %d\nFrame Time: %.10g\n", s.num_poses(),
                1.0 / options.frames_per_second);
  text += line;
  for (int k = 0; k < s.num_poses(); ++k) {
    std::string frame;
    for (int j : order) {
      const int p = s.parent[j];
      if (p < 0) frame += triple(s.joints[k].row(j).transpose()) + " ";
      const Eigen::Matrix3d local =
          p < 0 ? m.rotation[k][j] : Eigen::Matrix3d(m.rotation[k][p].transpose() * m.rotation[k][j]);
      frame += triple(euler_zxy_degrees(local)) + " ";
    }
    frame.back() = '\n';
    text += frame;
  }
  io_detail::write_file_atomically(path, text);
}

}  // namespace hskel
