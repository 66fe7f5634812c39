// Joints at the bends of their branch (ExtractOptions::joint_kink_reach and joint_chain_reach, SPEC stage 6 after
// the maxima of D).
//
// Why: the joints of a branch are maxima of a score that is itself a maximum over the poses of per-isocurve terms
// (the mean-curvature change D and the articulation change A), so where a peak sits moves with each pose's
// triangulation noise. Where the branch bends, its path of isocurve centres is two nearly straight stretches in
// every pose that bends there: the split between them uses every centre of both stretches, not one isocurve's.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace hskel {

// Sum over `paths` of the squared distances of the points [from, to] of each path to their own least-squares line.
// Requires 0 <= from <= to < path size.
double line_residual(const std::vector<std::vector<Eigen::Vector3d>>& paths, int from, int to);

// The maxima (positions along the branch, increasing) move to the positions that split the paths into stretches
// nearest to straight lines: from the branch's start through every joint to its end, summed over `paths` (the
// centre paths of the symmetric branches in every pose, each with one point per position). The joints are placed
// together (a shortest path over their candidate positions), each within `reach` of arc length s of its maximum,
// or `chain_reach` when the branch has two or more: the joints of a chain share their stretches, and along a
// chain that bends evenly (a tail) the score's maxima fall anywhere on a plateau, so they move further to where
// the whole chain is best cut. Each stretch keeps at least 4 positions; positions not `allowed` (the branch-end
// margins) are not taken; a maximum with no admissible position stays, and so do all when the joints' stretches
// cannot be kept. Ties keep the maxima. Throws InvalidInput when the sizes do not match.
std::vector<int> place_at_kinks(const std::vector<int>& maxima, const std::vector<double>& s,
                                const std::vector<bool>& allowed, double reach, double chain_reach,
                                const std::vector<std::vector<Eigen::Vector3d>>& paths);

}  // namespace hskel
