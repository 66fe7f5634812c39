#include "hskel/rig/linear_blend_skinning.h"

#include <cmath>

#include "hskel/core/error.h"

namespace hskel {

Eigen::MatrixX3d linear_blend_skinning(const Eigen::MatrixX3d& V, const SkinWeights& w,
                                       const std::vector<RigidTransform>& T) {
  if (w.num_vertices() != V.rows()) throw InvalidInput("linear_blend_skinning: one weight row per vertex is needed");
  Eigen::MatrixX3d out = Eigen::MatrixX3d::Zero(V.rows(), 3);
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const Eigen::Vector3d x = V.row(v).transpose();
    Eigen::Vector3d y = Eigen::Vector3d::Zero();
    for (int c = 0; c < SkinWeights::kMaxInfluences; ++c) {
      const int i = w.influence(v, c);
      if (i < 0) continue;
      if (i >= static_cast<int>(T.size())) throw InvalidInput("linear_blend_skinning: influence out of range");
      y += w.weight(v, c) * T[i].apply(x);
    }
    out.row(v) = y.transpose();
  }
  return out;
}

ReconstructionError reconstruction_error(const Eigen::MatrixX3d& skinned, const Eigen::MatrixX3d& target,
                                         double diagonal) {
  if (skinned.rows() != target.rows()) throw InvalidInput("reconstruction_error: sizes differ");
  ReconstructionError e;
  if (skinned.rows() == 0 || !(diagonal > 0.0)) return e;
  const Eigen::VectorXd d = (skinned - target).rowwise().norm() / diagonal;
  e.rmse = std::sqrt(d.squaredNorm() / static_cast<double>(d.size()));
  e.max = d.maxCoeff();
  return e;
}

}  // namespace hskel
