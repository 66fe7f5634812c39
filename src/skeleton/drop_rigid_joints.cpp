#include "drop_rigid_joints.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "chain_paths.h"
#include "hskel/core/error.h"

namespace hskel {
namespace {

void check(const std::vector<int>& joints, const std::vector<std::vector<Eigen::Vector3d>>& paths,
           int poses) {
  detail::check_chain("drop_rigid_joints", "joints", joints, paths,
                      paths.empty() ? 0 : static_cast<int>(paths[0].size()), poses);
}

// The principal axis of path[lo..hi] (the covariance's leading eigenvector), oriented from path[lo] to
// path[hi].
Eigen::Vector3d principal_axis(const std::vector<Eigen::Vector3d>& path, int lo, int hi) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(detail::scatter(path, lo, hi));
  Eigen::Vector3d axis = eig.eigenvectors().col(2);  // eigenvalues ascending
  if (axis.dot(path[hi] - path[lo]) < 0.0) axis = -axis;
  return axis;
}

double bend_change_unchecked(const std::vector<int>& joints, size_t i,
                             const std::vector<std::vector<Eigen::Vector3d>>& paths, int poses) {
  const int S = static_cast<int>(paths[0].size());
  const int lo = i == 0 ? 0 : joints[i - 1], at = joints[i],
            hi = i + 1 == joints.size() ? S - 1 : joints[i + 1];
  if (at - lo < 2 || hi - at < 2) return std::numeric_limits<double>::infinity();
  double change = 0.0;
  for (size_t b = 0; b < paths.size(); b += static_cast<size_t>(poses)) {
    double least = 180.0, most = 0.0;
    for (int k = 0; k < poses; ++k) {
      const auto& path = paths[b + static_cast<size_t>(k)];
      const double c = principal_axis(path, lo, at).dot(principal_axis(path, at, hi));
      const double bend = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
      least = std::min(least, bend), most = std::max(most, bend);
    }
    change = std::max(change, most - least);
  }
  return change;
}

}  // namespace

double bend_change_degrees(const std::vector<int>& joints, size_t i,
                           const std::vector<std::vector<Eigen::Vector3d>>& paths, int poses) {
  check(joints, paths, poses);
  if (i >= joints.size())
    throw InvalidInput("bend_change_degrees: joint " + std::to_string(i) + " of " +
                       std::to_string(joints.size()));
  return bend_change_unchecked(joints, i, paths, poses);
}

RigidJointDrop drop_rigid_joints(const std::vector<int>& joints,
                                 const std::vector<std::vector<Eigen::Vector3d>>& paths, int poses,
                                 double min_bend_degrees) {
  check(joints, paths, poses);
  if (!(min_bend_degrees >= 0.0 && min_bend_degrees <= 180.0))
    throw InvalidInput("drop_rigid_joints: min_bend_degrees must be in [0, 180]");
  RigidJointDrop out;
  std::vector<int>& kept = out.kept;
  kept = joints;
  while (!kept.empty()) {  // check() threw if there are joints but no paths
    size_t least = 0;
    double change = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < kept.size(); ++i) {
      const double c = bend_change_unchecked(kept, i, paths, poses);
      if (c < change) change = c, least = i;
    }
    if (!(change < min_bend_degrees)) break;
    out.dropped.push_back(kept[least]);
    out.bend_changes.push_back(change);
    kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(least));
  }
  return out;
}

}  // namespace hskel
