// Skeleton accuracy metrics (issue 4 item 2), as in RigNet (Xu et al. 2020):
//   CD-J2J  symmetric Chamfer distance between two joint sets: the mean of (mean over A of the distance to
//           the nearest joint of B) and (the same from B to A);
//   CD-J2B  the same from the joints of each skeleton to the bone segments of the other;
//   CD-B2B  the same between bone segments, each bone sampled every `bone_sample_step`;
// joint precision / recall under a one-to-one (Hungarian) matching accepted within a tolerance.
// Distances are absolute; callers divide by the bounding-box diagonal of the shape to normalise.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "hskel/mesh/closest_point.h"  // point_segment_distance

namespace hskel {

struct Skeleton {
  Eigen::MatrixX3d joints;                 // #J by 3
  std::vector<std::pair<int, int>> bones;  // (parent, child) joint indices
};

// Builds the bone list from a parent array (-1 = root).
Skeleton skeleton_from_parents(const Eigen::MatrixX3d& joints, const std::vector<int>& parent);

// The mean over the joints of `from` of the distance to the nearest joint of `to`: one direction of CD-J2J.
// Against a truth rig, truth -> predicted is high where a rig joint has none of ours near it, predicted ->
// truth where we have joints the rig has none near (a limb it leaves out). Throws InvalidInput on an empty set.
double mean_nearest_joint_distance(const Eigen::MatrixX3d& from, const Eigen::MatrixX3d& to);
double chamfer_joint_to_joint(const Eigen::MatrixX3d& A, const Eigen::MatrixX3d& B);
double chamfer_joint_to_bone(const Skeleton& A, const Skeleton& B);
double chamfer_bone_to_bone(const Skeleton& A, const Skeleton& B, double bone_sample_step);

struct JointMatching {
  std::vector<std::pair<int, int>> pairs;  // (predicted, truth) accepted pairs
  double precision = 0.0;                  // accepted / #predicted
  double recall = 0.0;                     // accepted / #truth
  double mean_error = 0.0;                 // mean distance of the accepted pairs
};

// One-to-one matching minimising the total distance; a pair counts when its distance is <= tolerance.
JointMatching match_joints(const Eigen::MatrixX3d& predicted, const Eigen::MatrixX3d& truth, double tolerance);

}  // namespace hskel

namespace hskel {

struct SkeletonScore {
  // Means over the poses, each distance divided by that pose's bounding-box diagonal.
  double cd_j2j = 0.0, cd_j2b = 0.0, cd_b2b = 0.0;
  // CD-J2J's two directions (cd_j2j is their mean): truth -> predicted and predicted -> truth.
  double j2j_truth_to_predicted = 0.0, j2j_predicted_to_truth = 0.0;
  double precision = 0.0, recall = 0.0;  // Hungarian matching within `tolerance` x diagonal
  double matched_error = 0.0;            // mean distance of the matched pairs / diagonal
  int poses = 0;
};

// Scores predicted skeletons against the truth, pose by pose. predicted, truth and diagonal have one entry
// per pose. Throws InvalidInput on size mismatch.
SkeletonScore score_skeletons(const std::vector<Skeleton>& predicted, const std::vector<Skeleton>& truth,
                              const std::vector<double>& diagonal, double tolerance = 0.05);

}  // namespace hskel
