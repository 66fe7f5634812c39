#include "hskel/eval/skeleton_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hskel/core/assignment.h"
#include "hskel/core/error.h"

namespace hskel {

double mean_nearest_joint_distance(const Eigen::MatrixX3d& from, const Eigen::MatrixX3d& to) {
  if (from.rows() == 0 || to.rows() == 0) throw InvalidInput("chamfer distance of an empty point set");
  double s = 0.0;
  for (int i = 0; i < from.rows(); ++i) s += std::sqrt((to.rowwise() - from.row(i)).rowwise().squaredNorm().minCoeff());
  return s / static_cast<double>(from.rows());
}

namespace {

double mean_to_bones(const Eigen::MatrixX3d& points, const Skeleton& s) {
  if (s.bones.empty()) return mean_nearest_joint_distance(points, s.joints);
  double sum = 0.0;
  for (int i = 0; i < points.rows(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : s.bones)
      best = std::min(best, point_segment_distance(points.row(i).transpose(), s.joints.row(a).transpose(),
                                                   s.joints.row(b).transpose()));
    sum += best;
  }
  return sum / static_cast<double>(points.rows());
}

Eigen::MatrixX3d sample_bones(const Skeleton& s, double step) {
  std::vector<Eigen::Vector3d> pts;
  for (const auto& [a, b] : s.bones) {
    const Eigen::Vector3d p = s.joints.row(a), q = s.joints.row(b);
    const int n = std::max(1, static_cast<int>(std::ceil((q - p).norm() / step)));
    for (int i = 0; i <= n; ++i) pts.push_back(p + (q - p) * (static_cast<double>(i) / n));
  }
  if (pts.empty())
    for (int i = 0; i < s.joints.rows(); ++i) pts.push_back(s.joints.row(i));
  Eigen::MatrixX3d P(pts.size(), 3);
  for (size_t i = 0; i < pts.size(); ++i) P.row(i) = pts[i].transpose();
  return P;
}

}  // namespace

Skeleton skeleton_from_parents(const Eigen::MatrixX3d& joints, const std::vector<int>& parent) {
  if (static_cast<int>(parent.size()) != joints.rows()) throw InvalidInput("skeleton: one parent per joint expected");
  Skeleton s;
  s.joints = joints;
  for (size_t j = 0; j < parent.size(); ++j) {
    if (parent[j] < -1 || parent[j] >= joints.rows()) throw InvalidInput("skeleton: parent index out of range");
    if (parent[j] >= 0) s.bones.emplace_back(parent[j], static_cast<int>(j));
  }
  return s;
}

double chamfer_joint_to_joint(const Eigen::MatrixX3d& A, const Eigen::MatrixX3d& B) {
  return 0.5 * (mean_nearest_joint_distance(A, B) + mean_nearest_joint_distance(B, A));
}

double chamfer_joint_to_bone(const Skeleton& A, const Skeleton& B) {
  return 0.5 * (mean_to_bones(A.joints, B) + mean_to_bones(B.joints, A));
}

double chamfer_bone_to_bone(const Skeleton& A, const Skeleton& B, double step) {
  if (!(step > 0.0)) throw InvalidInput("chamfer_bone_to_bone: the sample step must be positive");
  return 0.5 * (mean_to_bones(sample_bones(A, step), B) + mean_to_bones(sample_bones(B, step), A));
}

JointMatching match_joints(const Eigen::MatrixX3d& predicted, const Eigen::MatrixX3d& truth, double tolerance) {
  JointMatching m;
  const int np = static_cast<int>(predicted.rows()), nt = static_cast<int>(truth.rows());
  if (np == 0 || nt == 0) return m;
  const bool rows_pred = np <= nt;
  Eigen::MatrixXd cost(rows_pred ? np : nt, rows_pred ? nt : np);
  for (int i = 0; i < np; ++i)
    for (int j = 0; j < nt; ++j) {
      const double d = (predicted.row(i) - truth.row(j)).norm();
      if (rows_pred)
        cost(i, j) = d;
      else
        cost(j, i) = d;
    }
  const std::vector<int> a = min_cost_assignment(cost);
  double sum = 0.0;
  for (size_t r = 0; r < a.size(); ++r) {
    if (a[r] < 0) continue;
    const int p = rows_pred ? static_cast<int>(r) : a[r], t = rows_pred ? a[r] : static_cast<int>(r);
    const double d = (predicted.row(p) - truth.row(t)).norm();
    if (d <= tolerance) {
      m.pairs.emplace_back(p, t);
      sum += d;
    }
  }
  m.precision = static_cast<double>(m.pairs.size()) / np;
  m.recall = static_cast<double>(m.pairs.size()) / nt;
  m.mean_error = m.pairs.empty() ? 0.0 : sum / static_cast<double>(m.pairs.size());
  return m;
}

}  // namespace hskel

namespace hskel {

SkeletonScore score_skeletons(const std::vector<Skeleton>& predicted, const std::vector<Skeleton>& truth,
                              const std::vector<double>& diagonal, double tolerance) {
  if (predicted.size() != truth.size() || predicted.size() != diagonal.size() || predicted.empty())
    throw InvalidInput("score_skeletons: one predicted skeleton, one truth and one diagonal per pose expected");
  SkeletonScore s;
  s.poses = static_cast<int>(predicted.size());
  const double n = s.poses;
  for (size_t k = 0; k < predicted.size(); ++k) {
    const double d = diagonal[k];
    if (!(d > 0.0)) throw InvalidInput("score_skeletons: the diagonal must be positive");
    const double to_truth = mean_nearest_joint_distance(predicted[k].joints, truth[k].joints) / d / n;
    const double from_truth = mean_nearest_joint_distance(truth[k].joints, predicted[k].joints) / d / n;
    s.j2j_predicted_to_truth += to_truth;
    s.j2j_truth_to_predicted += from_truth;
    s.cd_j2j += 0.5 * (to_truth + from_truth);
    s.cd_j2b += chamfer_joint_to_bone(predicted[k], truth[k]) / d / n;
    s.cd_b2b += chamfer_bone_to_bone(predicted[k], truth[k], 0.005 * d) / d / n;
    const JointMatching m = match_joints(predicted[k].joints, truth[k].joints, tolerance * d);
    s.precision += m.precision / n;
    s.recall += m.recall / n;
    s.matched_error += m.mean_error / d / n;
  }
  return s;
}

}  // namespace hskel
