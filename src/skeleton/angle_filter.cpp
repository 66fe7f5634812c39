#include "angle_filter.h"

#include <algorithm>
#include <map>
#include <string>

#include "worst_exiting_bone.h"

namespace hskel {

void angle_filter(std::vector<JointSpec>& spec, int N, double threshold, const Reporter& reporter) {
  auto group_of = [&](size_t j) { return spec[j].group >= 0 ? spec[j].group : -1 - static_cast<int>(j); };
  for (;;) {
    std::vector<int> children(spec.size(), 0), child_of(spec.size(), -1);
    for (size_t j = 0; j < spec.size(); ++j)
      if (!spec[j].removed && spec[j].parent >= 0)
        ++children[spec[j].parent], child_of[spec[j].parent] = static_cast<int>(j);
    std::map<int, double> group_angle;  // per group (or single joint, as -1 - index): most bent member
    for (size_t j = 0; j < spec.size(); ++j) {
      if (spec[j].removed || spec[j].kind != JointKind::joint || children[j] != 1) continue;
      double smallest = 180.0;
      for (int k = 0; k < N; ++k)
        smallest = std::min(smallest, bone_angle_degrees(spec[spec[j].parent].position[k],
                                                         spec[j].position[k], spec[child_of[j]].position[k]));
      const int g = group_of(j);
      auto it = group_angle.find(g);
      group_angle[g] = it == group_angle.end() ? smallest : std::min(it->second, smallest);
    }
    int worst = 0;
    double worst_angle = threshold;
    bool any = false;
    for (const auto& [g, a] : group_angle)
      if (a > worst_angle) worst_angle = a, worst = g, any = true;
    if (!any) break;
    for (size_t j = 0; j < spec.size(); ++j) {
      if (spec[j].removed || spec[j].kind != JointKind::joint || group_of(j) != worst) continue;
      reporter.debug("angle filter: dropped the joint at isovalue " + std::to_string(spec[j].isovalue) +
                     " of branch " + std::to_string(spec[j].branch) + " (smallest angle " +
                     std::to_string(worst_angle) + " degrees)");
      spec[j].removed = true;
      for (auto& o : spec)
        if (o.parent == static_cast<int>(j)) o.parent = spec[j].parent;
    }
  }
}

NumberedJoints number_joints(const std::vector<JointSpec>& spec, int N) {
  NumberedJoints out;
  out.index.assign(spec.size(), -1);
  for (size_t j = 0; j < spec.size(); ++j)
    if (!spec[j].removed) out.index[j] = static_cast<int>(out.joints.size()), out.joints.push_back({});
  out.positions.assign(N, Eigen::MatrixX3d(out.joints.size(), 3));
  std::map<JointKind, int> counter;
  for (size_t j = 0; j < spec.size(); ++j) {
    if (spec[j].removed) continue;
    ExtractedJoint& J = out.joints[out.index[j]];
    J.kind = spec[j].kind;
    J.branch = spec[j].branch;
    J.parent = spec[j].parent >= 0 ? out.index[spec[j].parent] : -1;
    J.isovalue = spec[j].isovalue;
    J.name = J.kind == JointKind::root
                 ? "root"
                 : std::string(to_string(J.kind)) + "_" + std::to_string(counter[J.kind]++);
    for (int k = 0; k < N; ++k) out.positions[k].row(out.index[j]) = spec[j].position[k].transpose();
  }
  return out;
}

}  // namespace hskel
