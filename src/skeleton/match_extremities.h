// Matching a pose's extremities to the reference's (SPEC stage 2, "Matching extremities between poses"), so
// that the same boundary constraints are applied to every pose.
//
// Candidates are the persistent maxima of the pose's own Poisson field (at half the reference's persistence
// threshold, so a weaker bump in one pose is not lost; lower, down to a tenth, while there are too few). Cost of
// pairing reference extremity i with candidate j:
//   |g_j / sqrt(A_k) - g_i / sqrt(A_0)| / (g_i / sqrt(A_0))   (geodesic distance to the source, scale-free)
// + |D_j - D_i| / |D_i|                                        (geodesic distance quantiles from the point)
// minimised by an assignment. Both terms are isometry-invariant, so a matched pair is the same limb tip;
// mirror twins (left/right) have identical costs and are then told apart by the surface orientation: the sign
// of  sum over faces near a landmark of  A_f n_f . (grad d_a x grad d_b)  (an intrinsic quantity that flips
// under reflection and survives bending; mirror_orientation below) must be the reference's. The landmarks are
// the source and every other extremity, each voting with the orientation's clarity there. The pairs are
// decided one at a time, the clearest vote first, and each later one also by its geodesic distances to the
// members of the pairs decided before it (a reflection swaps every pair, so these tell a straight assignment
// from a crossed one; a human's feet have no clear orientation, but their distances to the hands have). The
// distances are compared by squared differences, since the sums of absolute ones can tie (measured:
// docs/tuning-log.md).

#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hskel/harmonic/harmonic_field.h"
#include "hskel/skeleton/pose_geometry.h"

namespace hskel {

struct ExtremityMatch {
  std::vector<int> vertices;  // per reference extremity, the pose's vertex
  double max_mismatch = 0.0;  // largest cost of a matched pair
  int mirror_swaps = 0;       // mirror pairs swapped by the orientation test
  int separated = 0;          // extremities moved off a limb another one was matched to (separate_collapsed_matches)
  // The distance fields the matching computed, for later stages: per reference extremity, the geodesic
  // distance from its matched vertex; and from the pose's source.
  std::vector<Eigen::VectorXd> distance;
  Eigen::VectorXd from_source;
};

// Orientation of the extremities a, b seen from the source s, in balls of the given radii around s: per
// radius, value = sum over the faces whose mean distance to s is below it of A_f n_f . (grad d_a x grad d_b),
// and confidence = |value| / the same sum of |n_f . (grad d_a x grad d_b)|, in [0, 1] (1: the cross product
// has one sign all over the ball). No single radius works for every shape (large and small balls each fail on
// some, most on the horse gallop and the Fox), so the reference picks, per mirror pair, the radius where its
// orientation is clearest (among 0.12-0.75 of that distance: smaller balls are upset by a mapped source a few
// local radii off), and every pose is read at that radius. The human figures stay the weak case: their source
// at the top of the head sees left and right in opposite directions (measured: docs/tuning-log.md).
struct MirrorOrientation {
  double value = 0.0;
  double confidence = 0.0;
};
std::vector<MirrorOrientation> mirror_orientation(const PoseGeometry& g, const Eigen::VectorXd& from_source,
                                                  const Eigen::VectorXd& from_a, const Eigen::VectorXd& from_b,
                                                  const std::vector<double>& radii);

// A mirror pair of the reference: extremities a < b of one symmetry group whose distance descriptors differ by
// less than the mirror tolerance, nearest first (twins, not a tail and a leg at the same distance). Their
// orientation is read at `scale` times the smaller of their distances to the source.
// The same orientation seen from another landmark: an extremity without a twin (a tail), or a member of a mirror
// pair decided before this one; read at `scale` times the smaller of the pair's distances to that landmark.
struct MirrorCue {
  int landmark = -1;  // extremity index
  double scale = 0.5;
  MirrorOrientation orientation;  // on the reference, at that scale
};
struct MirrorPair {
  int a = -1, b = -1;
  double scale = 0.5;
  MirrorOrientation orientation;  // on the reference, at that scale
  std::vector<MirrorCue> cues;    // from the other landmarks
};

// The reference's side of the matching, the same for every pose: computed once.
struct ReferenceExtremities {
  const PoseGeometry* geometry = nullptr;  // not owned
  std::vector<Extremity> extremities;
  std::vector<Eigen::VectorXd> distance;    // per extremity, geodesic distance field from it
  std::vector<Eigen::VectorXd> descriptor;  // its distance_quantiles
  Eigen::VectorXd from_source;              // geodesic distance from the reference's source
  std::vector<MirrorPair> mirror_pairs;
  // Pairs that are no twins on the reference but alike enough (distance to the source and descriptor) that a
  // pose's assignment may confuse them: a running Fox's front paws, one forward and one back, fall in different
  // symmetry groups. A pose tests them only where its assignment nearly ties.
  std::vector<MirrorPair> alike_pairs;
};
// `distances` (optional): each extremity's geodesic distance field on the reference, when already computed.
ReferenceExtremities reference_extremities(const PoseGeometry& reference, int reference_source,
                                           const std::vector<Extremity>& extremities, int quantiles = 24,
                                           double mirror_tolerance = 0.05,
                                           std::vector<Eigen::VectorXd> distances = {});

// Two extremities matched to one limb. The assignment weighs each extremity on its own, so it can take two
// Poisson maxima of one hand and leave the other hand's unused. Geodesic distances between extremities are
// near-isometric, so a matched pair whose pose distance is under `collapse` times the reference's is wrong.
// The costlier of the two then takes the cheapest unused candidate (cost <= max_mismatch) that is at least that
// far from every other matched extremity, until no pair is that close.
//   cost: reference extremities x candidates; reference_distance: between reference extremities;
//   candidate_distance: between candidates (both over sqrt(area) of their shape); assignment: per reference
//   extremity, its candidate, updated in place. Returns the number of reassignments; throws InvalidInput
//   naming `pose_name` when no candidate fits.
int separate_collapsed_matches(const Eigen::MatrixXd& cost, const Eigen::MatrixXd& reference_distance,
                               const Eigen::MatrixXd& candidate_distance, double max_mismatch,
                               const std::string& pose_name, std::vector<int>& assignment, double collapse = 0.5);

// The outcome of a matching: the match, or why there is none (naming `pose_name`): the pose has fewer candidate
// extremities than the reference, or a pair's cost exceeds max_mismatch (different characters, a merged limb, a
// source mapped elsewhere), or two extremities match one limb with no other candidate left.
struct ExtremityMatchOutcome {
  std::optional<ExtremityMatch> match;
  std::string failure;  // empty when matched
};
// Throws InvalidInput only for invalid arguments.
ExtremityMatchOutcome try_match_extremities(const ReferenceExtremities& reference, const PoseGeometry& pose,
                                            int pose_source, const HarmonicFieldOptions& options, double max_mismatch,
                                            const std::string& pose_name, int quantiles = 24);

// try_match_extremities that throws InvalidInput with the failure when there is no match.
ExtremityMatch match_extremities(const ReferenceExtremities& reference, const PoseGeometry& pose, int pose_source,
                                 const HarmonicFieldOptions& options, double max_mismatch,
                                 const std::string& pose_name, int quantiles = 24);

}  // namespace hskel
