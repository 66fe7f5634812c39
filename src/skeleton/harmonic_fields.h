// Stages 2-3 of the extraction: the reference's boundary constraints, the same on every pose, and the
// harmonic function of every pose (paper §3.3, SPEC stages 2-3). The reference's extremities are the
// persistent maxima of its Poisson field, grouped by symmetry (mirror twins, group_mirror_twins.h, or the
// paper's distance groups); each pose's are matched to them (match_extremities.h). A pose with the
// reference's connectivity takes them by index but measures its own distances, as a pose of its own
// triangulation does: the fast path must give the general path's answer. A pose whose extremities do not
// match from its mapped source has it mapped again (source.retry), and a mapped source on the wrong side of
// the symmetry plane moves to the reference's side (source.correct_side).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/harmonic/harmonic_field.h"
#include "map_pose_sources.h"
#include "match_extremities.h"
#include "pipeline.h"

namespace hskel {

// One pose's constraints and what was done to find them.
struct PoseConstraints {
  PoseSource source;                    // after any remapping or side correction
  std::vector<int> extremity_vertices;  // per reference extremity
  double extremity_mismatch = 0.0;      // largest relative mismatch of a matched extremity
  int mirror_swaps = 0;                 // mirror pairs swapped by the orientation test
  int separated = 0;                    // extremities moved off a limb another one had taken
  int excluded_vertices = 0;            // vertices outside the source's component
  int remapped_from = -1;               // the mapped source the extremities did not match from, or -1
  int moved_from = -1;                  // the mapped source moved to the reference's side, or -1
  ExtremityMatch match;                 // its distance fields (empty on the reference)
};

struct HarmonicFields {
  int reference_pose = 0;
  std::vector<Extremity> constraints;  // the reference's, with their boundary values and symmetry groups
  ReferenceExtremities reference;      // the reference side of the matching, with its distance fields
  std::vector<PoseConstraints> pose;   // per pose
  std::vector<Eigen::VectorXd> f;      // per pose, the harmonic function in [0, 1]

  // Geodesic distance fields on pose k: from extremity e, and from the source.
  const Eigen::VectorXd& extremity_distance(int k, int e) const;
  const Eigen::VectorXd& source_distance(int k) const;
  void release_distances();  // the later stages need none
};

// Throws InvalidInput when the reference has no extremity or a pose's extremities cannot be matched (the
// message names the pose), SolverFailure.
HarmonicFields harmonic_fields(const PipelinePoses& poses, const PoseSources& sources,
                               const ExtractOptions& options, const Reporter& reporter);

}  // namespace hskel
