// Stage 7 of the extraction: refinement with equal bone lengths in every pose (paper §3.6, fit_joints.h).
// Every corresponding curve of a branch belongs to the bone whose joints bracket it along the branch; its
// points, evenly resampled by arc length (so that the fit's mean distance of a curve to its bone is the
// curve's line integral, not a mean over its crossings, which crowd where the triangles are small), tie the
// bone to the surface in every pose. Without refinement the joints stay where stage 6 put them and a bone's
// length is its mean over the poses.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "angle_filter.h"
#include "correspond_isocurves.h"
#include "hskel/skeleton/fit_joints.h"

namespace hskel {

struct RefinedJoints {
  std::vector<Eigen::MatrixX3d> positions;  // per pose, #J by 3
  Eigen::VectorXd bone_length;              // per joint: its bone to its parent (0 for the root)
  double bone_length_spread = 0.0;          // max over bones of (max - min) / mean across poses
  FitJointsResult fit;                      // empty without refinement
};

// threads: for the optimiser (0: all cores).
RefinedJoints refine_joints(const std::vector<JointSpec>& layout, const NumberedJoints& joints,
                            const Correspondence& corr, const ExtractOptions::Refine& options, int threads);

}  // namespace hskel
