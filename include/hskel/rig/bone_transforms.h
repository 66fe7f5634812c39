// Per-pose rigid transforms of a rig's bones (issue 35 item 1), and the paper's §4.2 pose parameters.
//
// Bone b, from joint p to joint c, has in pose k the rigid transform that takes p's reference position to its pose
// position and turns the reference bone onto the pose's bone (so it takes c there too: bone lengths are equal in every
// pose). The joints do not fix the twist about the bone's axis, so it is fitted to the surface near the bone: the
// shortest arc turning the reference bone onto the pose's, then the rotation about the pose's bone that best aligns
// the bone's points (reference positions and their corresponding points on the pose): a closed-form 2-D Procrustes.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hskel/rig/rig.h"

namespace hskel {

// The points that tie one bone's twist to the surface in one pose.
struct InfluencePoints {
  Eigen::MatrixX3d reference;  // on the reference mesh
  Eigen::MatrixX3d target;     // where they should go in the pose
  Eigen::VectorXd weight;      // >= 0
};

// The bones of a skeleton, as their child joints: every joint but the root, in index order.
std::vector<int> rig_bones(const RigSkeleton& skeleton);

// The transform of every bone from pose `reference` to pose `pose`. points: per bone (may be empty: no twist).
// Throws InvalidInput for mismatched sizes.
std::vector<RigidTransform> bone_transforms(const RigSkeleton& skeleton, const std::vector<int>& bones, int reference,
                                            int pose, const std::vector<InfluencePoints>& points);

// The §4.2 parameters of every joint in every pose from the bones' transforms (transforms[pose][bone]).
std::vector<std::vector<JointPose>> pose_parameters(const RigSkeleton& skeleton, const std::vector<int>& bones,
                                                    const std::vector<std::vector<RigidTransform>>& transforms,
                                                    int reference);

}  // namespace hskel
