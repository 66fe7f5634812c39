#include "hskel/eval/rig_metrics.h"

#include <algorithm>
#include <cmath>

#include "hskel/core/error.h"
#include "hskel/mesh/closest_point.h"
#include "hskel/rig/linear_blend_skinning.h"
#include "hskel/rig/segment_by_bones.h"
#include "hskel/skeleton/pose_geometry.h"

namespace hskel {

std::vector<Eigen::MatrixX3d> true_correspondence(const std::vector<const Mesh*>& given, const Mesh& rigged,
                                                  int reference) {
  if (reference < 0 || reference >= static_cast<int>(given.size())) throw InvalidInput("true_correspondence: no reference");
  const Mesh& g0 = *given[reference];
  for (const Mesh* m : given)
    if (!same_connectivity(g0, *m)) throw InvalidInput("true_correspondence: the given poses do not share one triangulation");
  const ClosestPointQuery q(g0);
  std::vector<SurfacePoint> at(rigged.num_vertices());
  for (int v = 0; v < rigged.num_vertices(); ++v) at[v] = q.closest(rigged.V().row(v).transpose());
  std::vector<Eigen::MatrixX3d> out;
  for (const Mesh* m : given) {
    Eigen::MatrixX3d T(rigged.num_vertices(), 3);
    for (int v = 0; v < rigged.num_vertices(); ++v) {
      Eigen::Vector3d x = Eigen::Vector3d::Zero();
      for (int c = 0; c < 3; ++c) x += at[v].barycentric[c] * m->V().row(g0.F()(at[v].face, c)).transpose();
      T.row(v) = x.transpose();
    }
    out.push_back(std::move(T));
  }
  return out;
}

namespace {

RigScore score(const std::vector<Eigen::MatrixX3d>& skinned, const std::vector<Eigen::MatrixX3d>& truth,
               const std::vector<double>& diagonals, int reference) {
  RigScore s;
  s.pose_rmse.assign(truth.size(), 0.0);
  int n = 0;
  for (size_t k = 0; k < truth.size(); ++k) {
    if (static_cast<int>(k) == reference) continue;
    const ReconstructionError e = reconstruction_error(skinned[k], truth[k], diagonals[k]);
    s.pose_rmse[k] = e.rmse;
    s.rmse += e.rmse, ++n;
    s.max = std::max(s.max, e.max);
  }
  if (n > 0) s.rmse /= n;
  return s;
}

}  // namespace

RigScore reconstruction_score(const Rig& rig, const Mesh& ref, const std::vector<Eigen::MatrixX3d>& truth,
                              const std::vector<double>& diagonals, bool heat) {
  if (truth.size() != rig.transforms.size() || diagonals.size() != truth.size())
    throw InvalidInput("reconstruction_score: one truth and one diagonal per pose are needed");
  std::vector<Eigen::MatrixX3d> skinned;
  for (size_t k = 0; k < truth.size(); ++k) skinned.push_back(skin_pose(rig, ref, static_cast<int>(k), heat));
  return score(skinned, truth, diagonals, rig.reference);
}

RigScore leave_one_out_score(const Rig& rig, const std::vector<const Mesh*>& poses,
                             const std::vector<Eigen::MatrixX3d>& truth, const std::vector<double>& diagonals,
                             const RigOptions& options) {
  const int N = static_cast<int>(poses.size());
  if (static_cast<int>(truth.size()) != N || static_cast<int>(diagonals.size()) != N)
    throw InvalidInput("leave_one_out_score: one truth and one diagonal per pose are needed");
  std::vector<Eigen::MatrixX3d> skinned(N);
  for (int k = 0; k < N; ++k) {
    if (k == rig.reference) continue;
    Rig held = rig;
    RigOptions o = options;
    o.fit_poses.assign(N, true);
    o.fit_poses[k] = false;
    o.closest_point_rounds = 0;
    fit_rig(held, poses, o);
    skinned[k] = skin_pose(held, *poses[rig.reference], k);
  }
  return score(skinned, truth, diagonals, rig.reference);
}

double correspondence_error(const Rig& rig, const std::vector<Eigen::MatrixX3d>& truth,
                            const std::vector<double>& diagonals) {
  double sum = 0.0;
  int n = 0;
  for (size_t k = 0; k < truth.size(); ++k) {
    if (static_cast<int>(k) == rig.reference) continue;
    sum += reconstruction_error(rig.correspondence[k].position, truth[k], diagonals[k]).rmse, ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

double segmentation_agreement(const Rig& rig, const Eigen::VectorXi& labels, const std::vector<const Mesh*>& given,
                              const std::vector<const Mesh*>& rigged) {
  const int N = static_cast<int>(given.size()), R = rig.reference;
  if (static_cast<int>(rigged.size()) != N || static_cast<int>(rig.correspondence.size()) != N)
    throw InvalidInput("segmentation_agreement: one given and one rigged mesh per pose of the rig are needed");
  const Mesh& g0 = *given[R];
  for (const Mesh* m : given)
    if (!same_connectivity(g0, *m)) throw InvalidInput("segmentation_agreement: the given poses do not share one triangulation");
  const ClosestPointQuery on_reference(*rigged[R]);
  long agree = 0, total = 0;
  for (int k = 0; k < N; ++k) {
    if (k == R) continue;
    const Eigen::VectorXi carried = carry_labels(labels, rig.correspondence[k], *rigged[k]);
    const ClosestPointQuery on_given(*given[k]);
    for (int v = 0; v < rigged[k]->num_vertices(); ++v) {
      const SurfacePoint s = on_given.closest(rigged[k]->V().row(v).transpose());
      Eigen::Vector3d x = Eigen::Vector3d::Zero();
      for (int c = 0; c < 3; ++c) x += s.barycentric[c] * g0.V().row(g0.F()(s.face, c)).transpose();
      agree += carried[v] == labels[on_reference.nearest_vertex(x)];
      ++total;
    }
  }
  return total > 0 ? static_cast<double>(agree) / static_cast<double>(total) : 1.0;
}

}  // namespace hskel
