// Joints on a limb that does not bend there (ExtractOptions::rigid_bend_degrees, SPEC stage 6 after the
// joints are placed at kinks and the exiting bones split).
//
// Why: a branch's joints are the peaks of a score that reads curvature and direction over a few local radii,
// and on a thin limb those read the triangulation's noise as articulation: a cow's horns, a few edges in
// radius once remeshed, got extra joints where the poses as given (sharing one triangulation) have none. A
// horn moves rigidly with the head. Measured over every section between a joint's neighbours, the centre path
// says so: the angle between the principal axes of the centres on either side of a horn's extra joint barely
// varies over the poses, while at a leg joint it varies widely (docs/tuning-log.md).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace hskel {

// The bend change at joints[i], in degrees. `joints` are increasing positions along a branch; `paths` the
// centre paths of the symmetric branches in every pose, `poses` consecutive paths per branch, each with one
// point per position. The stretches on either side of the joint run from the previous joint (position 0 for
// the first) to joints[i] and from there to the next joint (the last position for the last). For each path,
// the bend is the angle between the principal axes of the two stretches' points (each axis oriented from its
// stretch's start to its end; 0: straight on); the bend change is its range over one branch's poses, the
// largest over the branches. The bend is unsigned: it does not see a joint that swings at one bend angle in
// every pose. Infinity when a stretch has fewer than 3 points (its axis is no better than a chord). Throws
// InvalidInput when the sizes do not match, the joints are not increasing positions or i is not one of them.
double bend_change_degrees(const std::vector<int>& joints, size_t i,
                           const std::vector<std::vector<Eigen::Vector3d>>& paths, int poses);

struct RigidJointDrop {
  std::vector<int> kept;             // the joints that bend, in order
  std::vector<int> dropped;          // the others, in the order they were dropped
  std::vector<double> bend_changes;  // each dropped joint's bend change when it was dropped, degrees
};

// The joints that bend: while the smallest bend change is under min_bend_degrees, that joint is dropped and
// the bend changes of the others measured again (its neighbours' stretches grow). Throws InvalidInput like
// bend_change_degrees, or when min_bend_degrees is not in [0, 180].
RigidJointDrop drop_rigid_joints(const std::vector<int>& joints,
                                 const std::vector<std::vector<Eigen::Vector3d>>& paths, int poses,
                                 double min_bend_degrees);

}  // namespace hskel
