// Stage 6a of the extraction: what the joints are detected from, along every branch (paper §3.5, SPEC stage
// 6). Per corresponding isocurve, parameterised by the arc length s of the reference's path of isocurve
// centres (in units of sqrt(area), so that it depends neither on how f spreads its levels nor on the
// triangulation):
//   D  the paper's mean-curvature change, |∫H dl / ∫dl (pose k) - the reference's|, combined over the poses k
//   by
//      score.curvature_change (their mean, or the largest but for the curvature_outlier_poses largest);
//   A  the articulation change [hskel]: the largest angle, over the poses, between the centre path's
//   direction after
//      the isocurve and the reference's, once the directions before it are aligned (windows of
//      articulation_window local radii, towards a limb's tip articulation_tip_window of that). Rigid parts
//      have A ~ 0 whatever their pose; D alone is weak on lean limbs whose skin barely creases at a joint;
// both smoothed along s (score.smoothing), and the score S = margin x (D / max D + articulation_weight x A /
// articulation_scale_degrees), max D over every branch, margin the end margins' weight (end_margins.h).
#pragma once

#include <vector>

#include "correspond_isocurves.h"

namespace hskel {

struct BranchProfile {
  std::vector<double> arc;     // arc length along the branch / sqrt(area), 0 at its root end
  std::vector<double> radius;  // the reference's local radius (length / 2 pi) / sqrt(area)
  std::vector<double> D;       // smoothed mean-curvature change
  std::vector<double> A;       // smoothed articulation change, degrees
  std::vector<double> margin;  // the end margins' weight, in [0, 1]; 0: no joint there
  std::vector<double> score;   // S
};

// One profile per branch of `corr`, one entry per corresponding curve.
std::vector<BranchProfile> branch_profiles(const PipelinePoses& poses, const Correspondence& corr,
                                           const ExtractOptions::Score& options);

}  // namespace hskel
