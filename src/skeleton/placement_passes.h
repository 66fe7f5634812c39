// Stage 6c of the extraction: the joint placement passes [hskel], run in order on each chain's joints after
// the paper's maxima (detect_joints.h). Each one moves, adds or drops joints of one chain:
//   plateau centres   on a branch cut by isocurves of f, a maximum moves to the centre of its score's plateau
//                     (plateau_centres.h): a neck that bends evenly peaks anywhere on a broad bump;
//   kinks             joints move to where the branch bends, a chain's together (place_at_kinks.h): the
//   score's peak
//                     moves with each triangulation's noise, the bends of the centre path do not;
//   exiting bones     a bone whose limb leaves it in some pose gets a joint where that helps, and the chain
//   is placed
//                     again (worst_exiting_bone.h): a peak hidden by a higher one's flank on one
//                     triangulation;
//   rigid limbs       a limb's joint goes where the limb does not bend over the poses (drop_rigid_joints.h):
//   on a
//                     thin limb the score reads the triangulation's noise.
#pragma once

#include <memory>
#include <vector>

#include "detect_joints.h"
#include "hskel/core/reporter.h"
#include "hskel/skeleton/extract_options.h"

namespace hskel {

class PlacementPass {
 public:
  virtual ~PlacementPass() = default;
  virtual const char* name() const = 0;
  // Updates chain.joints (positions, increasing). num_poses: the number of paths per member.
  virtual void place(BranchChain& chain, int num_poses, const Reporter& reporter) const = 0;
};

// The passes that the options switch on, in the order they run.
std::vector<std::unique_ptr<PlacementPass>> placement_passes(const ExtractOptions::Placement& options);

// Stages 6b-6c on one chain: its joints are the score's local maxima (detection), then placed by each pass in
// turn.
void detect_and_place(BranchChain& chain, const std::vector<std::unique_ptr<PlacementPass>>& passes,
                      const ExtractOptions::Detection& detection, int num_poses, const Reporter& reporter);

}  // namespace hskel
