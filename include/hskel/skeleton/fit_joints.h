// Joint refinement (SPEC stage 7, paper §3.6). Joints J_j^k (joint j, pose k) of a bone tree are moved to
//   minimise  sum_k sum_i ( d(c_i^k, J^k) - l_i )^2  +  lambda sum_{j,k} |J_j^k - Jhat_j^k|^2   over J and l
// subject to equal bone lengths in every pose, where d(c, J) is the mean distance from the points of
// isocurve c to its bone, l_i a free level per isocurve and Jhat is the Reeb-graph initialisation. (The paper sums
// distances to the nearest bone; here each isocurve is tied to the bone it was cut from, which makes the objective
// smooth; the mean instead of the sum makes lambda independent of the sampling density.) The SPEC's data term
// measures every pose's change against pose 0; at the optimum l_i is the mean over the poses, so this one measures
// it against the mean and no pose is the hub whose noise every other pose follows. Measured, mean over three
// remeshing seeds of the benchmark's triangulation invariance: all ten shared sets better, 0.0086 -> 0.0084 of the
// diagonal (cat 0.0104 -> 0.0099, lion 0.0144 -> 0.0141), CD-J2J against ground truth unchanged.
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
  // Weight of the term keeping joints near the Reeb-graph initialisation, relative to the data term
  // (both in squared lengths). The data term barely resists a chain drifting sideways in every pose alike (a
  // horse's neck drifted 0.09 off the midplane at 0.1); measured with junction_reach: 0.1 -> 1 lowers the
  // triangulation invariance of the shared sets by 0.1-0.7% of the diagonal and the synthetic figure's mean
  // joint error 0.0085 -> 0.0073. The data term also carries each triangulation's noise: the joints before this
  // stage were nearer their remeshings' than after it (the benchmark's seed 1, CD-J2J between the poses as given and
  // remeshed: the cat 0.0077 before, 0.0089 after; the cheburashka's seed 15 0.0102 / 0.0108). Measured, 1 -> 10
  // over the benchmark's seeds 1-15: the mean invariance of the ten shared sets 0.00608 -> 0.00601 (the cat 0.0086 ->
  // 0.0083, the cheburashka 0.0078 -> 0.0074, no set worse by more than 0.0001), CD-J2J to the truth within 0.0001 on
  // every scored set; at --edge-jitter 0.3 (seeds 1-4) 0.0069 -> 0.0068, 8 -> 7 of 40 runs over 1%. 100 gives the
  // same means (0.00602) with one more run over 1%.
  double lambda = 10.0;
  int max_iterations = 100;
  // Stop when an iteration lowers the cost by less than this fraction (Ceres function_tolerance).
  double function_tolerance = 1e-4;
  // Curves are subsampled to at most this many points per pose, and to at most this many curves per bone
  // (evenly along the bone), which bounds the cost whatever the number of levels.
  int max_points_per_curve = 10;
  int max_curves_per_bone = 12;
  int num_threads = 2;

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
