// Stage 6e of the extraction: junctions and branch roots inside the body [hskel]. A split isocurve lies where
// the limbs leave the body's surface, but a hip or a pelvis sits where the leg and spine axes meet, inside.
// Each axis is the principal axis of a branch's centres between kAxisNear and kAxisFar local radii from the
// junction, per pose; a junction moves to the point nearest (least squares) to its branches' axes, at most
// topology.junction_reach body radii from its Reeb node (nearly parallel axes, legs below a spine, meet
// anywhere along them). A limb's root joint moves along the limb's axis about one limb radius in, never past
// the junction; an inner branch's root, onto its axis between the junction and its first curve.
#pragma once

#include <vector>

#include "assemble_joints.h"
#include "branch_profiles.h"

namespace hskel {

void place_junctions(JointLayout& layout, const PipelinePoses& poses, const ReebTrees& trees,
                     const Correspondence& corr, const std::vector<BranchProfile>& profiles,
                     double junction_reach);

}  // namespace hskel
