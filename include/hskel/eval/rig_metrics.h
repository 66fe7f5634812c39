// Scores of a rig against poses whose material correspondence is known (issue 35 item 6): the poses as given share one
// triangulation, so vertex i is one material point in every pose; a rig built on remeshed poses is scored through it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hskel/mesh/mesh.h"
#include "hskel/rig/build_rig.h"
#include "hskel/rig/rig.h"

namespace hskel {

// Per pose k, where each vertex of `rigged_reference` truly is in pose k: its closest point on given[reference]
// (a face and barycentric coordinates), at the same coordinates on given[k]. Throws InvalidInput when the given poses
// do not share one triangulation.
std::vector<Eigen::MatrixX3d> true_correspondence(const std::vector<const Mesh*>& given,
                                                  const Mesh& rigged_reference, int reference);

struct RigScore {
  double rmse = 0.0;                  // mean over the poses but the reference of each pose's RMSE / its diagonal
  double max = 0.0;                   // the largest vertex error / its pose's diagonal
  std::vector<double> pose_rmse;      // per pose (0 for the reference)
};

// The reference skinned into every pose (fitted weights, or bone heat) against the true positions; diagonals: per pose.
RigScore reconstruction_score(const Rig& rig, const Mesh& rigged_reference, const std::vector<Eigen::MatrixX3d>& truth,
                              const std::vector<double>& diagonals, bool heat = false);

// Leave-one-out: for each pose but the reference, the weights fitted to the other poses (fit_rig with that pose out and
// no closest-point rounds), that pose reconstructed from its own transforms, scored as above.
RigScore leave_one_out_score(const Rig& rig, const std::vector<const Mesh*>& poses,
                             const std::vector<Eigen::MatrixX3d>& truth, const std::vector<double>& diagonals,
                             const RigOptions& options = {});

// The rig's correspondence against the truth: mean over the poses but the reference of each pose's RMSE / diagonal.
double correspondence_error(const Rig& rig, const std::vector<Eigen::MatrixX3d>& truth,
                            const std::vector<double>& diagonals);

// How often the segmentation agrees with itself across poses through the true correspondence: for every vertex of
// every pose but the reference (rigged[k]), its label carried through the rig's correspondence (carry_labels)
// against the label of the reference vertex nearest its true material point (the given poses share one
// triangulation). The fraction agreeing, over all those vertices.
double segmentation_agreement(const Rig& rig, const Eigen::VectorXi& labels, const std::vector<const Mesh*>& given,
                              const std::vector<const Mesh*>& rigged);

}  // namespace hskel
