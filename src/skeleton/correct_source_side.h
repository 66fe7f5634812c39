// The mapped source's side of the body, checked once the pose's extremities are matched (SPEC stage 1, after
// stage 2's matching).
//
// A source on the intrinsic symmetry plane (a face, a nose) has a twin place on that plane whose geodesic
// distances and descriptor are nearly the same: the back of a round head. The mapping (map_source.h) can land
// there (the cheburashka's face). The two places see every pair of extremities with opposite orientations:
// the sign of A_f n_f . (grad d_a x grad d_b) around the source (match_extremities.h) flips from the front of
// a head to its back, since the outward normal does. Once the pose's extremities are matched (their left and
// right decided by the other landmarks and the cross distances, not by the source alone), the source's own
// reading of the reference's mirror pairs and alike pairs is a vote on its side (measured:
// docs/tuning-log.md).
#pragma once

#include <functional>

#include "match_extremities.h"
#include "hskel/skeleton/pose_geometry.h"

namespace hskel {

struct SourceSide {
  // Over the reference's mirror and alike pairs: sum of both confidences x (+1 same orientation, -1 not), divided
  // by the sum of the reference's confidences, so in [-1, 1].
  double vote = 0.0;
  int vertex = -1;    // the source to use: the pose's own, or the replacement when moved
  bool moved = false;
  double replacement_vote = 0.0;
};

// Reads the pose source's vote; when it is below -min_vote (its side is clearly the other one), the replacement is
// the vertex of best trilateration fit (the geodesic distances to the matched extremities against the reference
// source's to the reference's, over sqrt(area)) whose vote is above +min_vote, among up to `samples` vertices of
// fit within fit_ratio of the best, taken in order of fit and at least `spacing` (over sqrt(area)) apart. No such
// vertex: the source stays. `refine` (optional) then moves the replacement (SourceMapper::refine: by shape), kept
// when its vote is above +min_vote too. The match's from_source, when set, is taken as the distances from
// pose_source (match_extremities measures them). Throws InvalidInput when the match does not fit the reference.
SourceSide correct_source_side(const ReferenceExtremities& reference, const PoseGeometry& pose, int pose_source,
                               const ExtremityMatch& match, const std::function<int(int)>& refine = {},
                               double min_vote = 0.5, int samples = 12, double fit_ratio = 10.0,
                               double spacing = 0.05);

}  // namespace hskel
