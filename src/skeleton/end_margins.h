// The end margins of a branch: the weight of the joint score along it near its two ends (ExtractOptions::end_margin,
// end_margin_taper and pointed_tip_ratio; SPEC stage 6, "Joints from D(i)").
//
// Why: the caps and junctions at a branch's ends change shape from pose to pose whatever the articulation, so the
// score there is no evidence of a joint. The margin is measured in local radii (an isocurve's length / 2 pi), so that
// it is as wide on a thin finger as on a thick leg. Near a pointed tip (a horn, a tapering hand) the local radius
// shrinks with the distance to the tip, so that distance over the radius stays about constant and the margin covers
// all of the taper or none of it: there the tip's end is measured in the limb's median radius instead.
#pragma once

#include <vector>

namespace hskel {

// Weight of the score at `from_end` radii from a branch's nearer end: a smooth step from 0 at margin - taper to 1
// at margin + taper; a hard step at margin when taper is 0.
double end_margin_weight(double from_end, double margin, double taper);

// The weights, one per position, of a branch with arc length `s` (increasing) and local radius `radius` at its
// positions. The distance to each end is measured in the local radius. When `pointed_tip_ratio` > 0 the last
// position is a limb's tip; if its radius is under pointed_tip_ratio times the median radius of the positions, the
// distance to that end is measured in the larger of the local radius and the median. Throws InvalidInput when the
// sizes differ, a radius is negative or the parameters are out of range (margin, pointed_tip_ratio >= 0,
// 0 <= taper <= margin).
std::vector<double> end_margins(const std::vector<double>& s, const std::vector<double>& radius, double margin,
                                double taper, double pointed_tip_ratio);

}  // namespace hskel
