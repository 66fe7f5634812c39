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
// flips under reflection and survives bending; mirror_orientation below) must be the reference's.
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
  // The distance fields the matching computed, for later stages: per reference extremity, the geodesic
  // distance from its matched vertex; and from the pose's source.
  std::vector<Eigen::VectorXd> distance;
  Eigen::VectorXd from_source;
};

// Orientation of the extremities a, b seen from the source s, in balls of the given radii around s: per radius,
// value = sum over the faces whose mean distance to s is below it of A_f n_f . (grad d_a x grad d_b), and
// confidence = |value| / the same sum of |n_f . (grad d_a x grad d_b)|, in [0, 1] (1: the cross product has one
// sign all over the ball). No single radius works for every shape (measured on 178 pose-pairs with known sides:
// 0.5 of the pair's distance to the source, this stage's first choice, had 35 wrong; 0.05-0.15 had 17-19 wrong,
// most on the horse gallop and the Fox), so the reference picks, per mirror pair, the radius where its
// orientation is clearest (among 0.12-0.75 of that distance: smaller balls are upset by a mapped source a few
// local radii off), and every pose is read at that radius (3 wrong of 178, all on the two human
// figures, whose source at the top of the head sees left and right in opposite directions).
struct MirrorOrientation {
  double value = 0.0;
  double confidence = 0.0;
};
std::vector<MirrorOrientation> mirror_orientation(const PoseGeometry& g, const Eigen::VectorXd& from_source,
                                                  const Eigen::VectorXd& from_a, const Eigen::VectorXd& from_b,
                                                  const std::vector<double>& radii);

// A mirror pair of the reference: extremities a < b of a symmetry group of exactly two whose distance
// descriptors differ by less than the mirror tolerance (twins, not a tail and a leg at the same distance);
// their orientation is read at `scale` times the smaller of their distances to the source.
struct MirrorPair {
  int a = -1, b = -1;
  double scale = 0.5;
  MirrorOrientation orientation;  // on the reference, at that scale
};

// The reference's side of the matching, the same for every pose: computed once.
struct ReferenceExtremities {
  const PoseGeometry* geometry = nullptr;  // not owned
  std::vector<Extremity> extremities;
  std::vector<Eigen::VectorXd> distance;    // per extremity, geodesic distance field from it
  std::vector<Eigen::VectorXd> descriptor;  // its distance_quantiles
  Eigen::VectorXd from_source;              // geodesic distance from the reference's source
  std::vector<MirrorPair> mirror_pairs;
};
ReferenceExtremities reference_extremities(const PoseGeometry& reference, int reference_source,
                                           const std::vector<Extremity>& extremities, int quantiles = 24,
                                           double mirror_tolerance = 0.05);

// Throws InvalidInput naming `pose_name` when the pose has fewer candidate extremities than the reference, or
// a pair's cost exceeds max_mismatch (different characters, a merged limb).
ExtremityMatch match_extremities(const ReferenceExtremities& reference, const PoseGeometry& pose, int pose_source,
                                 const HarmonicFieldOptions& options, double max_mismatch,
                                 const std::string& pose_name, int quantiles = 24);

}  // namespace hskel
