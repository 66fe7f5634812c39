// Joint refinement (SPEC stage 7, paper §3.6). Joints J_j^k (joint j, pose k) of a bone tree are moved to
//   minimise  sum_k sum_i ( d(c_i^k, J^k) - l_i )^2  +  lambda sum_{j,k} |J_j^k - Jhat_j^k|^2   over J and l
// subject to equal bone lengths in every pose, where d(c, J) is the mean distance from the points of
// isocurve c to its bone, l_i a free level per isocurve and Jhat is the Reeb-graph initialisation. (The paper sums
// distances to the nearest bone; here each isocurve is tied to the bone it was cut from, which makes the objective
// smooth; the mean instead of the sum makes lambda independent of the sampling density.) The SPEC's data term
// measures every pose's change against pose 0; at the optimum l_i is the mean over the poses, so this one measures
// it against the mean and no pose is the hub whose noise every other pose follows (measured:
// docs/tuning-log.md).
// The constraint holds exactly by construction: per pose a root position and a unit direction per bone
// (Ceres SphereManifold), bone lengths shared by all poses, joints by forward kinematics.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hskel {

struct FitJointsInput {
  // Parent joint per joint, -1 for the single root; parents must come before children is NOT required.
  std::vector<int> parent;
  // Per pose, #J by 3 initial joint positions (Jhat). All poses have the same joints.
  std::vector<Eigen::MatrixX3d> initial;
  // Corresponding isocurves: the child joint of the bone the curve belongs to, and its points per pose.
  struct Curve {
    int bone = -1;                          // child joint index of the bone (its parent is parent[bone])
    std::vector<Eigen::MatrixX3d> points;   // one #P_k by 3 point set per pose (P_k may differ per pose)
  };
  std::vector<Curve> curves;
};

struct FitJointsOptions {
  // Weight of the term keeping joints near the Reeb-graph initialisation, relative to the data term (both in
  // squared lengths) [paper §3.6]. The data term barely resists a chain drifting sideways in every pose
  // alike, and it carries each triangulation's noise (docs/tuning-log.md). 0: the data term alone.
  double lambda = 10.0;
  int max_iterations = 100;  // Ceres iterations at most [hskel]
  // Stop when an iteration lowers the cost by less than this fraction (Ceres function_tolerance) [hskel].
  double function_tolerance = 1e-4;
  // Curves are subsampled to at most this many points per pose, and to at most this many curves per bone
  // (evenly along the bone), which bounds the cost whatever the number of levels [hskel].
  int max_points_per_curve = 10;
  int max_curves_per_bone = 12;
  int num_threads = 2;  // threads of the Ceres solve [hskel]

  bool is_valid(std::string* why) const;
};

struct FitJointsResult {
  std::vector<Eigen::MatrixX3d> joints;  // per pose #J by 3
  Eigen::VectorXd bone_length;           // per joint: length of the bone to its parent (0 for the root)
  // The largest relative spread of a bone's length across poses ((max - min) / mean): ~1e-16 by construction.
  double max_relative_length_spread = 0.0;
  // Solver report (non-convergence is reported here, not thrown).
  double initial_cost = 0.0, final_cost = 0.0;
  int iterations = 0;
  bool converged = false;
  std::string solver_message;
};

// Throws InvalidInput when the tree, the pose count or the curves are inconsistent.
FitJointsResult fit_joints(const FitJointsInput& input, const FitJointsOptions& options = {});

}  // namespace hskel
