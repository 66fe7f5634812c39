// The rig of an extracted skeleton (issue 35): build_rig runs, on the reference mesh and the poses,
//   1. the hierarchy re-rooted at the central junction (reroot_skeleton.h); its bones are the influences;
//   2. bone-heat weights on the reference (bone_heat_weights.h);
//   3. every reference vertex's corresponding point on every pose (pose_correspondence.h): the identity where the
//      connectivity is identical, else the intrinsic match of f and of the geodesic distances from the source and
//      the extremities that the extraction matched;
//   4. every bone's transform in every pose from its joints, the twist fitted to the corresponding points near it
//      (bone_transforms.h);
//   5. on poses of their own triangulation, rounds of: the reference skinned by bone heat, each corresponding point
//      moved to its skinned vertex's closest point on the pose, the twists fitted again (the intrinsic match reads
//      f and the distances to within about a percent of the diagonal; its average over a bone gives the twist, and
//      the closest points then fix each vertex);
//   6. weights fitted to the examples (fit_skin_weights.h), then twists and weights fitted again in turn
//      (`alternations` times), the joints and bone lengths held;
//   7. the §4.2 pose parameters.
// Progress: stage "rig", one step per step above.
#pragma once

#include <string>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/mesh/mesh.h"
#include "hskel/rig/bone_heat_weights.h"
#include "hskel/rig/fit_skin_weights.h"
#include "hskel/rig/rig.h"
#include "hskel/skeleton/extract_skeleton.h"

namespace hskel {

struct RigOptions {
  std::string root;                   // the root joint's name; empty: the central junction (rig_root) [hskel]
  BoneHeatOptions heat;               // [paper §4.3]
  FitSkinWeightsOptions fit;          // [hskel]
  double correspondence_near = 0.05;  // a distance's residual is relative to it plus this / sqrt(area) [hskel]
  double correspondence_f_scale = 0.02;  // the harmonic value's residual unit [hskel]
  int alternations = 1;               // twist and weight fits after the first [hskel]; 0: one fit
  int closest_point_rounds = 2;       // correspondence refinements after skinning (step 5) [hskel]; 0: none
  double closest_point_reach = 0.05;  // a closest point farther than this / diagonal from its skinned vertex is ignored
  // Poses the weights are fitted to (empty: all); the others are posed by their transforms only (leave-one-out).
  std::vector<bool> fit_poses;
  int threads = 0;                    // 0: all cores

  bool is_valid(std::string* why) const;
};

// poses: the extraction's poses; skeleton: its result (with ExtractOptions::keep_geometry its operators are reused).
// Throws InvalidInput (invalid options, poses that do not match the result, an unknown root name), SolverFailure.
Rig build_rig(const std::vector<const Mesh*>& poses, const ExtractResult& skeleton, const RigOptions& options = {},
              const Reporter& reporter = silent_reporter());

// Steps 4-7 again on a rig whose steps 1-3 are done (build_rig's), e.g. with other fit_poses for a leave-one-out
// test: every pose's transforms are fitted, the weights only to fit_poses. Throws InvalidInput as build_rig.
void fit_rig(Rig& rig, const std::vector<const Mesh*>& poses, const RigOptions& options = {},
             const Reporter& reporter = silent_reporter());

// The extraction's skeleton as a rig skeleton (names, parents, refined positions).
RigSkeleton rig_skeleton(const ExtractResult& skeleton);

// The reference mesh skinned into pose k by the fitted (or, with heat, the bone-heat) weights.
Eigen::MatrixX3d skin_pose(const Rig& rig, const Mesh& reference, int pose, bool heat = false);

}  // namespace hskel
