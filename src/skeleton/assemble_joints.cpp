#include "assemble_joints.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace hskel {
namespace {

// Symmetric branches' joints share a group id: class x kGroupStride + the joint's uniform index (limb
// sections' indices lie below 2 kLimbSectionIndex).
constexpr int kGroupStride = 4 * kLimbSectionIndex;

// The branch's length along its axis (through its isocurves' centres), median over the poses. Its Reeb nodes
// are saddle vertices on the surface, which on a short belly lie close below the body's axis.
double axis_length(const PipelinePoses& p, const ReebTrees& trees, int b) {
  std::vector<double> lengths(p.N, 0.0);
  for (int k = 0; k < p.N; ++k) {
    const Eigen::Vector3d* last = nullptr;
    for (int n : trees.tree[k].branches[b].nodes) {
      if (trees.graph[k].nodes[n].kind != ReebNodeKind::isocurve) continue;
      const Eigen::Vector3d& c = curve_of(trees.graph[k], n).center;
      if (last) lengths[k] += (c - *last).norm();
      last = &c;
    }
  }
  std::nth_element(lengths.begin(), lengths.begin() + p.N / 2, lengths.end());
  return lengths[p.N / 2];
}

// Positions of branch b's end key nodes in every pose.
std::vector<Eigen::Vector3d> key_positions(const PipelinePoses& p, const ReebTrees& trees, int b,
                                           bool far_end) {
  std::vector<Eigen::Vector3d> out(p.N);
  for (int k = 0; k < p.N; ++k) {
    const auto& nodes = trees.tree[k].branches[b].nodes;
    out[k] = node_position(trees.graph[k], far_end ? nodes.back() : nodes.front());
  }
  return out;
}

std::vector<Eigen::Vector3d> centre_at(const PipelinePoses& p, const CorrespondingCurve& c) {
  std::vector<Eigen::Vector3d> out(p.N);
  for (int k = 0; k < p.N; ++k) out[k] = c.curve[k]->center;
  return out;
}

// The far end of branch b: its tip, or its junction at its last Reeb node. A short branch may hold no curve
// common to every pose: its ends then sit on its key nodes.
JointSpec branch_end(const PipelinePoses& p, const ReebTrees& trees, const Correspondence& corr, int b,
                     int parent) {
  const std::vector<CorrespondingCurve>& curves = corr.branch[b];
  const int T = static_cast<int>(curves.size());
  JointSpec end;
  end.branch = b;
  end.parent = parent;
  if (trees.is_leaf[b]) {
    end.kind = JointKind::tip;
    end.t = std::max(0, T - 1);
    end.position = T > 0 ? centre_at(p, curves[T - 1]) : key_positions(p, trees, b, true);
    end.isovalue =
        T > 0 ? curves[T - 1].value : trees.graph[p.R].nodes[trees.tree[p.R].branches[b].nodes.back()].value;
  } else {
    end.kind = JointKind::junction;
    end.t = T;  // beyond the last isocurve of the branch
    end.position = key_positions(p, trees, b, true);
    end.isovalue = trees.graph[p.R].nodes[trees.tree[p.R].branches[b].nodes.back()].value;
  }
  return end;
}

}  // namespace

std::vector<std::vector<int>> joint_levels(const std::vector<BranchChain>& chains, const PipelinePoses& p,
                                           const Correspondence& corr, const ReebTrees& trees,
                                           bool branch_root_joints) {
  std::vector<std::vector<int>> levels(corr.branch.size());
  for (const BranchChain& c : chains) {
    for (int t : c.joints)
      for (int m : c.members) levels[m].push_back(c.levels[t]);
    if (branch_root_joints && trees.tree[p.R].branches[c.members[0]].parent >= 0)
      for (int m : c.members)
        if (!corr.branch[m].empty() && trees.is_leaf[m])
          levels[m].insert(levels[m].begin(), corr.branch[m][0].uniform_index);
  }
  return levels;
}

std::vector<bool> collapse_short_branches(const PipelinePoses& p, const ReebTrees& trees,
                                          const Correspondence& corr, double junction_merge,
                                          const Reporter& reporter) {
  const int NB = static_cast<int>(corr.branch.size());
  const std::vector<SkeletonBranch>& branches = trees.tree[p.R].branches;
  std::vector<bool> collapsed(NB, false);
  std::vector<double> branch_length(NB, 0.0);  // of the inner branches measured
  for (int b = 0; b < NB; ++b) {
    const int parent = branches[b].parent;
    if (parent < 0 || trees.is_leaf[b]) continue;
    int from =
        parent;  // the branch whose end b's near junction is once the collapsed branches are one junction
    double above = 0.0;
    while (collapsed[from]) above += branch_length[from], from = branches[from].parent;
    if (corr.branch[from].empty()) continue;
    branch_length[b] = axis_length(p, trees, b);
    const double length = above + branch_length[b];
    const double radius = corr.branch[from].back().curve[p.R]->length / (2.0 * M_PI);
    collapsed[b] = length < junction_merge * radius;
    if (collapsed[b])
      reporter.debug("branch " + std::to_string(b) + " collapsed: its junctions are " +
                     std::to_string(length) + " apart, body radius " + std::to_string(radius));
  }
  return collapsed;
}

JointLayout assemble_joints(const PipelinePoses& p, const ReebTrees& trees, const Correspondence& corr,
                            std::vector<std::vector<int>> levels, std::vector<bool> collapsed,
                            const ExtractOptions::Topology& topology) {
  const int NB = static_cast<int>(corr.branch.size());
  const std::vector<SkeletonBranch>& branches = trees.tree[p.R].branches;
  JointLayout out;
  out.collapsed = std::move(collapsed);
  out.end_joint.assign(NB, -1);
  out.parent_branch.assign(NB, -1);
  for (int b = 0; b < NB; ++b) {
    int up = branches[b].parent;
    while (up >= 0 && out.collapsed[up]) up = branches[up].parent;
    out.parent_branch[b] = up;
  }
  std::vector<JointSpec>& spec = out.joints;
  for (int b = 0; b < NB; ++b) {
    if (out.collapsed[b]) {
      out.end_joint[b] = out.end_joint[branches[b].parent];
      continue;
    }
    const std::vector<CorrespondingCurve>& curves = corr.branch[b];
    int parent;
    if (branches[b].parent < 0) {
      JointSpec root;
      root.kind = JointKind::root;
      root.branch = b;
      root.t = 0;
      root.position = curves.empty() ? key_positions(p, trees, b, false) : centre_at(p, curves[0]);
      if (!corr.source_cap.empty()) root.position = corr.source_cap;
      root.isovalue = curves.empty() ? 0.0 : curves[0].value;
      spec.push_back(root);
      parent = 0;
    } else {
      parent = out.end_joint[branches[b].parent];
    }
    const int T = static_cast<int>(curves.size());
    std::vector<int>& us = levels[b];
    std::sort(us.begin(), us.end());
    us.erase(std::unique(us.begin(), us.end()), us.end());
    for (int u : us) {
      int t = 0;
      while (t < T && curves[t].uniform_index != u) ++t;
      if (t >= T || (trees.is_leaf[b] && t >= T - 1)) continue;
      JointSpec j;
      j.kind = JointKind::joint;
      j.branch = b;
      j.t = t;
      j.parent = parent;
      j.position = centre_at(p, curves[t]);
      j.isovalue = curves[t].value;
      j.group = corr.symmetry_class[b] >= 0 ? corr.symmetry_class[b] * kGroupStride + u : -1;
      j.branch_root = t == 0 && branches[b].parent >= 0 && topology.branch_root_joints;
      spec.push_back(j);
      parent = static_cast<int>(spec.size()) - 1;
    }
    spec.push_back(branch_end(p, trees, corr, b, parent));
    out.end_joint[b] = static_cast<int>(spec.size()) - 1;
  }
  return out;
}

}  // namespace hskel
