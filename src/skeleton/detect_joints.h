// Stage 6b of the extraction: joint detection, the paper's local maxima of the score along each branch (paper
// §3.5, SPEC stage 6 "Joints from D(i)"). Symmetric branches (one symmetry class) share their joints: their
// scores are combined (the largest at each level they all have) and their maxima are found once, on a
// BranchChain that the placement passes (placement_passes.h) then work on.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "branch_profiles.h"

namespace hskel {

// A branch, or the symmetric branches that share their joints, as the joint stages see it: positions are the
// levels (uniform indices) that every member has, in order from the branch's root end.
struct BranchChain {
  std::vector<int> members;                         // branches; members[0] names the chain in messages
  bool limb = false;                                // cut by limb sections
  std::vector<int> levels;                          // uniform index of each position
  std::vector<double> score;                        // the members' largest score at each position
  std::vector<double> arc;                          // members[0]'s arc length / sqrt(area)
  std::vector<bool> allowed;                        // outside every member's end margins
  std::vector<double> radius;                       // members[0]'s local radius on the reference
  std::vector<std::vector<Eigen::Vector3d>> paths;  // per member and pose (member-major), the centres
  std::vector<int> joints;                          // the chain's joints: positions, increasing
};

// One chain per branch without a symmetry class, and per symmetry class, in branch order; joints empty.
std::vector<BranchChain> branch_chains(const PipelinePoses& poses, const Correspondence& corr,
                                       const std::vector<BranchProfile>& profiles);

// Local maxima of the score at allowed positions, at least `threshold` and positive, each the largest (ties:
// the first) within +-suppression of arc length: the paper's joint candidates.
std::vector<int> local_maxima(const std::vector<double>& score, const std::vector<double>& arc,
                              const std::vector<bool>& allowed, double suppression, double threshold);

}  // namespace hskel
