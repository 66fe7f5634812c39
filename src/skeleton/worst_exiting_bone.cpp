#include "worst_exiting_bone.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "chain_paths.h"
#include "hskel/core/error.h"

namespace hskel {

double bone_angle_degrees(const Eigen::Vector3d& parent, const Eigen::Vector3d& joint, const Eigen::Vector3d& child) {
  const Eigen::Vector3d a = parent - joint, b = child - joint;
  const double c = a.dot(b) / std::max(a.norm() * b.norm(), 1e-300);
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
}

std::optional<ExitingBone> worst_exiting_bone(const std::vector<int>& joints, const std::vector<double>& radius,
                                              const std::vector<bool>& allowed,
                                              const std::vector<std::vector<Eigen::Vector3d>>& paths, int poses,
                                              double exit_radii, double min_bend_range_degrees,
                                              double max_split_radii) {
  const int S = static_cast<int>(radius.size());
  if (static_cast<int>(allowed.size()) != S)
    throw InvalidInput("worst_exiting_bone: radius and allowed differ in size");
  detail::check_chain("worst_exiting_bone", "joints", joints, paths, S, poses);
  if (S < 2 || paths.empty()) return std::nullopt;

  std::vector<double> inside;
  for (int q = 0; q < S; ++q)
    if (allowed[q]) inside.push_back(radius[q]);
  if (inside.empty()) return std::nullopt;
  std::nth_element(inside.begin(), inside.begin() + inside.size() / 2, inside.end());
  const double floor = 0.5 * inside[inside.size() / 2];
  // Largest distance, over the paths and the allowed positions of [a, c], of a centre from the path's chord a-c,
  // over the local radius.
  auto deviation = [&](int a, int c) {
    double worst = 0.0;
    for (const auto& path : paths) {
      const Eigen::Vector3d& p0 = path[a];
      const Eigen::Vector3d d = path[c] - p0;
      const double dd = d.squaredNorm();
      for (int q = a; q <= c; ++q) {
        if (!allowed[q]) continue;
        const double t = dd > 0.0 ? std::clamp((path[q] - p0).dot(d) / dd, 0.0, 1.0) : 0.0;
        worst = std::max(worst, (path[q] - p0 - t * d).norm() / std::max({radius[q], floor, 1e-300}));
      }
    }
    return worst;
  };

  std::vector<int> ends{0};
  for (int j : joints)
    if (j > ends.back()) ends.push_back(j);
  if (ends.back() != S - 1) ends.push_back(S - 1);
  std::optional<ExitingBone> best;
  for (size_t e = 0; e + 1 < ends.size(); ++e) {
    ExitingBone x;
    x.from = ends[e], x.to = ends[e + 1];
    x.deviation = deviation(x.from, x.to);
    if (!(x.deviation > exit_radii) || (best && x.deviation <= best->deviation)) continue;
    x.split_deviation = x.deviation;
    for (int t = x.from + 3; t <= x.to - 3; ++t) {
      if (!allowed[t]) continue;
      const double m = std::max(deviation(x.from, t), deviation(t, x.to));
      if (m < x.split_deviation) x.split_deviation = m, x.split = t;
    }
    if (x.split < 0 || !(x.split_deviation <= max_split_radii)) continue;
    for (size_t b = 0; b < paths.size(); b += static_cast<size_t>(poses)) {
      double lo = 180.0, hi = 0.0;
      for (int k = 0; k < poses; ++k) {
        const auto& path = paths[b + static_cast<size_t>(k)];
        const double angle = bone_angle_degrees(path[x.from], path[x.split], path[x.to]);
        lo = std::min(lo, angle), hi = std::max(hi, angle);
      }
      x.bend_range = std::max(x.bend_range, hi - lo);
    }
    if (x.bend_range >= min_bend_range_degrees) best = x;
  }
  return best;
}

}  // namespace hskel
