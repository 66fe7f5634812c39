#include "place_junctions.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace hskel {
namespace {

// A junction's axes are fit to the centres between these many local radii from it.
constexpr double kAxisNear = 0.5, kAxisFar = 2.5;
// The weight pulling the axes' meeting point towards the junction's Reeb node, which keeps nearly parallel
// axes well posed.
constexpr double kJunctionPriorWeight = 0.1;
// An inner branch's root stays at least this fraction of the way from its junction to its first curve.
constexpr double kBranchRootLeast = 0.25;

// A line through the centres of an isocurve stretch: a point and a unit direction (principal axis).
struct Axis {
  Eigen::Vector3d point = Eigen::Vector3d::Zero(), direction = Eigen::Vector3d::UnitX();
  bool valid = false;
  double radius = 0.0;  // mean local radius (length / 2 pi) of the isocurves it was fit to
};

Axis fit_axis(const std::vector<Eigen::Vector3d>& pts) {
  Axis a;
  if (pts.size() < 2) return a;
  for (const auto& p : pts) a.point += p / static_cast<double>(pts.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) C += (p - a.point) * (p - a.point).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  a.direction = es.eigenvectors().col(2);
  a.valid = es.eigenvalues()(2) > 0.0;
  return a;
}

// The point nearest (least squares) to the given axes, pulled towards `prior` with `prior_weight`.
Eigen::Vector3d meeting_point(const std::vector<Axis>& axes, const Eigen::Vector3d& prior,
                              double prior_weight) {
  Eigen::Matrix3d A = prior_weight * Eigen::Matrix3d::Identity();
  Eigen::Vector3d b = prior_weight * prior;
  for (const auto& ax : axes) {
    if (!ax.valid) continue;
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - ax.direction * ax.direction.transpose();
    A += P;
    b += P * ax.point;
  }
  return A.ldlt().solve(b);
}

// Branch b's axis on pose k near its far end (at_end) or its root end.
Axis stretch_axis(const PipelinePoses& p, const Correspondence& corr,
                  const std::vector<BranchProfile>& profiles, int b, int k, bool at_end) {
  const std::vector<CorrespondingCurve>& curves = corr.branch[b];
  const std::vector<double>& arc = profiles[b].arc;
  const int T = static_cast<int>(curves.size());
  if (T == 0) return Axis{};
  const int t_ref = at_end ? T - 1 : 0;
  const double r = curves[t_ref].curve[p.R]->length / (2.0 * M_PI) / p.unit;
  std::vector<Eigen::Vector3d> pts;
  double radius = 0.0;
  for (int t = 0; t < T; ++t) {
    const double from_end = at_end ? arc[T - 1] - arc[t] : arc[t];
    if (from_end >= kAxisNear * r && from_end <= kAxisFar * r) {
      pts.push_back(curves[t].curve[k]->center);
      radius += curves[t].curve[k]->length / (2.0 * M_PI);
    }
  }
  Axis a = fit_axis(pts);
  a.radius = pts.empty() ? 0.0 : radius / static_cast<double>(pts.size());
  return a;
}

}  // namespace

void place_junctions(JointLayout& layout, const PipelinePoses& p, const ReebTrees& trees,
                     const Correspondence& corr, const std::vector<BranchProfile>& profiles,
                     double junction_reach) {
  const int NB = static_cast<int>(corr.branch.size());
  for (JointSpec& js : layout.joints) {
    if (js.kind != JointKind::junction) continue;
    const int b = js.branch;
    for (int k = 0; k < p.N; ++k) {
      std::vector<Axis> axes{stretch_axis(p, corr, profiles, b, k, true)};
      for (int c = 0; c < NB; ++c)
        if (layout.parent_branch[c] == b) axes.push_back(stretch_axis(p, corr, profiles, c, k, false));
      const Eigen::Vector3d prior = js.position[k];
      const Eigen::Vector3d step = meeting_point(axes, prior, kJunctionPriorWeight) - prior;
      const double reach = junction_reach * (axes[0].valid ? axes[0].radius : 0.0);
      js.position[k] = prior + (step.norm() > reach ? step * (reach / step.norm()) : step);
    }
  }
  for (JointSpec& js : layout.joints) {
    if (!js.branch_root) continue;
    const int jb = layout.end_joint[trees.tree[p.R].branches[js.branch].parent];
    for (int k = 0; k < p.N; ++k) {
      const Axis ax = stretch_axis(p, corr, profiles, js.branch, k, false);
      if (!ax.valid) continue;
      const Eigen::Vector3d& J = layout.joints[jb].position[k];
      const Eigen::Vector3d first = js.position[k];
      if (corr.limb[js.branch]) {
        const Eigen::Vector3d u =
            ax.direction.dot(J - first) >= 0.0 ? ax.direction : Eigen::Vector3d(-ax.direction);
        js.position[k] = first + std::clamp(u.dot(J - first), 0.0, ax.radius) * u;
        continue;
      }
      const Eigen::Vector3d on_axis = ax.point + ax.direction * ax.direction.dot(J - ax.point);
      const double len = (first - J).norm();
      const double t =
          len > 0.0 ? std::clamp((on_axis - J).dot(first - J) / (len * len), kBranchRootLeast, 1.0) : 1.0;
      js.position[k] = J + t * (first - J);
    }
  }
}

}  // namespace hskel
