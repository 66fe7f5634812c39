// Skinning weights fitted to the example poses (Dem Bones' weight step, Le & Deng 2012, with the rig's transforms held
// fixed; beyond the paper). Per vertex x with its corresponding points y_k on the poses:
//   minimise  (1/K) sum_k |sum_i w_i T_ki x - y_k|^2 / d^2  +  lambda |w - w_heat|^2
//   subject to  w >= 0,  sum w = 1,  at most max_influences non-zero,
// d the bounding-box diagonal (so that lambda has no unit), over the vertex's candidate influences: its bone-heat
// influences and their neighbours along the skeleton. Solved exactly on the candidates (simplex_least_squares.h); when
// more than max_influences are non-zero, the largest are kept and the problem solved again on them.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hskel/rig/rig.h"

namespace hskel {

struct FitSkinWeightsOptions {
  double lambda = 1e-3;    // pull towards the bone-heat weights (see above) [hskel]; 0: the examples alone
  int neighbourhood = 1;   // candidates reach this many steps along the skeleton from the heat influences [hskel]
  int max_influences = 4;  // 1..4
  int threads = 0;         // 0: all cores
};

// V: #V by 3 reference positions. transforms[k][i], targets[k] (#V by 3): the poses fitted. prior: the bone-heat
// weights. adjacency: per influence, its neighbouring influences along the skeleton. Throws InvalidInput for
// mismatched sizes or invalid options.
SkinWeights fit_skin_weights(const Eigen::MatrixX3d& V, const std::vector<std::vector<RigidTransform>>& transforms,
                             const std::vector<Eigen::MatrixX3d>& targets, const SkinWeights& prior,
                             const std::vector<std::vector<int>>& adjacency, double diagonal,
                             const FitSkinWeightsOptions& options = {});

}  // namespace hskel
