// Ground-truth rigs in libigl formats (issue 4 item 1a), as in ../shared/data/hyperspectral-skinning-gt:
//   TGF   joint lines "id x y z ...", a "#", bone lines "i j ..." (1-based joint ids), a "#" (libigl readTGF)
//   Tmat  (4 x #bones) by 3 text matrix: per bone a 4 x 3 affine block in the row-vector convention, so a
//         rest point p maps to [p, 1] * T_b
//   DMAT  libigl ASCII: "cols rows" then the values column-major; here #V x #bones LBS weights
// The posed position of joint j is [J_j, 1] * T_b for any bone b touching j (forward-kinematics consistent).
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "hskel/eval/skeleton_metrics.h"

namespace hskel {

using BoneTransform = Eigen::Matrix<double, 4, 3>;

// Throws IoError naming the file for a missing, empty or malformed file.
Skeleton read_tgf(const std::string& path);
std::vector<BoneTransform> read_tmat(const std::string& path);
Eigen::MatrixXd read_dmat(const std::string& path);

// Joint positions of `rest` posed by per-bone transforms (one per bone of rest, in its order). Throws
// InvalidInput when the counts differ or a joint touches no bone.
Eigen::MatrixX3d posed_joints(const Skeleton& rest, const std::vector<BoneTransform>& transforms);

}  // namespace hskel
