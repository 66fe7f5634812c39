// Linear blend skinning: a reference vertex x goes to sum_i w_i T_i x in a pose, T_i its influences' transforms there.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hskel/rig/rig.h"

namespace hskel {

// V: #V by 3 reference positions; transforms: per influence. Throws InvalidInput for mismatched sizes or an influence
// index out of range.
Eigen::MatrixX3d linear_blend_skinning(const Eigen::MatrixX3d& V, const SkinWeights& weights,
                                       const std::vector<RigidTransform>& transforms);

// Per-vertex distance between skinned positions and their targets, over `diagonal`: its root mean square and its
// largest value.
struct ReconstructionError {
  double rmse = 0.0;
  double max = 0.0;
};
ReconstructionError reconstruction_error(const Eigen::MatrixX3d& skinned, const Eigen::MatrixX3d& target,
                                         double diagonal);

}  // namespace hskel
