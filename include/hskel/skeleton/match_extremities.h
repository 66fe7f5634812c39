// Matching a pose's extremities to the reference's (SPEC stage 2, "Matching extremities between poses"), so
// that the same boundary constraints are applied to every pose.
//
// Candidates are the persistent maxima of the pose's own Poisson field (at half the reference's persistence
// threshold, so a weaker bump in one pose is not lost; lower, down to a tenth, while there are too few). Cost of pairing reference extremity i with candidate j:
//   |g_j / sqrt(A_k) - g_i / sqrt(A_0)| / (g_i / sqrt(A_0))   (geodesic distance to the source, scale-free)
// + |D_j - D_i| / |D_i|                                        (geodesic distance quantiles from the point)
// minimised by an assignment. Both terms are isometry-invariant, so a matched pair is the same limb tip;
// mirror twins (left/right) have identical costs and are then told apart by the surface orientation: the
// sign of  sum over faces near the source of  A_f n_f . (grad d_a x grad d_b)  (an intrinsic quantity that
// flips under reflection and survives bending) must be the reference's.
#pragma once

#include <string>
#include <vector>

#include "hskel/harmonic/harmonic_field.h"
#include "hskel/skeleton/pose_geometry.h"

namespace hskel {

struct ExtremityMatch {
  std::vector<int> vertices;  // per reference extremity, the pose's vertex
  double max_mismatch = 0.0;  // largest cost of a matched pair
  int mirror_swaps = 0;       // mirror pairs swapped by the orientation test
};

// Orientation of the extremities a, b seen from the source s (see above): positive, negative or ~0.
double mirror_orientation(const PoseGeometry& g, const Eigen::VectorXd& from_source, const Eigen::VectorXd& from_a,
                          const Eigen::VectorXd& from_b, double radius);

// The reference's side of the matching, the same for every pose: computed once.
struct ReferenceExtremities {
  const PoseGeometry* geometry = nullptr;  // not owned
  std::vector<Extremity> extremities;
  std::vector<Eigen::VectorXd> distance;    // per extremity, geodesic distance field from it
  std::vector<Eigen::VectorXd> descriptor;  // its distance_quantiles
  Eigen::VectorXd from_source;              // geodesic distance from the reference's source
};
ReferenceExtremities reference_extremities(const PoseGeometry& reference, int reference_source,
                                           const std::vector<Extremity>& extremities, int quantiles = 24);

// Throws InvalidInput naming `pose_name` when the pose has fewer candidate extremities than the reference, or
// a pair's cost exceeds max_mismatch (different characters, a merged limb).
ExtremityMatch match_extremities(const ReferenceExtremities& reference, const PoseGeometry& pose, int pose_source,
                                 const HarmonicFieldOptions& options, double max_mismatch,
                                 const std::string& pose_name, int quantiles = 24);

}  // namespace hskel
