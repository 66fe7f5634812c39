// Stage 6d of the extraction: the joint tree. The root at the source's end (the centre of the source's cap
// when there is one), then per branch, parents first, its joints at their corresponding isocurves' centres in
// every pose and its far end: a tip on a leaf branch, a junction (its Reeb node) on an inner one. Joints that
// symmetric branches share form a group, which the angle filter keeps or drops together. With
// topology.branch_root_joints every limb leaving a junction also gets a joint at its first corresponding
// isocurve [hskel]; with topology.junction_merge an inner branch shorter than that many body radii is
// collapsed, its junctions one joint [hskel].
#pragma once

#include <Eigen/Core>
#include <vector>

#include "correspond_isocurves.h"
#include "detect_joints.h"
#include "hskel/skeleton/extract_skeleton.h"
#include "reeb_trees.h"

namespace hskel {

// A joint under construction: where it lies along its branch and its position in every pose.
struct JointSpec {
  JointKind kind = JointKind::joint;
  int branch = -1;
  int t = -1;             // its curve on the branch (root and joints), past the last (junction)
  int parent = -1;        // index in the layout
  double isovalue = 0.0;  // f at its curve on the reference
  std::vector<Eigen::Vector3d> position;  // per pose
  bool removed = false;                   // by the angle filter
  int group = -1;                         // joints placed together on symmetric branches share a group
  bool branch_root = false;               // the first joint of a branch leaving a junction
};

struct JointLayout {
  std::vector<JointSpec> joints;  // parents before children
  std::vector<bool> collapsed;    // per branch: collapsed into its parent's end
  std::vector<int> end_joint;  // per branch, the joint at its far end (its parent's for a collapsed branch)
  std::vector<int>
      parent_branch;  // per branch, the branch it hangs from once collapsed ones are one junction
};

// Per branch, the uniform indices of its joints: its chain's, and with branch_root_joints a limb's first
// curve.
std::vector<std::vector<int>> joint_levels(const std::vector<BranchChain>& chains, const PipelinePoses& poses,
                                           const Correspondence& corr, const ReebTrees& trees,
                                           bool branch_root_joints);

// Per branch: an inner branch shorter than junction_merge times the body's radius where it starts (the local
// radius of the last curve of the branch it hangs from) is collapsed. Its length is measured along its axis,
// through its curves' centres (median over the poses); below a collapsed branch both are measured from the
// junction it then hangs from, so the order in which parts that leave a body at nearly one value of f split
// off does not decide which junctions are one.
std::vector<bool> collapse_short_branches(const PipelinePoses& poses, const ReebTrees& trees,
                                          const Correspondence& corr, double junction_merge,
                                          const Reporter& reporter);

JointLayout assemble_joints(const PipelinePoses& poses, const ReebTrees& trees, const Correspondence& corr,
                            std::vector<std::vector<int>> levels, std::vector<bool> collapsed,
                            const ExtractOptions::Topology& topology);

}  // namespace hskel
