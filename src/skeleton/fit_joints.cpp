#include "hskel/skeleton/fit_joints.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "fit_joints_costs.h"
#include "hskel/core/error.h"

namespace hskel {
namespace {

// Parameter layout per pose k: root (3), one unit direction (3) per non-root joint; shared: one length
// per non-root joint. A joint's position is root + sum over the path of length * direction.
struct Layout {
  int num_joints = 0, root = -1;
  std::vector<int> parent;
  std::vector<std::vector<int>> path;  // per joint: non-root joints from the root down to it (inclusive)
};

Layout make_layout(const std::vector<int>& parent) {
  Layout l;
  l.num_joints = static_cast<int>(parent.size());
  l.parent = parent;
  for (int j = 0; j < l.num_joints; ++j) {
    if (parent[j] == -1) {
      if (l.root >= 0) throw InvalidInput("fit_joints: the skeleton has more than one root");
      l.root = j;
    } else if (parent[j] < 0 || parent[j] >= l.num_joints || parent[j] == j) {
      throw InvalidInput("fit_joints: joint " + std::to_string(j) + " has an invalid parent");
    }
  }
  if (l.root < 0) throw InvalidInput("fit_joints: the skeleton has no root");
  l.path.resize(l.num_joints);
  for (int j = 0; j < l.num_joints; ++j) {
    std::vector<int> p;
    for (int c = j, guard = 0; c != l.root; c = parent[c], ++guard) {
      if (guard > l.num_joints) throw InvalidInput("fit_joints: the parent links contain a cycle");
      p.push_back(c);
    }
    std::reverse(p.begin(), p.end());
    l.path[j] = std::move(p);
  }
  return l;
}

Eigen::MatrixX3d subsample(const Eigen::MatrixX3d& p, int max_points) {
  if (p.rows() <= max_points) return p;
  Eigen::MatrixX3d out(max_points, 3);
  for (int i = 0; i < max_points; ++i) out.row(i) = p.row(static_cast<Eigen::Index>(i) * p.rows() / max_points);
  return out;
}

}  // namespace

bool FitJointsOptions::is_valid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(lambda >= 0.0)) return fail("lambda must be >= 0");
  if (max_iterations < 0) return fail("max_iterations must be >= 0");
  if (max_points_per_curve < 1) return fail("max_points_per_curve must be >= 1");
  if (max_curves_per_bone < 1) return fail("max_curves_per_bone must be >= 1");
  if (num_threads < 1) return fail("num_threads must be >= 1");
  return true;
}

FitJointsResult fit_joints(const FitJointsInput& input, const FitJointsOptions& options) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("fit_joints options: " + why);
  const Layout L = make_layout(input.parent);
  const int nj = L.num_joints;
  const int np = static_cast<int>(input.initial.size());
  if (np < 1) throw InvalidInput("fit_joints: no pose given");
  for (const auto& J : input.initial)
    if (J.rows() != nj || !J.allFinite())
      throw InvalidInput("fit_joints: every pose needs " + std::to_string(nj) + " finite initial joints");

  // Initial values: shared lengths = mean over poses; directions per pose.
  std::vector<double> length(nj, 0.0);
  std::vector<std::vector<Eigen::Vector3d>> dir(np, std::vector<Eigen::Vector3d>(nj, Eigen::Vector3d::UnitX()));
  std::vector<Eigen::Vector3d> root(np);
  for (int j = 0; j < nj; ++j) {
    if (j == L.root) continue;
    for (int k = 0; k < np; ++k) {
      const Eigen::Vector3d d = input.initial[k].row(j) - input.initial[k].row(L.parent[j]);
      length[j] += d.norm() / np;
      if (d.norm() > 0.0) dir[k][j] = d.normalized();
    }
    length[j] = std::max(length[j], 1e-9);
  }
  for (int k = 0; k < np; ++k) root[k] = input.initial[k].row(L.root).transpose();

  ceres::Problem problem;
  // Blocks [root_k, dir_k along the path] and the shared lengths along the path.
  auto add_pose_blocks = [&](int k, int joint, std::vector<double*>& blocks) {
    blocks.push_back(root[k].data());
    for (int s : L.path[joint]) blocks.push_back(dir[k][s].data());
  };
  auto add_length_blocks = [&](int joint, std::vector<double*>& blocks) {
    for (int s : L.path[joint]) blocks.push_back(&length[s]);
  };
  // Isocurve terms, at most max_curves_per_bone per bone, evenly spread.
  std::vector<double> levels(input.curves.size(), 0.0);  // per curve; Ceres keeps pointers into it
  std::vector<int> per_bone(nj, 0), seen(nj, 0);
  for (const auto& c : input.curves)
    if (c.bone >= 0 && c.bone < nj) ++per_bone[c.bone];
  for (const auto& c : input.curves) {
    if (c.bone >= 0 && c.bone < nj) {
      const int i = seen[c.bone]++, n = per_bone[c.bone], m = options.max_curves_per_bone;
      // Keep curve i when it is the first of its bucket among m buckets.
      if (n > m && (static_cast<long>(i) * m) / n == (static_cast<long>(i - 1) * m) / n && i > 0) continue;
    }
    if (c.bone < 0 || c.bone >= nj || c.bone == L.root)
      throw InvalidInput("fit_joints: a curve refers to bone " + std::to_string(c.bone) + ", which does not exist");
    if (static_cast<int>(c.points.size()) != np) throw InvalidInput("fit_joints: a curve lacks points for some pose");
    const int path_len = static_cast<int>(L.path[c.bone].size());
    std::vector<Eigen::MatrixX3d> pts;
    std::vector<int> in_pose;
    for (int k = 0; k < np; ++k) {
      Eigen::MatrixX3d pk = subsample(c.points[k], options.max_points_per_curve);
      if (pk.rows() > 0) pts.push_back(std::move(pk)), in_pose.push_back(k);
    }
    if (pts.size() < 2) continue;  // a change needs two poses
    // The curve's level starts at its mean distance to the initial bone.
    double& level = levels[&c - input.curves.data()];
    for (size_t i = 0; i < pts.size(); ++i) {
      const int k = in_pose[i];
      Eigen::Vector3d ga, gb;
      level += detail::mean_distance(input.initial[k].row(L.parent[c.bone]).transpose(),
                                     input.initial[k].row(c.bone).transpose(), pts[i], &ga, &gb) /
               static_cast<double>(pts.size());
    }
    for (size_t i = 0; i < pts.size(); ++i) {
      std::vector<double*> blocks;
      add_pose_blocks(in_pose[i], c.bone, blocks);
      add_length_blocks(c.bone, blocks);
      blocks.push_back(&level);
      problem.AddResidualBlock(new detail::CurveDistanceToLevel(path_len, std::move(pts[i])), nullptr, blocks);
    }
  }
  // Prior terms.
  const double w = std::sqrt(options.lambda);
  for (int k = 0; k < np; ++k)
    for (int j = 0; j < nj; ++j) {
      std::vector<double*> blocks;
      add_pose_blocks(k, j, blocks);
      add_length_blocks(j, blocks);
      problem.AddResidualBlock(
          new detail::StayNearInitial(static_cast<int>(L.path[j].size()), input.initial[k].row(j).transpose(), w), nullptr,
          blocks);
    }
  for (int k = 0; k < np; ++k)
    for (int j = 0; j < nj; ++j)
      if (j != L.root && problem.HasParameterBlock(dir[k][j].data()))
        problem.SetManifold(dir[k][j].data(), new ceres::SphereManifold<3>());
  for (int j = 0; j < nj; ++j)
    if (j != L.root && problem.HasParameterBlock(&length[j])) problem.SetParameterLowerBound(&length[j], 0, 1e-9);

  ceres::Solver::Options so;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = options.function_tolerance;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.num_threads = options.num_threads;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);

  FitJointsResult r;
  r.initial_cost = summary.initial_cost;
  r.final_cost = summary.final_cost;
  r.iterations = static_cast<int>(summary.iterations.size());
  r.converged = summary.termination_type == ceres::CONVERGENCE;
  r.solver_message = summary.message;
  r.bone_length = Eigen::VectorXd::Zero(nj);
  for (int j = 0; j < nj; ++j)
    if (j != L.root) r.bone_length[j] = length[j];
  r.joints.resize(np);
  for (int k = 0; k < np; ++k) {
    r.joints[k].resize(nj, 3);
    for (int j = 0; j < nj; ++j) {
      Eigen::Vector3d p = root[k];
      for (int s : L.path[j]) p += length[s] * dir[k][s].normalized();
      r.joints[k].row(j) = p.transpose();
    }
  }
  for (int j = 0; j < nj; ++j) {
    if (j == L.root) continue;
    double lo = 1e300, hi = 0.0, mean = 0.0;
    for (int k = 0; k < np; ++k) {
      const double len = (r.joints[k].row(j) - r.joints[k].row(L.parent[j])).norm();
      lo = std::min(lo, len), hi = std::max(hi, len), mean += len / np;
    }
    if (mean > 0.0) r.max_relative_length_spread = std::max(r.max_relative_length_spread, (hi - lo) / mean);
  }
  return r;
}

}  // namespace hskel
