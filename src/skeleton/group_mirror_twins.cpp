#include "hskel/skeleton/group_mirror_twins.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "hskel/core/error.h"

namespace hskel {

int group_mirror_twins(std::vector<Extremity>& extremities, const std::vector<Eigen::VectorXd>& descriptors,
                       double mirror_tolerance, double distance_tolerance) {
  const int n = static_cast<int>(extremities.size());
  if (static_cast<int>(descriptors.size()) != n)
    throw InvalidInput("group_mirror_twins: " + std::to_string(descriptors.size()) + " descriptors for " +
                       std::to_string(n) + " extremities");
  if (!(mirror_tolerance >= 0.0 && std::isfinite(mirror_tolerance)) ||
      !(distance_tolerance >= 0.0 && std::isfinite(distance_tolerance)))
    throw InvalidInput("group_mirror_twins: the tolerances must be finite and >= 0");
  // Each extremity starts as its own group, named by its index; a pair takes its first member's name.
  std::vector<int> name(n);
  std::iota(name.begin(), name.end(), 0);
  std::vector<bool> paired(n, false);
  int pairs = 0;
  while (true) {
    double best = std::numeric_limits<double>::infinity();
    int ba = -1, bb = -1;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        if (paired[a] || paired[b]) continue;
        const double ga = extremities[a].geodesic, gb = extremities[b].geodesic;
        if (!(std::abs(ga - gb) <= distance_tolerance * std::min(ga, gb))) continue;
        const double d = (descriptors[a] - descriptors[b]).norm() /
                         std::max(descriptors[b].norm(), std::numeric_limits<double>::min());
        if (d < mirror_tolerance && d < best) best = d, ba = a, bb = b;
      }
    if (ba < 0) break;
    paired[ba] = paired[bb] = true;
    name[bb] = ba;
    ++pairs;
  }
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
  return pairs;
}

}  // namespace hskel
