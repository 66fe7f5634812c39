// A joint where a bone would leave its limb (ExtractOptions::bone_exit_radii, SPEC stage 6 after the joints are
// placed at kinks).
//
// Why: a branch's joints are the peaks of its score, and a peak on the rising flank of a higher one is
// suppressed by it (ExtractOptions::suppression). Whether the flank rises above the smaller peak within the
// window hinges on a few hundredths of the score, so one triangulation keeps the peak and another loses it (a
// cat's tail lost a joint on some remeshings; docs/tuning-log.md). The geometry decides it instead: in the
// pose that curls the tail, the centres of its isocurves lie more than a local radius from the bone that
// skips the lost joint, outside the tail, and well within a radius of the two bones with it.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <vector>

namespace hskel {

// The angle at `joint` between its bones to `parent` and `child`, degrees (180: straight on).
double bone_angle_degrees(const Eigen::Vector3d& parent, const Eigen::Vector3d& joint, const Eigen::Vector3d& child);

struct ExitingBone {
  int from = -1, to = -1;        // the stretch between two joints (or a branch end), positions along the branch
  int split = -1;                // where the new joint goes
  double deviation = 0.0;        // largest distance of the stretch's centres from its bone, in local radii
  double split_deviation = 0.0;  // the same, the larger of the two halves after the split
  double bend_range = 0.0;       // range over the poses of the bend angle at the split, degrees
};

// The stretch of the chain whose bone leaves the limb furthest. `joints` are increasing positions along the branch;
// the stretches run from position 0 through every joint to the last position. `paths` are the centre paths of the
// symmetric branches in every pose, `poses` consecutive paths per branch (each with one point per position), and
// `radius` each position's isocurve radius (on the reference). A stretch's deviation is the largest distance of a
// path's centre from the segment between the path's points at the stretch's ends, over the radius there (at least
// half the median radius over the `allowed` positions: a tip's last sections shrink to a point), taken over the
// allowed positions only. A stretch qualifies when that deviation exceeds `exit_radii` and its split (the
// allowed position at least 3 from either end that minimises the larger deviation of the two halves) brings both
// halves within `max_split_radii` (a kink that one joint straightens, not an even curl) and bends: the angle there
// between the two halves' chords varies over one branch's poses by at least `min_bend_range_degrees` (a horn
// curves but moves rigidly with the head). Returns the qualifying stretch of largest deviation, or nothing. Throws
// InvalidInput when the sizes do not match.
std::optional<ExitingBone> worst_exiting_bone(const std::vector<int>& joints, const std::vector<double>& radius,
                                              const std::vector<bool>& allowed,
                                              const std::vector<std::vector<Eigen::Vector3d>>& paths, int poses,
                                              double exit_radii, double min_bend_range_degrees,
                                              double max_split_radii = std::numeric_limits<double>::infinity());

}  // namespace hskel
