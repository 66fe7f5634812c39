#include "group_mirror_twins.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

#include "hskel/core/error.h"

namespace hskel {

std::vector<std::pair<int, int>> nearest_descriptor_pairs(const std::vector<int>& members,
                                                          const std::vector<Eigen::VectorXd>& descriptors,
                                                          double tolerance,
                                                          const std::function<bool(int, int)>& admissible) {
  for (int m : members)
    if (m < 0 || m >= static_cast<int>(descriptors.size()))
      throw InvalidInput("nearest_descriptor_pairs: member " + std::to_string(m) + " has no descriptor");
  std::vector<int> left = members;
  std::vector<std::pair<int, int>> pairs;
  while (left.size() >= 2) {
    double best = std::numeric_limits<double>::infinity();
    size_t bi = 0, bj = 0;
    for (size_t i = 0; i < left.size(); ++i)
      for (size_t j = i + 1; j < left.size(); ++j) {
        if (admissible && !admissible(left[i], left[j])) continue;
        const Eigen::VectorXd& qa = descriptors[left[i]];
        const Eigen::VectorXd& qb = descriptors[left[j]];
        const double d = (qa - qb).norm() / std::max(qb.norm(), std::numeric_limits<double>::min());
        if (d < best) best = d, bi = i, bj = j;
      }
    if (!(best < tolerance)) break;
    pairs.emplace_back(left[bi], left[bj]);
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(bj));
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(bi));
  }
  return pairs;
}

int group_mirror_twins(std::vector<Extremity>& extremities, const std::vector<Eigen::VectorXd>& descriptors,
                       double mirror_tolerance, double distance_tolerance) {
  const int n = static_cast<int>(extremities.size());
  if (static_cast<int>(descriptors.size()) != n)
    throw InvalidInput("group_mirror_twins: " + std::to_string(descriptors.size()) + " descriptors for " +
                       std::to_string(n) + " extremities");
  if (!(mirror_tolerance >= 0.0 && std::isfinite(mirror_tolerance)) ||
      !(distance_tolerance >= 0.0 && std::isfinite(distance_tolerance)))
    throw InvalidInput("group_mirror_twins: the tolerances must be finite and >= 0");
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  const std::vector<std::pair<int, int>> pairs =
      nearest_descriptor_pairs(all, descriptors, mirror_tolerance, [&](int a, int b) {
        const double ga = extremities[a].geodesic, gb = extremities[b].geodesic;
        return std::abs(ga - gb) <= distance_tolerance * std::min(ga, gb);
      });
  // Each extremity is its own group, named by its index; a pair takes its first member's name.
  std::vector<int> name = all;
  for (const auto& [a, b] : pairs) name[b] = a;
  // Number the groups by the distance of their nearest member to the source.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return extremities[a].geodesic < extremities[b].geodesic; });
  std::vector<int> group_of_name(n, -1);
  int groups = 0;
  for (int i : order) {
    if (group_of_name[name[i]] < 0) group_of_name[name[i]] = groups++;
    extremities[i].symmetry_group = group_of_name[name[i]];
  }
  assign_boundary_values(extremities);
  return static_cast<int>(pairs.size());
}

}  // namespace hskel
