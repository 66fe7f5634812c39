// Internal: what place_at_kinks, worst_exiting_bone and drop_rigid_joints share about a branch's chain of joints
// on its centre paths (one point per position along the branch, in every pose of every symmetric branch).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hskel/core/error.h"

namespace hskel::detail {

// Throws InvalidInput, its message starting with `who`, unless every path has `positions` points, the paths are
// whole branches of `poses` (at least 1) consecutive paths and `joints` (named `joints_name` in the
// message) are increasing positions.
inline void check_chain(const std::string& who, const std::string& joints_name,
                        const std::vector<int>& joints, const std::vector<std::vector<Eigen::Vector3d>>& paths,
                        int positions, int poses) {
  if (poses < 1 || paths.size() % static_cast<size_t>(poses) != 0)
    throw InvalidInput(who + ": " + std::to_string(paths.size()) + " paths are not whole branches of " +
                       std::to_string(poses) + " poses");
  for (const auto& path : paths)
    if (static_cast<int>(path.size()) != positions)
      throw InvalidInput(who + ": a path has not one point per position");
  for (size_t j = 0; j < joints.size(); ++j)
    if (joints[j] < 0 || joints[j] >= positions || (j > 0 && joints[j] <= joints[j - 1]))
      throw InvalidInput(who + ": " + joints_name + " must be increasing positions along the branch");
}

// The scatter matrix of path[from..to] about its mean: its eigenvectors are the stretch's principal axes, its two
// smaller eigenvalues the squared distances off its least-squares line. Requires 0 <= from <= to < path size.
inline Eigen::Matrix3d scatter(const std::vector<Eigen::Vector3d>& path, int from, int to) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int q = from; q <= to; ++q) mean += path[q];
  mean /= static_cast<double>(to - from + 1);
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (int q = from; q <= to; ++q) C += (path[q] - mean) * (path[q] - mean).transpose();
  return C;
}

}  // namespace hskel::detail
