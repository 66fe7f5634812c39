// Stage 6f of the extraction: the paper's angle filter (paper §3.5): a valence-2 joint whose bones make an
// angle above the threshold in every pose is no joint (a muscle's bulge, not a bend). The straightest such
// joint (or symmetric group of joints: a group goes only when every member is straight) is dropped, then the
// angles are measured again, until none is left above the threshold.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "assemble_joints.h"
#include "hskel/core/reporter.h"

namespace hskel {

// Marks the dropped joints removed and hangs their children from their parents.
void angle_filter(std::vector<JointSpec>& joints, int num_poses, double threshold_degrees,
                  const Reporter& reporter);

// The joints left, numbered in order: names ("root", "joint_0", "tip_3"...), parents, and positions per pose.
struct NumberedJoints {
  std::vector<ExtractedJoint> joints;
  std::vector<Eigen::MatrixX3d> positions;  // per pose, #J by 3
  std::vector<int> index;                   // per spec, its joint index, or -1 when removed
};
NumberedJoints number_joints(const std::vector<JointSpec>& joints, int num_poses);

}  // namespace hskel
