#include "hskel/rig/bone_transforms.h"

#include <cmath>

#include "hskel/core/error.h"
#include "hskel/rig/reroot_skeleton.h"

namespace hskel {
namespace {

// The rotation about unit axis n by the angle that best turns the points a (already swung) onto b, both relative to
// points on the axis: the 2-D Procrustes of their components perpendicular to n.
Eigen::Matrix3d twist(const Eigen::Vector3d& n, const Eigen::MatrixX3d& a, const Eigen::MatrixX3d& b,
                      const Eigen::VectorXd& w) {
  double s = 0.0, c = 0.0;
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    const Eigen::Vector3d ai = a.row(i).transpose() - n * n.dot(a.row(i).transpose());
    const Eigen::Vector3d bi = b.row(i).transpose() - n * n.dot(b.row(i).transpose());
    s += w[i] * n.dot(ai.cross(bi));
    c += w[i] * ai.dot(bi);
  }
  if (s == 0.0 && c == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(std::atan2(s, c), n).toRotationMatrix();
}

}  // namespace

std::vector<int> rig_bones(const RigSkeleton& s) {
  std::vector<int> out;
  for (int j = 0; j < s.num_joints(); ++j)
    if (s.parent[j] >= 0) out.push_back(j);
  return out;
}

std::vector<RigidTransform> bone_transforms(const RigSkeleton& s, const std::vector<int>& bones, int reference,
                                            int pose, const std::vector<InfluencePoints>& points) {
  if (points.size() != bones.size()) throw InvalidInput("bone_transforms: one point set per bone is needed");
  if (reference < 0 || reference >= s.num_poses() || pose < 0 || pose >= s.num_poses())
    throw InvalidInput("bone_transforms: pose out of range");
  const Eigen::MatrixX3d &P0 = s.joints[reference], &Pk = s.joints[pose];
  std::vector<RigidTransform> out(bones.size());
  for (size_t b = 0; b < bones.size(); ++b) {
    const int c = bones[b], p = s.parent[c];
    if (p < 0) throw InvalidInput("bone_transforms: joint " + std::to_string(c) + " is the root, no bone's end");
    const InfluencePoints& pts = points[b];
    if (pts.reference.rows() != pts.target.rows() || pts.weight.size() != pts.reference.rows())
      throw InvalidInput("bone_transforms: a bone's points have mismatched sizes");
    const Eigen::Vector3d J0 = P0.row(p).transpose(), Jk = Pk.row(p).transpose();
    const Eigen::Vector3d u = P0.row(c).transpose() - J0, v = Pk.row(c).transpose() - Jk;
    const Eigen::Matrix3d swing = u.norm() > 0.0 && v.norm() > 0.0
                                      ? Eigen::Quaterniond::FromTwoVectors(u, v).toRotationMatrix()
                                      : Eigen::Matrix3d::Identity();
    const Eigen::MatrixX3d a = (pts.reference.rowwise() - J0.transpose()) * swing.transpose();
    const Eigen::MatrixX3d t = pts.target.rowwise() - Jk.transpose();
    out[b].R = v.norm() > 0.0 ? Eigen::Matrix3d(twist(v.normalized(), a, t, pts.weight) * swing) : swing;
    out[b].t = Jk - out[b].R * J0;
  }
  return out;
}

std::vector<std::vector<JointPose>> pose_parameters(const RigSkeleton& s, const std::vector<int>& bones,
                                                    const std::vector<std::vector<RigidTransform>>& transforms,
                                                    int reference) {
  const int J = s.num_joints();
  std::vector<int> of(J, -1);  // the bone ending at each joint
  for (size_t b = 0; b < bones.size(); ++b) of[bones[b]] = static_cast<int>(b);
  const std::vector<int> order = breadth_first_order(s);
  std::vector<std::vector<JointPose>> out(transforms.size(), std::vector<JointPose>(J));
  for (size_t k = 0; k < transforms.size(); ++k) {
    std::vector<Eigen::Matrix3d> global(J, Eigen::Matrix3d::Identity());
    for (int j : order) {
      const int p = s.parent[j];
      if (of[j] >= 0) global[j] = transforms[k][of[j]].R;
      const Eigen::Matrix3d parent = p >= 0 ? global[p] : Eigen::Matrix3d::Identity();
      JointPose& jp = out[k][j];
      jp.local_rotation = Eigen::Quaterniond(parent.transpose() * global[j]).normalized();
      jp.euler_xyz_degrees = jp.local_rotation.toRotationMatrix().eulerAngles(0, 1, 2) * (180.0 / M_PI);
      if (p >= 0) {
        const Eigen::Vector3d ref = s.joints[reference].row(j) - s.joints[reference].row(p);
        const Eigen::Vector3d now = s.joints[k].row(j) - s.joints[k].row(p);
        jp.offset_residual = ref.norm() > 0.0 ? (now - parent * ref).norm() / ref.norm() : 0.0;
      }
    }
  }
  return out;
}

}  // namespace hskel
